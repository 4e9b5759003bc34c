#include "core/plan/task_planner.h"

#include <chrono>
#include <cmath>
#include <optional>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/automaton/accepts_over.h"
#include "core/automaton/build_planning_dfa.h"
#include "core/map/labels.h"
#include "core/map/safety.h"
#include "core/plan/diagnosis.h"
#include "core/plan/letter_classes.h"
#include "core/plan/ltl_heuristic.h"
#include "core/plan/product_search.h"
#include "core/plan/waypoints.h"

namespace ltlcg::plan {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

absl::StatusOr<std::shared_ptr<const PreparedMap>> PrepareMap(
    std::shared_ptr<const map::SemanticGrid> grid, double safety_margin_m) {
  if (grid == nullptr) return absl::InvalidArgumentError("no map");
  if (!std::isfinite(safety_margin_m) || safety_margin_m < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("safety margin must be finite and >= 0, got ", safety_margin_m));
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto out = std::make_shared<PreparedMap>();
  absl::StatusOr<map::LabelMap> labels = map::ComputeLabels(*grid);
  if (!labels.ok()) return labels.status();
  out->labels = *std::move(labels);
  out->safe = map::ComputeSafeCells(*grid, safety_margin_m);
  absl::StatusOr<GridGraph> graph = GridGraph::Create(grid->width(), grid->height(), out->safe);
  if (!graph.ok()) return graph.status();
  out->graph = std::make_shared<const GridGraph>(*std::move(graph));
  out->components = std::make_shared<const SafeComponents>(
      ComputeSafeComponents(*out->graph, out->labels.cell_label));
  out->letters = std::make_shared<const CellLetters>(
      IndexCellLetters(*out->graph, out->labels.cell_label, out->labels.label_sets.size()));
  out->grid = std::move(grid);
  out->safety_margin = safety_margin_m;
  out->prepare_ms = MsSince(t0);
  return std::shared_ptr<const PreparedMap>(std::move(out));
}

absl::StatusOr<PlanResult> PlanTask(const PreparedMap& map, const PlanRequest& request,
                                    const CancelToken& cancel) {
  if (map.grid == nullptr) return absl::InvalidArgumentError("prepared map has no grid");
  const map::SemanticGrid& grid = *map.grid;
  if (!grid.InBounds(request.start)) {
    return absl::InvalidArgumentError(absl::StrCat("start (", request.start.col, ",",
                                                   request.start.row, ") is outside the ",
                                                   grid.width(), " x ", grid.height(), " map"));
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::shared_ptr<const GridGraph> graph = map.graph;
  if (graph == nullptr) {
    absl::StatusOr<GridGraph> g = GridGraph::Create(grid.width(), grid.height(), map.safe);
    if (!g.ok()) return g.status();
    graph = std::make_shared<const GridGraph>(*std::move(g));
  }
  std::shared_ptr<const SafeComponents> components = map.components;
  if (components == nullptr) {
    components = std::make_shared<const SafeComponents>(
        ComputeSafeComponents(*graph, map.labels.cell_label));
  }
  std::shared_ptr<const CellLetters> letters = map.letters;
  if (letters == nullptr) {
    letters = std::make_shared<const CellLetters>(
        IndexCellLetters(*graph, map.labels.cell_label, map.labels.label_sets.size()));
  }

  std::shared_ptr<const automaton::PlanningDfa> shared_dfa = request.dfa;
  if (shared_dfa == nullptr) {
    absl::StatusOr<automaton::PlanningDfa> dfa =
        automaton::BuildPlanningDfa(request.formula, map.labels.LetterNames(), {}, &cancel);
    if (!dfa.ok()) return dfa.status();
    shared_dfa = std::make_shared<const automaton::PlanningDfa>(*std::move(dfa));
  } else if (shared_dfa->num_letters() != map.labels.label_sets.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat("the given automaton reads ", shared_dfa->num_letters(),
                     " letters; this map has ", map.labels.label_sets.size(), " label sets"));
  }
  const automaton::PlanningDfa& A = *shared_dfa;

  const std::uint32_t start_label = map.labels.cell_label[grid.Index(request.start)];
  automaton::StateId q0 = 0;
  if (request.start_state.has_value()) {
    if (*request.start_state < 0 || *request.start_state >= A.num_states) {
      return absl::InvalidArgumentError(absl::StrCat("start_state ", *request.start_state,
                                                     " out of range [0, ", A.num_states, ")"));
    }
    q0 = *request.start_state;
  } else {
    q0 = A.Next(A.initial, static_cast<automaton::LetterId>(start_label));
  }

  // Every word the robot can read uses only the label sets of the start's component. If the
  // automaton cannot accept over those in any order, no search can succeed: say so now,
  // instead of letting the heuristic's reverse searches flood the map to find out.
  const PaddedIndex start_padded = graph->Pad(request.start);
  const std::vector<std::uint8_t> reachable_labels =
      components->LabelsReachableFrom(start_padded, map.labels.label_sets.size());
  const bool may_accept =
      !graph->Safe(start_padded) || A.IsSink(q0) ||
      automaton::CanStillAccept(A, q0, static_cast<automaton::LetterId>(start_label),
                                [&](automaton::LetterId a) { return reachable_labels[a] != 0; });

  PlanResult out;
  out.dfa = shared_dfa;
  auto infeasible = [&](const std::vector<std::uint8_t>* reached) {
    const auto t_diagnosis = std::chrono::steady_clock::now();
    DiagnosisInput d;
    d.formula = &request.formula;
    d.labels = &map.labels;
    d.graph = graph.get();
    d.reachable_labels = &reachable_labels;
    d.start = request.start;
    d.dfa = &A;
    d.start_state = q0;
    d.start_state_given = request.start_state.has_value();
    d.reached = reached;
    out.status = PlanStatus::kInfeasible;
    out.diagnosis = DiagnoseInfeasible(d, cancel);
    out.timings.diagnose_ms = MsSince(t_diagnosis);
    return std::move(out);
  };
  if (!may_accept) {
    out.timings.prepare_ms = MsSince(t0);
    return infeasible(nullptr);
  }

  const LetterClasses classes = GroupLetters(A);
  ProductProblem problem;
  problem.graph = graph.get();
  problem.connectivity = request.connectivity;
  problem.letters = letters.get();
  problem.classes = &classes;
  problem.start = start_padded;
  problem.start_state = q0;
  problem.component = components->component;
  const bool astar = request.algorithm == PlanRequest::Algorithm::kAStar;
  std::optional<LtlHeuristic> heuristic;
  if (astar) {
    absl::StatusOr<LtlHeuristic> h = LtlHeuristic::Build(problem, cancel);
    if (!h.ok()) return h.status();
    heuristic.emplace(*std::move(h));
  }
  const double prepare_ms = MsSince(t0);

  absl::StatusOr<ProductPath> path = astar ? SearchProductAStar(problem, *heuristic, {}, cancel)
                                           : SearchProductDijkstra(problem, {}, cancel);
  if (!path.ok()) return path.status();

  out.expanded = path->stats.expanded;
  out.heuristic_fields = astar ? heuristic->fields_computed() : 0;
  out.heuristic_expanded = astar ? heuristic->field_expanded() : 0;
  out.heuristic_at_start = grid.resolution() * path->stats.start_h;
  out.states_per_cell = path->stats.distinct_cells > 0
                            ? static_cast<double>(path->stats.expanded) / path->stats.distinct_cells
                            : 0;
  // The per-state heuristic fields are reverse searches resumed by the forward search as it
  // needs them (cost_to_go_field.h); their time is part of search_ms.
  out.timings.prepare_ms = prepare_ms;
  out.timings.search_ms = path->stats.search_ms;
  if (!path->found) return infeasible(&path->reached);
  out.status = PlanStatus::kOk;
  out.cost = grid.resolution() * path->CostCells();
  out.cells.reserve(path->cells.size());
  for (PaddedIndex p : path->cells) out.cells.push_back(graph->Unpad(p));
  out.states = path->states;
  const std::vector<map::Cell> vertices = request.shortcut_waypoints
                                              ? ShortcutVertices(problem, out.cells, out.states)
                                              : CollinearVertices(out.cells);
  out.waypoints = CellCentres(vertices, grid.resolution(), grid.origin_x(), grid.origin_y());
  return out;
}

}  // namespace ltlcg::plan
