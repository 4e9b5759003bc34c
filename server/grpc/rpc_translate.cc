// Translate: instruction -> formula with every field of the translation result.
#include "absl/strings/str_cat.h"
#include "server/grpc/convert.h"
#include "server/grpc/service.h"
#include "server/grpc/tasks.h"

namespace ltlcg::server {

grpc::Status PlannerServiceImpl::Translate(grpc::ServerContext* ctx,
                                           const pb::TranslateRequest* req,
                                           pb::TranslateResponse* resp) {
  return Run(ctx, "Translate", [&](RpcCall& call) {
    translate::TranslateRequest t;
    t.instruction = req->instruction();
    t.mode = ModeFromProto(req->mode());
    t.variant = VariantFromProto(req->variant());
    t.samples = req->samples() > 0 ? req->samples() : 1;
    std::shared_ptr<const SessionMap> map;  // keeps the map alive during the translation
    if (!req->session_id().empty()) {
      call.Note("session", req->session_id());
      std::shared_ptr<Session> session;
      if (grpc::Status s = LookupMap(*env_, req->session_id(), &session, &map); !s.ok()) return s;
      t.objects = map->prepared->labels.propositions;
      t.map = map->prepared.get();
      t.automata = map->automata.get();
      if (req->has_start()) {
        auto cell = ResolveCell(*map->prepared->grid, req->start());
        if (!cell.ok()) return ToGrpc(cell.status());
        t.start = *cell;
      }
    } else {
      if (req->objects().empty()) {
        return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "give a session_id or the objects");
      }
      t.objects.assign(req->objects().begin(), req->objects().end());
    }
    translate::TranslationResult result;
    if (grpc::Status s = RunTranslation(*env_, call, t, &result); !s.ok()) return s;
    FillTranslation(result, env_->translator->model(), resp);
    call.Note("translation", std::string(translate::StatusName(result.status)));
    return grpc::Status::OK;
  });
}

}  // namespace ltlcg::server
