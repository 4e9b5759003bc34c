// Builds and starts the gRPC server for a ServerConfig: the one place that turns the
// configuration into ServerBuilder calls (listening address and TLS, message size limits, the
// thread bound), shared by ltlcg-server's main and the gRPC benchmark, so what the benchmark
// measures is the server's own set-up.
#pragma once

#include <memory>
#include <span>

#include "absl/status/statusor.h"
#include "grpcpp/impl/codegen/service_type.h"
#include "grpcpp/server.h"
#include "server/grpc/config.h"

namespace ltlcg::server {

struct StartedServer {
  std::unique_ptr<grpc::Server> server;
  int port = 0;  // the bound port (config.listen may ask for port 0)
};

// Registers `services` (they must outlive the server) and starts listening on config.listen,
// with TLS when config.tls_cert_pem is set. UNAVAILABLE if the address cannot be bound.
absl::StatusOr<StartedServer> StartServer(const ServerConfig& config,
                                          std::span<grpc::Service* const> services);

}  // namespace ltlcg::server
