// The client end of a PlannerService connection, shared by the `ltlcg` operator commands and
// ltlcg-robot: one channel (plaintext, or TLS with a CA bundle) plus the bearer token that the
// server demands when it runs with --auth_token_file. Contexts made here carry the token and
// an optional deadline, so callers never forget either.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "grpcpp/grpcpp.h"

namespace ltlcg::client {

struct ChannelOptions {
  std::string target = "127.0.0.1:50051";
  std::string token_file;  // empty: no authorization header
  std::string tls_ca;      // PEM file; empty: plaintext
  // Its own TCP connection instead of the one gRPC shares between channels to the same target
  // (load generators open several to spread the load like several clients).
  bool private_connection = false;
  // Longest wait between attempts to reach a server that is down (0: gRPC's default, which
  // grows to 120 s). A robot waiting for its server to come back wants it found within a
  // second, not after a back-off that has grown while the server was restarting.
  std::chrono::milliseconds max_reconnect_backoff{0};
};

class RpcClient {
 public:
  // Reads the token and CA files (NOT_FOUND / INVALID_ARGUMENT naming the file).
  static absl::StatusOr<RpcClient> Create(const ChannelOptions& options);

  const std::shared_ptr<grpc::Channel>& channel() const { return channel_; }
  // A context with "authorization: Bearer <token>" (if any) and a deadline (if > 0).
  std::unique_ptr<grpc::ClientContext> NewContext(
      std::chrono::milliseconds deadline = std::chrono::milliseconds(0)) const;

 private:
  std::shared_ptr<grpc::Channel> channel_;
  std::string token_;
};

// grpc::Status -> absl::Status with the same code and message.
absl::Status FromGrpc(const grpc::Status& status);

}  // namespace ltlcg::client
