// grpc.health.v1.Health served from code generated from Debian's health.proto, so that
// reflection lists it and `grpcurl ... grpc.health.v1.Health/Check` works without a .proto
// (grpc++'s built-in health service is invisible to reflection). No authentication: load
// balancers and orchestrators probe it. Services: "" (the server) and
// "ltlcodegen.v1.PlannerService"; anything else is NOT_FOUND. NOT_SERVING once shutdown begins.
#pragma once

#include <atomic>

#include "grpc/health/v1/health.grpc.pb.h"

namespace ltlcg::server {

class HealthService final : public grpc::health::v1::Health::Service {
 public:
  void SetServing(bool serving) { serving_.store(serving); }

  grpc::Status Check(grpc::ServerContext* ctx, const grpc::health::v1::HealthCheckRequest* req,
                     grpc::health::v1::HealthCheckResponse* resp) override;
  // Streams the status now and on every change until the client cancels or shutdown.
  grpc::Status Watch(grpc::ServerContext* ctx, const grpc::health::v1::HealthCheckRequest* req,
                     grpc::ServerWriter<grpc::health::v1::HealthCheckResponse>* writer) override;

 private:
  std::atomic<bool> serving_{true};
};

}  // namespace ltlcg::server
