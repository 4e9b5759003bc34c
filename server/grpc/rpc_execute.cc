// Execute: monitored execution over a bidirectional stream (protocol in planner.proto).
#include "absl/strings/str_cat.h"
#include "core/automaton/build_planning_dfa.h"
#include "server/grpc/convert.h"
#include "server/grpc/execute_monitor.h"
#include "server/grpc/service.h"
#include "server/grpc/tasks.h"

namespace ltlcg::server {
namespace {

using Stream = grpc::ServerReaderWriter<pb::ExecuteUpdate, pb::ExecuteRequest>;

void FillProgress(const ExecutionMonitor& m, const MonitorStep& step, pb::TaskProgress* out) {
  out->mutable_cell()->set_col(m.cell().col);
  out->mutable_cell()->set_row(m.cell().row);
  for (const auto& p : m.label()) out->add_label(p);
  out->set_automaton_state(m.state());
  out->set_remaining(m.remaining().ToString());
  for (const auto& p : m.visited()) out->add_visited(p);
  out->set_accepting(step.accepting);
  out->set_path_index(m.path_index());
  out->set_deviation_m(step.deviation);
}

}  // namespace

grpc::Status PlannerServiceImpl::Execute(grpc::ServerContext* ctx, Stream* stream) {
  return Run(ctx, "Execute", [&](RpcCall& call) -> grpc::Status {
    pb::ExecuteRequest req;
    if (!stream->Read(&req) || req.msg_case() != pb::ExecuteRequest::kStart) {
      return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                          "the first message must be an ExecuteStart");
    }
    const pb::ExecuteStart start = req.start();
    call.Note("session", start.session_id());
    std::shared_ptr<Session> session;
    std::shared_ptr<const SessionMap> map;
    if (grpc::Status s = LookupMap(*env_, start.session_id(), &session, &map); !s.ok()) return s;
    if (!std::isfinite(start.deviation_threshold_m()) || start.deviation_threshold_m() < 0) {
      return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                          "deviation_threshold_m must be finite and >= 0");
    }
    if (start.resume() && start.task_case() != pb::ExecuteStart::kFormula) {
      return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                          "resume needs the formula: the TaskProgress.remaining of the Execute "
                          "being resumed");
    }
    // The first pose is where the plan starts.
    if (!stream->Read(&req) || req.msg_case() != pb::ExecuteRequest::kOdometry) {
      return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                          "the second message must be the robot's first odometry");
    }
    auto start_cell = CellAtPoint(*map->prepared->grid, req.odometry().x(), req.odometry().y());
    if (!start_cell.ok()) return ToGrpc(start_cell.status());

    const plan::Connectivity connectivity = ConnectivityFromProto(start.options().connectivity());
    plan::PlanRequest p;
    p.start = *start_cell;
    p.connectivity = connectivity;
    pb::ExecuteUpdate update;
    update.set_event(pb::EXECUTE_EVENT_PLAN);
    const std::string* formula_text =
        start.task_case() == pb::ExecuteStart::kFormula ? &start.formula() : nullptr;
    const std::string* instruction =
        start.task_case() == pb::ExecuteStart::kInstruction ? &start.instruction() : nullptr;
    std::optional<plan::PlanResult> checked_plan;
    if (grpc::Status s =
            ResolveTask(*env_, call, *map, formula_text, instruction, start.options(), *start_cell,
                        &p.formula, &checked_plan, update.mutable_plan()->mutable_translation());
        !s.ok()) {
      return s;
    }
    if (start.resume()) {
      // The start cell's label is already read: the plan starts before the next cell.
      auto dfa = map->automata->Get(p.formula, map->prepared->labels, call.token());
      if (!dfa.ok()) return ToGrpc(dfa.status());
      p.dfa = *dfa;
      p.start_state = p.dfa->initial;
      call.Note("resume", "true");
    }
    plan::PlanResult result;
    if (grpc::Status s = RunPlan(*env_, call, *map, p, &result, std::move(checked_plan)); !s.ok()) {
      return s;
    }
    FillPlan(result, p.formula, update.mutable_plan());

    ExecutionMonitor monitor(map->prepared, p.formula, start.deviation_threshold_m());
    std::int64_t map_version = map->version;
    int replans = 0;
    MonitorStep step = start.resume() ? monitor.Resume(*start_cell, std::move(result))
                                      : monitor.Start(*start_cell, std::move(result));
    FillProgress(monitor, step, update.mutable_progress());
    if (step.kind == MonitorStep::Kind::kDone) {
      stream->Write(update);
      update.Clear();
      update.set_event(pb::EXECUTE_EVENT_DONE);
      FillProgress(monitor, step, update.mutable_progress());
      stream->Write(update);
      return grpc::Status::OK;
    }
    if (!stream->Write(update)) return grpc::Status(grpc::StatusCode::CANCELLED, "client gone");

    // Replans from the current cell and state; `on_new_map` re-anchors the task first.
    auto replan = [&](const std::string& cause, const std::string& reason,
                      const MonitorStep& at) -> grpc::Status {
      plan::PlanRequest r;
      r.start = monitor.cell();
      r.connectivity = connectivity;
      r.formula = monitor.formula();
      r.start_state = monitor.state();
      if (cause == "map_changed") {
        // The obligation before the next cell is the initial state of its automaton.
        auto dfa = map->automata->Get(r.formula, map->prepared->labels, call.token());
        if (!dfa.ok()) return ToGrpc(dfa.status());
        r.dfa = *dfa;
        r.start_state = r.dfa->initial;
      }
      plan::PlanResult next;
      if (grpc::Status s = RunPlan(*env_, call, *map, r, &next); !s.ok()) return s;
      ++replans;
      env_->metrics->RecordReplan(cause);
      pb::ExecuteUpdate u;
      u.set_event(pb::EXECUTE_EVENT_REPLAN);
      u.set_reason(reason);
      u.set_replans(replans);
      FillPlan(next, r.formula, u.mutable_plan());
      monitor.SetPlan(std::move(next));
      FillProgress(monitor, at, u.mutable_progress());
      if (!stream->Write(u)) return grpc::Status(grpc::StatusCode::CANCELLED, "client gone");
      return grpc::Status::OK;
    };

    while (stream->Read(&req)) {
      if (req.msg_case() != pb::ExecuteRequest::kOdometry) {
        return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                            "only odometry may follow the first message");
      }
      // A mission outlasts any grace period, so at shutdown a task stream does not hold the
      // server until it is cut off: it ends at the robot's next odometry with UNAVAILABLE, the
      // robot's cue to resume on the next server with what the last progress said was left
      // (that odometry is not read: the robot resumes from where it is then).
      if (env_->cancels->shutting_down()) {
        call.Note("outcome", "handed_over");
        return grpc::Status(grpc::StatusCode::UNAVAILABLE,
                            "the server is shutting down: resume the task with the remaining "
                            "formula of the last progress");
      }
      session->Touch(absl::Now());
      if (session->map_version() != map_version) {
        auto fresh = session->map();
        if (fresh != nullptr) {
          map = fresh;
          map_version = map->version;
          monitor.ChangeMap(map->prepared);
          MonitorStep here;
          here.cell = monitor.cell();
          here.state = monitor.state();
          if (grpc::Status s = replan("map_changed", "the map changed", here); !s.ok()) return s;
        }
      }
      auto observed = monitor.Observe(req.odometry().x(), req.odometry().y());
      if (!observed.ok()) return ToGrpc(observed.status());
      step = *observed;
      if (step.kind == MonitorStep::Kind::kSameCell) continue;
      if (step.kind == MonitorStep::Kind::kViolated) {
        env_->metrics->RecordViolation();
        update.Clear();
        update.set_event(pb::EXECUTE_EVENT_VIOLATED);
        update.set_reason(step.violation);
        update.set_replans(replans);
        FillProgress(monitor, step, update.mutable_progress());
        stream->Write(update);
        call.Note("outcome", "violated");
        return grpc::Status::OK;
      }
      if (step.kind == MonitorStep::Kind::kDone) {
        update.Clear();
        update.set_event(pb::EXECUTE_EVENT_DONE);
        update.set_replans(replans);
        FillProgress(monitor, step, update.mutable_progress());
        stream->Write(update);
        call.Note("outcome", "done");
        return grpc::Status::OK;
      }
      if (step.replan_reason && !monitor.map().safe[monitor.map().grid->Index(monitor.cell())]) {
        // No plan starts on an unsafe cell: wait until the robot is back on a safe one.
        step.replan_reason = std::nullopt;
        update.Clear();
        update.set_event(pb::EXECUTE_EVENT_PROGRESS);
        update.set_reason("off the safe area: replanning once the robot is back on a safe cell");
        update.set_replans(replans);
        FillProgress(monitor, step, update.mutable_progress());
        if (!stream->Write(update)) return grpc::Status(grpc::StatusCode::CANCELLED, "client gone");
        continue;
      }
      if (step.replan_reason) {
        const std::string cause =
            step.replan_reason->rfind("deviation", 0) == 0 ? "deviation" : "state";
        grpc::Status s = replan(cause, *step.replan_reason, step);
        if (s.error_code() == grpc::StatusCode::FAILED_PRECONDITION ||
            s.error_code() == grpc::StatusCode::CANCELLED ||
            s.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED) {
          return s;
        }
        if (s.ok()) continue;
        // Replanning from here failed for another reason (e.g. an unsafe cell): report it and
        // keep monitoring; the next cell change tries again.
        update.Clear();
        update.set_event(pb::EXECUTE_EVENT_PROGRESS);
        update.set_reason(absl::StrCat("replan failed: ", s.error_message()));
        update.set_replans(replans);
        FillProgress(monitor, step, update.mutable_progress());
        if (!stream->Write(update)) return grpc::Status(grpc::StatusCode::CANCELLED, "client gone");
        continue;
      }
      update.Clear();
      update.set_event(pb::EXECUTE_EVENT_PROGRESS);
      update.set_replans(replans);
      FillProgress(monitor, step, update.mutable_progress());
      if (!stream->Write(update)) return grpc::Status(grpc::StatusCode::CANCELLED, "client gone");
    }
    if (ctx->IsCancelled()) return grpc::Status(grpc::StatusCode::CANCELLED, "client cancelled");
    return grpc::Status(grpc::StatusCode::ABORTED,
                        "the robot closed the stream before the task was done");
  });
}

}  // namespace ltlcg::server
