// CreateSession, GetSession, ListSessions, DeleteSession.
#include "server/grpc/convert.h"
#include "server/grpc/service.h"

namespace ltlcg::server {

grpc::Status PlannerServiceImpl::CreateSession(grpc::ServerContext* ctx,
                                               const pb::CreateSessionRequest* req,
                                               pb::Session* resp) {
  return Run(ctx, "CreateSession", [&](RpcCall& call) {
    // 0 (unset) takes the default; anything else, negative and NaN included, is the client's
    // and validated by the store (INVALID_ARGUMENT), never silently replaced.
    const double margin =
        req->safety_margin_m() != 0 ? req->safety_margin_m() : env_->config.default_safety_margin;
    auto session = env_->sessions->Create(req->name(), margin);
    if (!session.ok()) return ToGrpc(session.status());
    call.Note("session", (*session)->id());
    FillSession(**session, resp);
    return grpc::Status::OK;
  });
}

grpc::Status PlannerServiceImpl::GetSession(grpc::ServerContext* ctx,
                                            const pb::GetSessionRequest* req, pb::Session* resp) {
  return Run(ctx, "GetSession", [&](RpcCall& call) {
    call.Note("session", req->session_id());
    auto session = env_->sessions->Get(req->session_id());
    if (!session.ok()) return ToGrpc(session.status());
    FillSession(**session, resp);
    return grpc::Status::OK;
  });
}

grpc::Status PlannerServiceImpl::ListSessions(grpc::ServerContext* ctx,
                                              const pb::ListSessionsRequest*,
                                              pb::ListSessionsResponse* resp) {
  return Run(ctx, "ListSessions", [&](RpcCall&) {
    for (const auto& s : env_->sessions->List()) FillSession(*s, resp->add_sessions());
    return grpc::Status::OK;
  });
}

grpc::Status PlannerServiceImpl::DeleteSession(grpc::ServerContext* ctx,
                                               const pb::DeleteSessionRequest* req,
                                               pb::DeleteSessionResponse*) {
  return Run(ctx, "DeleteSession", [&](RpcCall& call) {
    call.Note("session", req->session_id());
    return ToGrpc(env_->sessions->Delete(req->session_id()));
  });
}

}  // namespace ltlcg::server
