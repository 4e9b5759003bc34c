// ltlcodegen.v1.PlannerService over core/: a thin adapter. Handlers convert messages
// (convert.h), run the core kernels (map parsing and preparation, translation, PlanTask) and
// map absl statuses to gRPC codes. Each RPC group lives in its own rpc_*.cc, so a change in one
// RPC recompiles one file.
//
// Threading: the server uses the synchronous API with a thread pool bounded by --max_threads
// (a ResourceQuota), of which up to --max_polling_threads stay alive between calls. A
// translation blocks its own thread while it waits on the LLM, so a hundred of them leave the
// remaining threads to Plan calls; translations beyond --max_concurrent_translations are
// refused (RESOURCE_EXHAUSTED) so they can never take every thread.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "core/plan/task_planner.h"
#include "core/translate/translator.h"
#include "ltlcodegen/v1/planner.grpc.pb.h"
#include "server/grpc/cancel_watcher.h"
#include "server/grpc/config.h"
#include "server/grpc/metrics.h"
#include "server/grpc/rpc_call.h"
#include "server/grpc/session_store.h"

namespace ltlcg::server {

namespace pb = ::ltlcodegen::v1;

// Process-wide state shared by the handlers.
struct ServiceEnv {
  ServerConfig config;
  Metrics* metrics = nullptr;
  SessionStore* sessions = nullptr;
  CancelWatcher* cancels = nullptr;
  // Null when no LLM is configured; llm_unavailable says why.
  std::shared_ptr<translate::Translator> translator;
  std::string llm_unavailable;
  std::atomic<int> inflight_translations{0};
};

// Parses, labels and inflates a grid JSON map (the interchange format) under the limits.
absl::StatusOr<std::shared_ptr<const plan::PreparedMap>> PrepareGridJson(const ServiceEnv& env,
                                                                         const std::string& json,
                                                                         double safety_margin);

class PlannerServiceImpl final : public pb::PlannerService::Service {
 public:
  explicit PlannerServiceImpl(ServiceEnv* env) : env_(env) {}

  grpc::Status CreateSession(grpc::ServerContext*, const pb::CreateSessionRequest*,
                             pb::Session*) override;
  grpc::Status GetSession(grpc::ServerContext*, const pb::GetSessionRequest*,
                          pb::Session*) override;
  grpc::Status ListSessions(grpc::ServerContext*, const pb::ListSessionsRequest*,
                            pb::ListSessionsResponse*) override;
  grpc::Status DeleteSession(grpc::ServerContext*, const pb::DeleteSessionRequest*,
                             pb::DeleteSessionResponse*) override;
  grpc::Status UploadMap(grpc::ServerContext*, const pb::UploadMapRequest*,
                         pb::UploadMapResponse*) override;
  grpc::Status UploadMapStream(grpc::ServerContext*, grpc::ServerReader<pb::UploadMapChunk>*,
                               pb::UploadMapResponse*) override;
  grpc::Status StreamPointCloud(grpc::ServerContext*, grpc::ServerReader<pb::PointCloudChunk>*,
                                pb::UploadMapResponse*) override;
  grpc::Status Translate(grpc::ServerContext*, const pb::TranslateRequest*,
                         pb::TranslateResponse*) override;
  grpc::Status Plan(grpc::ServerContext*, const pb::PlanRequest*, pb::PlanResponse*) override;
  grpc::Status Execute(grpc::ServerContext*,
                       grpc::ServerReaderWriter<pb::ExecuteUpdate, pb::ExecuteRequest>*) override;

 private:
  // Runs `body` inside the RPC envelope (auth, metrics, log, exceptions -> INTERNAL).
  template <typename Body>
  grpc::Status Run(grpc::ServerContext* ctx, const char* method, Body&& body) {
    RpcCall call(ctx, method, env_->metrics, env_->cancels, &env_->config.auth_token);
    grpc::Status status = call.Authorize();
    if (status.ok()) {
      try {
        status = body(call);
      } catch (const std::exception& e) {  // never let an exception cross into gRPC
        status = grpc::Status(grpc::StatusCode::INTERNAL, e.what());
      }
    }
    return call.Finish(status);
  }

  ServiceEnv* env_;
};

}  // namespace ltlcg::server
