// The planner facade: one call from (prepared map, formula, start) to an optimal plan, used by
// the CLI, the gRPC server and the translation pipeline.
//
//   PrepareMap (once per map): labels (paper Definition 3), the safety margin, the motion
//   graph, its connected components and its cells indexed by letter. PlanTask (per request):
//   the planning automaton over the map's label sets (DFA letter id == map label id; given by the
//   caller, e.g. from a PlanningDfaCache, or built), a reachability pre-check (can the automaton
//   accept over the label sets of the start's component at all?), letter classes, the LTL
//   heuristic, product A*, waypoints, and on failure a diagnosis a person can act on (diagnosis.h).
//
// Thread safety: a PreparedMap is immutable and may be shared by concurrent PlanTask calls.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/automaton/planning_dfa.h"
#include "core/ltl/formula.h"
#include "core/map/label_map.h"
#include "core/map/semantic_grid.h"
#include "core/plan/cell_letters.h"
#include "core/plan/grid_graph.h"
#include "core/plan/safe_components.h"
#include "core/util/cancel.h"

namespace ltlcg::plan {

struct PreparedMap {
  std::shared_ptr<const map::SemanticGrid> grid;
  map::LabelMap labels;
  std::vector<std::uint8_t> safe;  // row-major, 1 = the robot may occupy the cell
  double safety_margin = 0;
  // Additions to the contract: the padded motion graph, its connected components and its
  // cells by letter (each built by PlanTask when null), and the time PrepareMap took (labels +
  // margin + graph + components + letters), part of a plan's prepare_ms.
  std::shared_ptr<const GridGraph> graph;
  std::shared_ptr<const SafeComponents> components;
  // labels.cell_label in the graph's layout and the safe cells per letter (cell_letters.h):
  // what a plan reads cells' letters and finds its formula's cells from.
  std::shared_ptr<const CellLetters> letters;
  double prepare_ms = 0;
};

// INVALID_ARGUMENT for a null grid or a negative / non-finite margin; errors of the label
// computation are passed through.
absl::StatusOr<std::shared_ptr<const PreparedMap>> PrepareMap(
    std::shared_ptr<const map::SemanticGrid> grid, double safety_margin_m);

struct PlanRequest {
  ltl::Formula formula;
  map::Cell start;
  // State AFTER reading the start cell's label (a task already partly done, e.g. when an
  // execution monitor replans). Default: Next(initial, l(start)).
  std::optional<automaton::StateId> start_state;
  // The planning automaton of `formula` over this map's letters, if the caller has it (a
  // PlanningDfaCache, or an earlier plan's PlanResult::dfa); built here when null.
  std::shared_ptr<const automaton::PlanningDfa> dfa;
  Connectivity connectivity = Connectivity::k8;
  // Additions: line-of-sight shortcutting of the waypoints (safe and task-preserving), and
  // the planner (product Dijkstra only for comparisons: same optimal cost, more expansions).
  bool shortcut_waypoints = true;
  enum class Algorithm { kAStar, kProductDijkstra } algorithm = Algorithm::kAStar;
};

enum class PlanStatus { kOk, kInfeasible };

struct PlanResult {
  PlanStatus status = PlanStatus::kInfeasible;
  std::string diagnosis;  // empty when kOk
  double cost = 0;        // metres
  std::vector<map::Cell> cells;
  std::vector<std::array<double, 2>> waypoints;  // world coordinates of polyline vertices
  std::vector<automaton::StateId> states;        // automaton state after each cell
  std::int64_t expanded = 0;  // 0 when the reachability pre-check settled it before any search
  std::shared_ptr<const automaton::PlanningDfa> dfa;
  struct {
    // This request's preparation (automaton, letter classes, heuristic tables); the map's own
    // preparation is PreparedMap::prepare_ms. The heuristic's per-state fields are computed
    // lazily during the search, so they count in search_ms.
    double prepare_ms = 0;
    double search_ms = 0;
    double diagnose_ms = 0;  // kInfeasible only: working out the diagnosis
  } timings;
  // Additions: average automaton states per expanded cell, heuristic fields built and the
  // cells their reverse searches expanded (cost_to_go_field.h), and the heuristic's value at
  // the start (m; 0 for Dijkstra): over `cost`, how much of the task the bound saw in advance.
  double states_per_cell = 0;
  double heuristic_at_start = 0;
  std::int32_t heuristic_fields = 0;
  std::int64_t heuristic_expanded = 0;
};

// INVALID_ARGUMENT for a start outside the map, a start_state out of range or a given automaton
// over another number of letters; automaton limits (RESOURCE_EXHAUSTED), CANCELLED and
// DEADLINE_EXCEEDED pass through. An unsafe start or no accepting path is a kInfeasible result
// with a diagnosis, not an error.
absl::StatusOr<PlanResult> PlanTask(const PreparedMap& map, const PlanRequest& request,
                                    const CancelToken& cancel = {});

}  // namespace ltlcg::plan
