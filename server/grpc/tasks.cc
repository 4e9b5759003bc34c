#include "server/grpc/tasks.h"

#include <chrono>

#include "absl/strings/str_cat.h"
#include "core/ltl/printer.h"
#include "server/grpc/convert.h"

namespace ltlcg::server {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

grpc::Status LookupMap(ServiceEnv& env, const std::string& session_id,
                       std::shared_ptr<Session>* session, std::shared_ptr<const SessionMap>* map) {
  auto s = env.sessions->Get(session_id);
  if (!s.ok()) return ToGrpc(s.status());
  *session = *s;
  *map = (*s)->map();
  if (*map == nullptr) {
    return grpc::Status(grpc::StatusCode::FAILED_PRECONDITION,
                        absl::StrCat("session ", session_id, " has no map yet: call UploadMap"));
  }
  return grpc::Status::OK;
}

grpc::Status ParseTaskFormula(const ServiceEnv& env, const std::string& text,
                              ltl::Formula* formula) {
  auto f =
      ParseFormulaWithinLimits(text, env.config.max_formula_bytes, env.config.max_formula_nodes);
  if (!f.ok()) return ToGrpc(f.status());
  *formula = *f;
  return grpc::Status::OK;
}

grpc::Status RunTranslation(ServiceEnv& env, RpcCall& call,
                            const translate::TranslateRequest& request,
                            translate::TranslationResult* result) {
  if (env.translator == nullptr) {
    return grpc::Status(grpc::StatusCode::UNAVAILABLE, env.llm_unavailable);
  }
  if (static_cast<int>(request.instruction.size()) > env.config.max_instruction_bytes) {
    return grpc::Status(
        grpc::StatusCode::RESOURCE_EXHAUSTED,
        absl::StrCat("instruction of ", request.instruction.size(), " bytes exceeds the limit of ",
                     env.config.max_instruction_bytes));
  }
  if (request.instruction.empty()) {
    return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "instruction is empty");
  }
  // Admission: the counter is taken before the check so concurrent callers cannot overshoot.
  if (env.inflight_translations.fetch_add(1) >= env.config.max_concurrent_translations) {
    env.inflight_translations.fetch_sub(1);
    return grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED,
                        absl::StrCat("too many translations in flight (",
                                     env.config.max_concurrent_translations, "); retry later"));
  }
  env.metrics->AddInflightTranslations(1);
  const auto t0 = std::chrono::steady_clock::now();
  auto r = env.translator->Translate(request, call.token());
  env.metrics->AddInflightTranslations(-1);
  env.inflight_translations.fetch_sub(1);
  if (!r.ok()) {
    env.metrics->RecordTranslation(absl::StatusCodeToString(r.status().code()), 0,
                                   MsSince(t0) / 1000);
    return ToGrpc(r.status());
  }
  env.metrics->RecordTranslation(std::string(translate::StatusName(r->status)),
                                 static_cast<int>(r->attempts.size()), MsSince(t0) / 1000);
  if (r->status == translate::TranslationStatus::kLlmUnavailable) {
    return grpc::Status(grpc::StatusCode::UNAVAILABLE,
                        absl::StrCat("LLM unavailable: ", r->message));
  }
  *result = std::move(*r);
  return grpc::Status::OK;
}

grpc::Status ResolveTask(ServiceEnv& env, RpcCall& call, const SessionMap& map,
                         const std::string* formula_text, const std::string* instruction,
                         const pb::PlanOptions& options, std::optional<map::Cell> start,
                         ltl::Formula* formula, std::optional<plan::PlanResult>* checked_plan,
                         pb::TranslateResponse* translation) {
  if (formula_text != nullptr) return ParseTaskFormula(env, *formula_text, formula);
  if (instruction == nullptr) {
    return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "give a formula or an instruction");
  }
  translate::TranslateRequest req;
  req.instruction = *instruction;
  req.objects = map.prepared->labels.propositions;
  req.mode = ModeFromProto(options.mode());
  req.variant = VariantFromProto(options.variant());
  req.map = map.prepared.get();
  req.automata = map.automata.get();
  req.start = start;
  req.connectivity = ConnectivityFromProto(options.connectivity());
  translate::TranslationResult result;
  if (grpc::Status s = RunTranslation(env, call, req, &result); !s.ok()) return s;
  FillTranslation(result, env.translator->model(), translation);
  using S = translate::TranslationStatus;
  switch (result.status) {
    case S::kOk:
      *formula = result.formula;
      *checked_plan = std::move(result.plan);
      return grpc::Status::OK;
    case S::kInfeasible:
    case S::kUnsatisfiable:
      return InfeasibleStatus(result.message, result.formula_spot);
    default:
      return grpc::Status(
          grpc::StatusCode::INVALID_ARGUMENT,
          absl::StrCat("instruction could not be translated (",
                       std::string(translate::StatusName(result.status)), "): ", result.message));
  }
}

grpc::Status RunPlan(ServiceEnv& env, RpcCall& call, const SessionMap& map,
                     plan::PlanRequest request, plan::PlanResult* result,
                     std::optional<plan::PlanResult> planned) {
  const auto t0 = std::chrono::steady_clock::now();
  auto search = [&]() -> absl::StatusOr<plan::PlanResult> {
    if (planned) return *std::move(planned);
    if (request.dfa == nullptr) {
      auto dfa = map.automata->Get(request.formula, map.prepared->labels, call.token());
      if (!dfa.ok()) return dfa.status();
      request.dfa = *std::move(dfa);
    }
    return plan::PlanTask(*map.prepared, request, call.token());
  };
  absl::StatusOr<plan::PlanResult> r = search();
  // A reused plan (always OK as a status) counts the time it took inside the translation.
  const double seconds =
      planned ? (r->timings.prepare_ms + r->timings.search_ms + r->timings.diagnose_ms) / 1000
              : MsSince(t0) / 1000;
  if (!r.ok()) {
    env.metrics->RecordPlan("error", 0, seconds);
    return ToGrpc(r.status());
  }
  if (r->status == plan::PlanStatus::kInfeasible) {
    env.metrics->RecordPlan("infeasible", r->expanded, seconds);
    return InfeasibleStatus(r->diagnosis, ltl::ToSpot(request.formula));
  }
  env.metrics->RecordPlan("ok", r->expanded, seconds);
  *result = std::move(*r);
  return grpc::Status::OK;
}

}  // namespace ltlcg::server
