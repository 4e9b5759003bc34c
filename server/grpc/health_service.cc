#include "server/grpc/health_service.h"

#include <chrono>
#include <thread>

namespace ltlcg::server {
namespace {

using grpc::health::v1::HealthCheckResponse;

bool KnownService(const std::string& name) {
  return name.empty() || name == "ltlcodegen.v1.PlannerService";
}

}  // namespace

grpc::Status HealthService::Check(grpc::ServerContext*,
                                  const grpc::health::v1::HealthCheckRequest* req,
                                  HealthCheckResponse* resp) {
  if (!KnownService(req->service())) {
    return grpc::Status(grpc::StatusCode::NOT_FOUND, "unknown service '" + req->service() + "'");
  }
  resp->set_status(serving_.load() ? HealthCheckResponse::SERVING
                                   : HealthCheckResponse::NOT_SERVING);
  return grpc::Status::OK;
}

grpc::Status HealthService::Watch(grpc::ServerContext* ctx,
                                  const grpc::health::v1::HealthCheckRequest* req,
                                  grpc::ServerWriter<HealthCheckResponse>* writer) {
  HealthCheckResponse resp;
  if (!KnownService(req->service())) {
    resp.set_status(HealthCheckResponse::SERVICE_UNKNOWN);
    writer->Write(resp);
    return grpc::Status::OK;
  }
  bool last = serving_.load();
  resp.set_status(last ? HealthCheckResponse::SERVING : HealthCheckResponse::NOT_SERVING);
  if (!writer->Write(resp)) return grpc::Status::OK;
  // Polling keeps this simple; 100 ms is far below any health-check interval.
  while (!ctx->IsCancelled() && last) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const bool now = serving_.load();
    if (now != last) {
      last = now;
      resp.set_status(now ? HealthCheckResponse::SERVING : HealthCheckResponse::NOT_SERVING);
      if (!writer->Write(resp)) break;
    }
  }
  return grpc::Status::OK;
}

}  // namespace ltlcg::server
