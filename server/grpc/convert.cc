#include "server/grpc/convert.h"

#include <cmath>

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "core/ltl/parser.h"
#include "core/ltl/printer.h"
#include "core/map/map_json.h"
#include "core/map/octomap_import.h"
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
  out->set_safety_margin_m(map.prepared->safety_margin);
  if (const auto& components = map.prepared->components) {
    out->set_num_safe_components(components->num_components());
    out->set_largest_component_cells(components->largest_component_cells);
  }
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

map::ProjectionOptions ProjectionFromProto(const pb::ProjectionOptions& p) {
  map::ProjectionOptions o;
  if (p.z_ground() != 0 || p.z_ceiling() != 0) {
    o.z_ground = p.z_ground();
    o.z_ceiling = p.z_ceiling();
  }
  if (p.resolution() > 0) o.resolution = p.resolution();
  return o;
}

absl::StatusOr<map::ClassTable> ClassesFromProto(const pb::ProjectionOptions& p) {
  map::ClassTable table;
  for (const auto& c : p.classes()) {
    map::ClassSpec spec;
    spec.cls.id = c.id();
    spec.cls.name = c.name();
    spec.cls.traversable = c.traversable();
    if (c.radius() > 0) spec.radius = c.radius();
    table.specs.push_back(spec);
  }
  for (const auto& e : p.palette()) {
    if (e.r() > 255 || e.g() > 255 || e.b() > 255) {
      return absl::InvalidArgumentError("palette colours are 0..255");
    }
    const map::Rgb rgb{static_cast<std::uint8_t>(e.r()), static_cast<std::uint8_t>(e.g()),
                       static_cast<std::uint8_t>(e.b())};
    auto it = std::find_if(table.specs.begin(), table.specs.end(),
                           [&](const map::ClassSpec& s) { return s.cls.id == e.class_id(); });
    if (it == table.specs.end()) {
      map::ClassSpec spec;
      spec.cls.id = e.class_id();
      spec.cls.name = absl::StrCat("class_", e.class_id());
      spec.color = rgb;
      table.specs.push_back(spec);
    } else if (!it->color) {
      it->color = rgb;
    }
  }
  return table;
}

absl::StatusOr<map::SemanticGrid> DecodeMap(pb::MapFormat format, const std::string& data,
                                            const pb::ProjectionOptions& projection,
                                            const map::MapLimits& limits) {
  switch (format) {
    case pb::MAP_FORMAT_UNSPECIFIED:
    case pb::MAP_FORMAT_GRID_JSON:
      return map::ParseMapJson(data, limits);
    case pb::MAP_FORMAT_OCTOMAP_BT:
    case pb::MAP_FORMAT_OCTOMAP_OT: {
      map::OctomapImportOptions options;
      options.projection = ProjectionFromProto(projection);
      auto classes = ClassesFromProto(projection);
      if (!classes.ok()) return classes.status();
      options.classes = *classes;
      options.limits = limits;
      return map::ImportOctomap(data, options);
    }
    default:
      return absl::InvalidArgumentError(absl::StrCat("unknown map format ", format));
  }
}

map::SemanticOctreeOptions OctreeOptionsFromProto(const pb::PointCloudOptions& opts) {
  map::SemanticOctreeOptions o;
  o.resolution = opts.voxel_size() > 0 ? opts.voxel_size() : 0.1;
  o.max_range = opts.max_range() > 0 ? opts.max_range() : -1;
  const double cell =
      opts.projection().resolution() > 0 ? opts.projection().resolution() : o.resolution;
  for (const auto& c : opts.projection().classes()) {
    map::SemanticClass cls;
    cls.id = c.id();
    cls.name = c.name();
    cls.traversable = c.traversable();
    cls.radius = c.radius() > 0 ? c.radius() : 1.5 * cell;
    o.classes.push_back(cls);
  }
  return o;
}

std::vector<map::LabelledPoint> ScanPoints(const pb::LabelledScan& scan) {
  std::vector<map::LabelledPoint> points;
  points.reserve(scan.points_size());
  for (const auto& p : scan.points()) points.push_back({p.x(), p.y(), p.z(), p.class_id()});
  return points;
}

std::array<double, 3> ScanOrigin(const pb::LabelledScan& scan) {
  return {scan.origin().x(), scan.origin().y(), scan.origin().z()};
}

absl::StatusOr<map::SemanticGrid> ProjectPointCloud(const map::SemanticOctree& octree,
                                                    const pb::PointCloudOptions& options,
                                                    const map::MapLimits& limits) {
  return octree.Project(ProjectionFromProto(options.projection()), limits);
}

absl::StatusOr<ltl::Formula> ParseFormulaWithinLimits(const std::string& text, int max_bytes,
                                                      int max_nodes) {
  if (text.size() > static_cast<std::size_t>(std::max(max_bytes, 0))) {
    return absl::ResourceExhaustedError(
        absl::StrCat("formula of ", text.size(), " bytes exceeds the limit of ", max_bytes));
  }
  ltl::ParseOptions options;
  options.limits.max_length = max_bytes;
  // Every operator and operand takes at least one byte, so within max_bytes the parser's own
  // node count never trips: an oversize formula is reported by the size check below, as
  // RESOURCE_EXHAUSTED, not as a parse error (a parser limit is INVALID_ARGUMENT).
  options.limits.max_nodes = static_cast<std::size_t>(std::max(max_bytes, 0)) + 1;
  auto f = ltl::ParseFormula(text, options);
  if (!f.ok()) return absl::InvalidArgumentError(absl::StrCat("formula: ", f.status().message()));
  if (f->tree_size() > static_cast<std::size_t>(std::max(max_nodes, 0))) {
    return absl::ResourceExhaustedError(
        absl::StrCat("formula of ", f->tree_size(), " nodes exceeds the limit of ", max_nodes));
  }
  return *f;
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
