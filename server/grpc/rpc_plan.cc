// Plan: a formula or an instruction, a start pose and options -> the minimum-cost plan.
#include <chrono>

#include "server/grpc/convert.h"
#include "server/grpc/service.h"
#include "server/grpc/tasks.h"

namespace ltlcg::server {

grpc::Status PlannerServiceImpl::Plan(grpc::ServerContext* ctx, const pb::PlanRequest* req,
                                      pb::PlanResponse* resp) {
  return Run(ctx, "Plan", [&](RpcCall& call) {
    const auto t0 = std::chrono::steady_clock::now();
    call.Note("session", req->session_id());
    std::shared_ptr<Session> session;
    std::shared_ptr<const SessionMap> map;
    if (grpc::Status s = LookupMap(*env_, req->session_id(), &session, &map); !s.ok()) return s;
    auto start = ResolveCell(*map->prepared->grid, req->start());
    if (!start.ok()) return ToGrpc(start.status());

    plan::PlanRequest p;
    p.start = *start;
    p.connectivity = ConnectivityFromProto(req->options().connectivity());
    const std::string* formula_text =
        req->task_case() == pb::PlanRequest::kFormula ? &req->formula() : nullptr;
    const std::string* instruction =
        req->task_case() == pb::PlanRequest::kInstruction ? &req->instruction() : nullptr;
    // An instruction's feasibility check plans the task with these very options; that plan is
    // the answer.
    std::optional<plan::PlanResult> checked_plan;
    if (grpc::Status s =
            ResolveTask(*env_, call, *map, formula_text, instruction, req->options(), *start,
                        &p.formula, &checked_plan, resp->mutable_translation());
        !s.ok()) {
      return s;
    }
    const double translate_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    plan::PlanResult result;
    if (grpc::Status s = RunPlan(*env_, call, *map, p, &result, std::move(checked_plan)); !s.ok()) {
      return s;
    }
    FillPlan(result, p.formula, resp);
    resp->mutable_timings()->set_translate_ms(instruction ? translate_ms : 0);
    resp->mutable_timings()->set_total_ms(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    return grpc::Status::OK;
  });
}

}  // namespace ltlcg::server
