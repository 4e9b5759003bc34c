// The per-RPC envelope shared by every handler: request id, authentication, the bridge from
// the call's deadline and cancellation to a CancelToken, status conversion, the
// ltlcg_requests_total / latency metrics and one structured (JSON) log line per call.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "core/util/cancel.h"
#include "grpcpp/server_context.h"
#include "grpcpp/support/status.h"

namespace ltlcg::server {

class CancelWatcher;
class Metrics;

// absl and gRPC share the canonical code numbering; the message travels unchanged.
grpc::Status ToGrpc(const absl::Status& status);
// FAILED_PRECONDITION whose message is the diagnosis and whose details (the
// grpc-status-details-bin trailer, a google.rpc.Status) carry an ltlcodegen.v1.PlanDiagnosis.
grpc::Status InfeasibleStatus(const std::string& diagnosis, const std::string& formula);

// Constant-time comparison of the "authorization" metadata with "Bearer <token>".
bool BearerMatches(absl::string_view header, absl::string_view token);

class RpcCall {
 public:
  RpcCall(grpc::ServerContext* ctx, absl::string_view method, Metrics* metrics,
          CancelWatcher* watcher, const std::string* auth_token);
  ~RpcCall();
  RpcCall(const RpcCall&) = delete;
  RpcCall& operator=(const RpcCall&) = delete;

  // UNAUTHENTICATED unless the server has no token or the call carries the right one.
  grpc::Status Authorize() const;
  // Token that follows the call's deadline and cancellation (registered on first use).
  const CancelToken& token();
  // Records the final status (metrics + log line); returns it for `return call.Finish(s);`.
  grpc::Status Finish(grpc::Status status);

  grpc::ServerContext* context() const { return ctx_; }
  const std::string& request_id() const { return request_id_; }
  // Extra key/value for the log line (e.g. the session id).
  void Note(absl::string_view key, absl::string_view value);

 private:
  grpc::ServerContext* ctx_;
  std::string method_;
  Metrics* metrics_;
  CancelWatcher* watcher_;
  const std::string* auth_token_;
  std::string request_id_;
  std::string notes_;  // pre-rendered ,"k":"v" pairs
  std::chrono::steady_clock::time_point start_;
  bool registered_ = false;
  bool finished_ = false;
  CancelToken token_;
};

// Writes one JSON log line to stderr (thread-safe, line-atomic). `extra_fields` is a
// concatenation of LogField()s.
void LogJson(absl::string_view level, absl::string_view message, absl::string_view extra_fields);
// One log field, `,"key":value`, with the string JSON-escaped (quotes, backslashes, control
// characters; invalid UTF-8 replaced), so client- or disk-supplied text (paths, error messages,
// names) can never break the line or inject fields.
std::string LogField(absl::string_view key, absl::string_view value);
// (A literal must not pick the bool overload.)
inline std::string LogField(absl::string_view key, const char* value) {
  return LogField(key, absl::string_view(value));
}
std::string LogField(absl::string_view key, std::int64_t value);
std::string LogField(absl::string_view key, bool value);

}  // namespace ltlcg::server
