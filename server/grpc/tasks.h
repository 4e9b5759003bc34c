// The steps Plan, Translate and Execute share: finding the session's map, turning a task
// (formula text or instruction) into a formula, and running the planner, each with the
// service's limits, metrics and status mapping (infeasible -> FAILED_PRECONDITION with
// details, LLM unreachable -> UNAVAILABLE).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "grpcpp/support/status.h"
#include "server/grpc/service.h"

namespace ltlcg::server {

// NOT_FOUND for an unknown session, FAILED_PRECONDITION when it has no map yet.
grpc::Status LookupMap(ServiceEnv& env, const std::string& session_id,
                       std::shared_ptr<Session>* session, std::shared_ptr<const SessionMap>* map);

// Formula text (Spot infix or LBT prefix) under the size limits (RESOURCE_EXHAUSTED) and
// the parser (INVALID_ARGUMENT with the column).
grpc::Status ParseTaskFormula(const ServiceEnv& env, const std::string& text,
                              ltl::Formula* formula);

// One translation under the concurrency limit. Task-level failures stay in `result` (OK);
// UNAVAILABLE when no LLM is configured or it cannot be reached.
grpc::Status RunTranslation(ServiceEnv& env, RpcCall& call,
                            const translate::TranslateRequest& request,
                            translate::TranslationResult* result);

// Formula or instruction -> formula. An instruction is translated on the session's map (its
// feasibility checked from `start` with the options' connectivity); a translation that yields
// no usable formula is INVALID_ARGUMENT (syntax, unknown object) or FAILED_PRECONDITION
// (unsatisfiable, infeasible). `translation` receives the translation when there was one, and
// `checked_plan` the feasibility check's plan: the plan of that formula from `start`.
grpc::Status ResolveTask(ServiceEnv& env, RpcCall& call, const SessionMap& map,
                         const std::string* formula_text, const std::string* instruction,
                         const pb::PlanOptions& options, std::optional<map::Cell> start,
                         ltl::Formula* formula, std::optional<plan::PlanResult>* checked_plan,
                         pb::TranslateResponse* translation);

// PlanTask on a session's map with metrics, the automaton from the map's cache unless the
// request brings one; an infeasible task is FAILED_PRECONDITION with the diagnosis. A
// `planned` result (ResolveTask's checked plan of this very request) is taken as it is
// instead of searching again.
grpc::Status RunPlan(ServiceEnv& env, RpcCall& call, const SessionMap& map,
                     plan::PlanRequest request, plan::PlanResult* result,
                     std::optional<plan::PlanResult> planned = std::nullopt);

}  // namespace ltlcg::server
