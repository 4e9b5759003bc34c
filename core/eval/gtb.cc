#include "core/eval/gtb.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "core/map/semantic_grid.h"
#include "core/plan/grid_search.h"
#include "core/plan/task_planner.h"

namespace ltlcg::eval {
namespace {

using Json = nlohmann::ordered_json;

// "['a', 'b']" -> "ab" (the benchmark stores Python list literals as strings).
std::string ParseTileList(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i + 2 < text.size(); ++i) {
    if ((text[i] == '\'' || text[i] == '"') && text[i + 2] == text[i]) {
      out.push_back(text[i + 1]);
      i += 2;
    }
  }
  return out;
}

struct BuiltMap {
  std::shared_ptr<const plan::PreparedMap> prepared;
  map::Cell start;
  std::vector<std::string> placed;  // objective names that are objects on the map
  std::vector<map::Cell> cells;     // objective cells (placed or not; -1 if out of range)
  std::vector<std::string> quirks;
  std::vector<bool> usable;  // in range and on a walkable tile
};

absl::StatusOr<BuiltMap> BuildMap(const GtbMap& m) {
  BuiltMap out;
  const int height = static_cast<int>(m.rows.size());
  int width = 0;
  for (const auto& r : m.rows) width = std::max(width, static_cast<int>(r.size()));
  if (height == 0 || width == 0) return absl::InvalidArgumentError("empty environment");
  std::vector<std::int32_t> cells(static_cast<std::size_t>(width) * height, 1);
  bool found_start = false;
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < static_cast<int>(m.rows[r].size()); ++c) {
      const char ch = m.rows[r][c];
      if (ch == '@') {
        out.start = {c, r};
        found_start = true;
      }
      if (ch == '@' || m.walkable.find(ch) != std::string::npos) cells[r * width + c] = 0;
    }
  }
  if (!found_start) return absl::InvalidArgumentError("no player start '@' in the environment");
  std::vector<map::ObjectInstance> objects;
  for (std::size_t i = 0; i < m.objectives.size(); ++i) {
    const GtbObjective& o = m.objectives[i];
    const std::string name = absl::StrCat("objective_", i + 1);
    const bool in_range = o.row >= 0 && o.row < height && o.col >= 0 &&
                          o.col < static_cast<int>(m.rows[o.row].size());
    if (!in_range) {
      out.quirks.push_back(absl::StrCat(name, " at (row ", o.row, ", col ", o.col,
                                        ") is outside the ", width, " x ", height, " map"));
      out.cells.push_back({-1, -1});
      out.usable.push_back(false);
      continue;
    }
    const char actual = m.rows[o.row][o.col];
    if (actual != o.tile) {
      out.quirks.push_back(absl::StrCat(name, " says tile '", std::string(1, o.tile),
                                        "' but the map has '", std::string(1, actual), "'"));
    }
    const bool walkable = cells[o.row * width + o.col] == 0;
    if (!walkable) {
      out.quirks.push_back(
          absl::StrCat(name, " is on non-walkable tile '", std::string(1, actual), "'"));
    }
    out.cells.push_back({o.col, o.row});
    out.usable.push_back(walkable);
    objects.push_back({name, {map::Cell{o.col, o.row}}, 0.0});
    out.placed.push_back(name);
  }
  for (std::size_t i = 0; i < out.cells.size(); ++i) {
    for (std::size_t j = i + 1; j < out.cells.size(); ++j) {
      if (out.cells[i].col >= 0 && out.cells[i] == out.cells[j]) {
        out.quirks.push_back(absl::StrCat("objective_", i + 1, " and objective_", j + 1,
                                          " share the cell (row ", out.cells[i].row, ", col ",
                                          out.cells[i].col, ")"));
      }
    }
  }
  std::vector<map::SemanticClass> classes = {{0, "free", true, 0, map::Reserved::kFree},
                                             {1, "null", false, 0, map::Reserved::kNull}};
  auto grid = map::SemanticGrid::Create(width, height, 1.0, 0, 0, classes, std::move(cells),
                                        std::move(objects));
  if (!grid.ok()) return grid.status();
  auto prepared = plan::PrepareMap(std::make_shared<const map::SemanticGrid>(*std::move(grid)), 0);
  if (!prepared.ok()) return prepared.status();
  out.prepared = *prepared;
  return out;
}

// In-order scoring (see gtb.h).
int ScorePath(const std::vector<map::Cell>& path, const std::vector<map::Cell>& objectives) {
  int reached = 0;
  std::size_t t0 = 0;
  for (const map::Cell& o : objectives) {
    for (std::size_t t = t0; t < path.size(); ++t) {
      if (path[t] == o) {
        ++reached;
        t0 = t;
        break;
      }
    }
  }
  return reached;
}

}  // namespace

absl::StatusOr<std::vector<GtbMap>> ParseGtb(std::string_view json_text) {
  Json root = Json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded() || !root.is_array()) {
    return absl::InvalidArgumentError("GTB data is not a JSON list");
  }
  std::vector<GtbMap> out;
  for (std::size_t i = 0; i < root.size(); ++i) {
    const Json& j = root[i];
    const std::string where = absl::StrCat("map ", i);
    if (!j.is_object() || !j.contains("environment") || !j["environment"].is_string() ||
        !j.contains("objectives") || !j["objectives"].is_object()) {
      return absl::InvalidArgumentError(where + ": needs 'environment' and 'objectives'");
    }
    GtbMap m;
    m.index = static_cast<int>(i);
    if (j.contains("experiment_id") && j["experiment_id"].is_string()) {
      m.experiment_id = j["experiment_id"].get<std::string>();
    }
    m.rows = absl::StrSplit(j["environment"].get<std::string>(), '\n');
    while (!m.rows.empty() && m.rows.back().empty()) m.rows.pop_back();
    if (j.contains("walkable_tiles") && j["walkable_tiles"].is_string()) {
      m.walkable = ParseTileList(j["walkable_tiles"].get<std::string>());
    }
    if (j.contains("path_length") && j["path_length"].is_number_integer()) {
      m.benchmark_path_length = j["path_length"].get<int>();
    }
    for (const auto& [text, v] : j["objectives"].items()) {
      if (!v.is_array() || v.size() != 3 || !v[0].is_string() || !v[1].is_number_integer() ||
          !v[2].is_number_integer()) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, ": objective '", text, "' is not [tile, row, col]"));
      }
      const std::string tile = v[0].get<std::string>();
      m.objectives.push_back(
          {text, tile.empty() ? '\0' : tile[0], v[1].get<int>(), v[2].get<int>()});
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::string GtbInstruction(const std::vector<std::string>& objects) {
  std::string out;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (i == 0) {
      absl::StrAppend(&out, "Complete ", objects[i]);
    } else if (i + 1 == objects.size() && i > 1) {
      absl::StrAppend(&out, ", and then ", objects[i]);
    } else {
      absl::StrAppend(&out, ", then complete ", objects[i]);
    }
  }
  return out + ".";
}

ltl::Formula SequenceFormula(const std::vector<std::string>& objects, Sequencing sequencing) {
  if (objects.empty()) return ltl::Formula::True();
  ltl::Formula seq = ltl::Formula::Finally(ltl::Formula::Ap(objects.back()));
  for (std::size_t i = objects.size() - 1; i-- > 0;) {
    seq = ltl::Formula::Finally(ltl::Formula::And(ltl::Formula::Ap(objects[i]), seq));
  }
  if (sequencing == Sequencing::kLoose) return seq;
  std::vector<ltl::Formula> parts = {seq};
  for (std::size_t i = 0; i + 1 < objects.size(); ++i) {
    parts.push_back(ltl::Formula::Until(ltl::Formula::Not(ltl::Formula::Ap(objects[i + 1])),
                                        ltl::Formula::Ap(objects[i])));
  }
  return ltl::Formula::And(parts);
}

GtbTranslator ReferenceTranslator(Sequencing sequencing) {
  return [sequencing](const std::string&,
                      const std::vector<std::string>& objects) -> absl::StatusOr<ltl::Formula> {
    return SequenceFormula(objects, sequencing);
  };
}

absl::StatusOr<GtbReport> RunGtb(const std::vector<GtbMap>& maps, const GtbTranslator& translator,
                                 const GtbOptions& options, const CancelToken& cancel) {
  GtbReport report;
  std::int64_t solved_moves = 0;
  for (const GtbMap& m : maps) {
    if (m.index < options.first_map || m.index > options.last_map) continue;
    if (absl::Status s = cancel.Check(); !s.ok()) return s;
    const auto t0 = std::chrono::steady_clock::now();
    GtbMapResult r;
    r.index = m.index;
    r.experiment_id = m.experiment_id;
    r.objectives = static_cast<int>(m.objectives.size());
    report.objectives += r.objectives;
    absl::StatusOr<BuiltMap> built = BuildMap(m);
    if (!built.ok()) {
      r.status = "BAD_MAP";
      r.explanation = std::string(built.status().message());
      report.maps.push_back(std::move(r));
      continue;
    }
    r.quirks = built->quirks;
    std::vector<std::string> all;
    for (std::size_t i = 0; i < m.objectives.size(); ++i)
      all.push_back(absl::StrCat("objective_", i + 1));

    // Plans `objects` (translated from their instruction); nullopt-like via status.
    auto plan_for = [&](const std::vector<std::string>& objects, std::string* formula_text,
                        std::string* problem) -> absl::StatusOr<plan::PlanResult> {
      absl::StatusOr<ltl::Formula> f = translator(GtbInstruction(objects), objects);
      if (!f.ok()) {
        *problem = absl::StrCat("translation failed: ", f.status().message());
        return f.status();
      }
      *formula_text = f->ToString();
      plan::PlanRequest req;
      req.formula = *f;
      req.start = built->start;
      req.connectivity = options.connectivity;
      req.shortcut_waypoints = false;
      return plan::PlanTask(*built->prepared, req, cancel);
    };

    std::string formula_text, problem;
    absl::StatusOr<plan::PlanResult> result = plan_for(all, &formula_text, &problem);
    if (!result.ok()) {
      if (result.status().code() == absl::StatusCode::kCancelled ||
          result.status().code() == absl::StatusCode::kDeadlineExceeded) {
        return result.status();
      }
      r.status = "TRANSLATION_FAILED";
      r.explanation = problem.empty() ? std::string(result.status().message()) : problem;
      report.maps.push_back(std::move(r));
      continue;
    }
    r.formula = formula_text;
    if (result->status == plan::PlanStatus::kOk) {
      r.status = "OK";
    } else {
      // Explain, then plan what the map allows: the usable objectives, in order.
      r.explanation = result->diagnosis;
      // Keep the objectives that are on walkable tiles reachable from the start.
      std::vector<std::string> kept;
      const plan::GridGraph& graph = *built->prepared->graph;
      absl::StatusOr<plan::FloodResult> flood =
          plan::DijkstraFlood(graph, options.connectivity, graph.Pad(built->start), cancel);
      if (!flood.ok()) return flood.status();
      for (std::size_t i = 0; i < all.size(); ++i) {
        if (built->usable[i] && std::isfinite(flood->dist[graph.Pad(built->cells[i])])) {
          kept.push_back(all[i]);
        } else if (built->usable[i]) {
          r.quirks.push_back(absl::StrCat(all[i], " is not reachable from the start"));
        }
      }
      absl::StatusOr<plan::PlanResult> partial = result;
      partial->status = plan::PlanStatus::kInfeasible;
      // The objectives whose formula `partial` planned (and failed, unless it is OK).
      const std::vector<std::string>* planned = &all;
      std::string planned_formula = formula_text;
      if (!kept.empty() && kept.size() < all.size()) {
        std::string partial_formula, partial_problem;
        partial = plan_for(kept, &partial_formula, &partial_problem);
        if (!partial.ok()) {
          if (partial.status().code() == absl::StatusCode::kCancelled ||
              partial.status().code() == absl::StatusCode::kDeadlineExceeded) {
            return partial.status();
          }
          // Without a formula for the usable objectives nothing more can be said of them.
          r.explanation =
              absl::StrCat(r.explanation, "; the ", kept.size(), " of ", all.size(),
                           " objectives the map allows were not planned: ", partial_problem);
          r.status = "INFEASIBLE";
        } else {
          planned = &kept;
          planned_formula = partial_formula;
          if (partial->status == plan::PlanStatus::kOk) {
            r.formula = partial_formula;
            r.explanation = absl::StrCat(r.explanation, "; planned the ", kept.size(), " of ",
                                         all.size(), " objectives the map allows");
          }
        }
      }
      if (partial.ok() && partial->status == plan::PlanStatus::kOk) {
        r.status = "PARTIAL";
        result = std::move(partial);
      } else if (partial.ok()) {
        // A sequencing conflict if the objectives that were planned can be visited, just not
        // in the order the planned formula demands.
        plan::PlanRequest loose;
        loose.formula = SequenceFormula(*planned, Sequencing::kLoose);
        loose.start = built->start;
        loose.connectivity = options.connectivity;
        absl::StatusOr<plan::PlanResult> lr = plan::PlanTask(*built->prepared, loose, cancel);
        if (lr.ok() && lr->status == plan::PlanStatus::kOk &&
            planned_formula != loose.formula.ToString()) {
          r.explanation =
              "sequencing conflict: the objectives can all be visited, but not without passing a "
              "later objective before an earlier one (or two objectives share a cell in the "
              "wrong order), which 'then' forbids";
        }
        r.status = "INFEASIBLE";
      }
    }
    if (result->status == plan::PlanStatus::kOk) {
      r.path_length = static_cast<int>(result->cells.size()) - 1;
      r.cost = result->cost;
      r.reached = ScorePath(result->cells, built->cells);
      if (r.status == "OK") {
        ++report.solved_maps;
        solved_moves += r.path_length;
      }
    }
    report.reached += r.reached;
    r.plan_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    report.maps.push_back(std::move(r));
  }
  report.accuracy = report.objectives > 0 ? 100.0 * report.reached / report.objectives : 0;
  report.mean_path_length =
      report.solved_maps > 0 ? static_cast<double>(solved_moves) / report.solved_maps : 0;
  return report;
}

nlohmann::ordered_json GtbReportToJson(const GtbReport& report) {
  Json out;
  out["maps_evaluated"] = report.maps.size();
  out["objectives"] = report.objectives;
  out["reached"] = report.reached;
  out["accuracy"] = report.accuracy;
  out["mean_path_length"] = report.mean_path_length;
  out["solved_maps"] = report.solved_maps;
  Json maps = Json::array();
  for (const GtbMapResult& r : report.maps) {
    Json m;
    m["index"] = r.index;
    m["experiment_id"] = r.experiment_id;
    m["status"] = r.status;
    m["objectives"] = r.objectives;
    m["reached"] = r.reached;
    m["path_length"] = r.path_length;
    m["cost"] = r.cost;
    m["formula"] = r.formula;
    m["explanation"] = r.explanation;
    m["quirks"] = r.quirks;
    m["plan_ms"] = r.plan_ms;
    maps.push_back(std::move(m));
  }
  out["maps"] = std::move(maps);
  return out;
}

}  // namespace ltlcg::eval
