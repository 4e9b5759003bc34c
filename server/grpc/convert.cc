#include "server/grpc/convert.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/ltl/printer.h"
#include "google/protobuf/util/time_util.h"

namespace ltlcg::server {

using google::protobuf::util::TimeUtil;

void FillMapInfo(const SessionMap& map, pb::MapInfo* out) {
  const map::SemanticGrid& g = *map.prepared->grid;
  out->set_width(g.width());
  out->set_height(g.height());
  out->set_resolution(g.resolution());
  out->set_origin_x(g.origin_x());
  out->set_origin_y(g.origin_y());
  for (const auto& p : map.prepared->labels.propositions) out->add_propositions(p);
  out->set_num_labels(static_cast<std::int32_t>(map.prepared->labels.label_sets.size()));
  out->set_num_safe_cells(map.num_safe);
  out->set_version(map.version);
  out->set_source(map.source);
}

void FillSession(const Session& session, pb::Session* out) {
  out->set_session_id(session.id());
  out->set_name(session.name());
  *out->mutable_create_time() =
      TimeUtil::NanosecondsToTimestamp(absl::ToUnixNanos(session.create_time()));
  *out->mutable_access_time() =
      TimeUtil::NanosecondsToTimestamp(absl::ToUnixNanos(session.access_time()));
  out->set_safety_margin_m(session.safety_margin());
  if (auto m = session.map()) FillMapInfo(*m, out->mutable_map());
}

void FillPlan(const plan::PlanResult& result, const ltl::Formula& formula, pb::PlanResponse* out) {
  out->set_formula(ltl::ToSpot(formula));
  out->set_formula_lbt(ltl::ToLbt(formula));
  out->set_cost(result.cost);
  for (const auto& c : result.cells) {
    auto* cell = out->add_cells();
    cell->set_col(c.col);
    cell->set_row(c.row);
  }
  for (const auto& w : result.waypoints) {
    auto* p = out->add_waypoints();
    p->set_x(w[0]);
    p->set_y(w[1]);
  }
  for (auto s : result.states) out->add_states(s);
  out->set_expanded(result.expanded);
  out->set_automaton_states(result.dfa ? result.dfa->num_states : 0);
  out->mutable_timings()->set_prepare_ms(result.timings.prepare_ms);
  out->mutable_timings()->set_search_ms(result.timings.search_ms);
}

void FillTranslation(const translate::TranslationResult& r, const std::string& model,
                     pb::TranslateResponse* out) {
  out->set_status(StatusToProto(r.status));
  out->set_message(r.message);
  out->set_formula(r.formula_spot);
  out->set_formula_lbt(r.formula_lbt);
  out->set_code(r.code);
  out->set_rephrased(r.rephrased);
  // The core maps id -> name; the proto documents name -> id (what a client looks up).
  for (const auto& [id, name] : r.object_ids) (*out->mutable_object_ids())[name] = id;
  for (const auto& a : r.attempts) {
    auto* at = out->add_attempts();
    at->set_code(a.code);
    at->set_error(a.error);
  }
  out->set_llm_ms(r.llm_ms);
  out->set_prompt_tokens(r.prompt_tokens);
  out->set_completion_tokens(r.completion_tokens);
  out->set_cached(r.cached);
  out->set_model(model);
}

translate::TranslateMode ModeFromProto(pb::TranslateMode mode) {
  return mode == pb::TRANSLATE_MODE_DIRECT ? translate::TranslateMode::kDirect
                                           : translate::TranslateMode::kCodegen;
}

translate::PromptVariant VariantFromProto(pb::PromptVariant variant) {
  switch (variant) {
    case pb::PROMPT_VARIANT_NO_EXPLANATION:
      return translate::PromptVariant::kNoExplanation;
    case pb::PROMPT_VARIANT_NO_COMMENT:
      return translate::PromptVariant::kNoComment;
    default:
      return translate::PromptVariant::kFull;
  }
}

pb::TranslationStatus StatusToProto(translate::TranslationStatus status) {
  using S = translate::TranslationStatus;
  switch (status) {
    case S::kOk:
      return pb::TRANSLATION_STATUS_OK;
    case S::kSyntaxFailure:
      return pb::TRANSLATION_STATUS_SYNTAX_FAILURE;
    case S::kUnknownObject:
      return pb::TRANSLATION_STATUS_UNKNOWN_OBJECT;
    case S::kUnsatisfiable:
      return pb::TRANSLATION_STATUS_UNSATISFIABLE;
    case S::kInfeasible:
      return pb::TRANSLATION_STATUS_INFEASIBLE;
    case S::kLlmUnavailable:
      return pb::TRANSLATION_STATUS_LLM_UNAVAILABLE;
  }
  return pb::TRANSLATION_STATUS_UNSPECIFIED;
}

plan::Connectivity ConnectivityFromProto(pb::Connectivity c) {
  return c == pb::CONNECTIVITY_4 ? plan::Connectivity::k4 : plan::Connectivity::k8;
}

absl::StatusOr<map::Cell> CellAtPoint(const map::SemanticGrid& grid, double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) {
    return absl::InvalidArgumentError("pose coordinates must be finite");
  }
  auto cell = grid.CellAt(x, y);
  if (!cell) {
    return absl::InvalidArgumentError(
        absl::StrCat("position (", x, ", ", y, ") is outside the map"));
  }
  return *cell;
}

absl::StatusOr<map::Cell> ResolveCell(const map::SemanticGrid& grid, const pb::Pose& pose) {
  switch (pose.pose_case()) {
    case pb::Pose::kPosition:
      return CellAtPoint(grid, pose.position().x(), pose.position().y());
    case pb::Pose::kCell: {
      map::Cell c{pose.cell().col(), pose.cell().row()};
      if (!grid.InBounds(c)) {
        return absl::InvalidArgumentError(absl::StrCat("start cell (", c.col, ", ", c.row,
                                                       ") is outside the ", grid.width(), "x",
                                                       grid.height(), " map"));
      }
      return c;
    }
    default:
      return absl::InvalidArgumentError("start pose missing (give position or cell)");
  }
}

}  // namespace ltlcg::server
