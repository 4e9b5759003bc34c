// The planning benchmark of issue 3 section 4, shared by `ltlcg bench plan` and
// tests/bench/bench_plan.cc: generated maps (n x n cells, P propositions as clustered objects,
// sparse walls) with formulas of growing size (sequences of 2..8 objectives, avoidance,
// until, disjunction), plus the maps of ../shared/bench with their formulas and starts.
//
// Each case runs, in one process and one after another on the same prepared map: product A*
// (prepare = map preparation + automaton + heuristic, search), product Dijkstra (same graph,
// h = 0; the cost must be identical), the chained 2D lower bound (2D A* between the A* path's
// visit targets, from the robot's side and again from each segment's end), and one plain
// 8-connected Dijkstra flood from the start (the yardstick).
// All of that repeats for a few rounds and the reported times are each variant's median: the
// first round of a case pays the first touch of its memory (page faults cost about 4 ms per
// MB on the VMs this runs on), which a long-running planning service pays once, not per plan.
// The first round's A* total and flood are reported too.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/ltl/formula.h"
#include "core/map/semantic_grid.h"
#include "core/plan/task_planner.h"
#include "nlohmann/json.hpp"

namespace ltlcg::plan {

struct BenchCase {
  std::string name;
  std::shared_ptr<const map::SemanticGrid> grid;
  ltl::Formula formula;
  map::Cell start;
  Connectivity connectivity = Connectivity::k8;
};

// n x n map, resolution 0.5 m, `propositions` classes p0..p{P-1} (each 3 object blobs of
// 3 x 3 cells, radius 1 m), sparse wall segments; deterministic in `seed`.
absl::StatusOr<std::shared_ptr<const map::SemanticGrid>> GenerateBenchMap(int n, int propositions,
                                                                          std::uint64_t seed);

// The generated cases for one map size: 4 propositions (sequence of 2, avoidance, until,
// disjunction), 16 (sequence of 4) and 64 (sequence of 8).
absl::StatusOr<std::vector<BenchCase>> GeneratedCases(int n, std::uint64_t seed = 1);

// The five cases of ../shared/bench/README.md; `bench_dir` is that folder.
absl::StatusOr<std::vector<BenchCase>> SharedBenchCases(const std::string& bench_dir);

struct BenchRow {
  std::string name;
  std::int64_t cells = 0;
  std::int32_t propositions = 0;
  std::string formula;
  std::string status;  // OK | INFEASIBLE
  std::int32_t automaton_states = 0;
  // search_ms includes the diagnosis when the status is INFEASIBLE.
  double map_prepare_ms = 0, task_prepare_ms = 0, search_ms = 0;
  std::int64_t expanded = 0;
  std::int64_t heuristic_expanded = 0;  // cells expanded by the heuristic's reverse searches
  double heuristic_at_start = 0;        // h at the start node (m); <= cost
  double cost = 0;
  bool dijkstra_run = false;
  std::string dijkstra_status;  // OK | INFEASIBLE, when run
  double dijkstra_ms = 0, dijkstra_cost = 0;
  std::int64_t dijkstra_expanded = 0;
  // The chained searches need the A* path's visit targets: only run when the status is OK.
  bool chained_run = false;
  double chained_ms = 0, chained_cost = 0;
  std::int64_t chained_expanded = 0;
  // The same segments searched from their ends (ChainDirection::kFromGoal): not a target,
  // but how much of the A* / chained ratio is the direction the heuristic searches in.
  double chained_from_goals_ms = 0, chained_from_goals_cost = 0;
  std::int64_t chained_from_goals_expanded = 0;
  double flood_ms = 0;
  std::int64_t flood_settled = 0;
  // Times above are medians over `rounds`; these are the first (cold) round's.
  std::int32_t rounds = 0;
  double first_total_ms = 0, first_flood_ms = 0;

  double total_ms() const { return map_prepare_ms + task_prepare_ms + search_ms; }
  // The planner's own work once the map is prepared (automaton, heuristic, search), the
  // figure compared with the chained 2D searches.
  double plan_ms() const { return task_prepare_ms + search_ms; }
  // The ratios the report prints and the targets are stated in (0 where the denominator was
  // not measured).
  double total_over_flood() const { return Ratio(total_ms(), flood_ms); }
  double first_total_over_flood() const { return Ratio(first_total_ms, first_flood_ms); }
  double expanded_over_dijkstra() const {
    return Ratio(static_cast<double>(expanded), static_cast<double>(dijkstra_expanded));
  }
  double search_over_chained() const { return Ratio(search_ms, chained_ms); }
  double plan_over_chained() const { return Ratio(plan_ms(), chained_ms); }
  double start_h_over_cost() const { return Ratio(heuristic_at_start, cost); }

 private:
  static double Ratio(double numerator, double denominator) {
    return denominator > 0 ? numerator / denominator : 0;
  }
};

struct BenchOptions {
  // Rounds of the whole case (each variant once per round); times are medians over them.
  int rounds = 3;
  // Product Dijkstra is skipped (dijkstra_run = false) when cells x automaton states exceeds
  // this, as its memory would dominate the machine.
  std::int64_t max_dijkstra_nodes = std::int64_t{1} << 26;
};

// Errors: the map or the formula fails to prepare, or A* differs between rounds (INTERNAL).
absl::StatusOr<BenchRow> RunBenchCase(const BenchCase& c, const BenchOptions& options = {});

// Whether two of a row's costs (metres) are the same: costs are resolution x (straight +
// sqrt 2 x diagonal moves), so equal move counts give equal costs up to the rounding of
// summing steps, and different counts differ far above the tolerance (1e-9 relative).
bool SameBenchCost(double a, double b);

// Product Dijkstra ran and found what product A* found: the same status and the same cost.
bool DijkstraAgrees(const BenchRow& row);

// The cross-checks a row must pass, one sentence per failure (empty: all hold): product A*
// found what product Dijkstra found (status, and the same cost), the chained 2D searches cost
// at most the A* path (they are a lower bound of it) and the same from either end, and h at
// the start is at most the cost (the heuristic is admissible). A benchmark that reports times for
// wrong answers would compare nothing, so `ltlcg bench plan` fails when any of these does.
std::vector<std::string> BenchRowFailures(const BenchRow& row);

// Issue 3 section 4's targets, judged on one row. Unlike the cross-checks these are goals,
// not correctness: a missed target is reported, it does not fail the bench. Each verdict is
// empty where its target does not apply to the row.
struct BenchTargetVerdicts {
  // prepare_ms + search_ms (map and task preparation, search) at most one plain 8-connected
  // Dijkstra flood of the same map from the same start.
  bool within_flood = false;
  // The same answer as product Dijkstra (DijkstraAgrees); when Dijkstra ran.
  std::optional<bool> same_cost_as_dijkstra;
  // Forward A* expansions at most a fifth of product Dijkstra's; when both found a path.
  std::optional<bool> expanded_within_fifth_of_dijkstra;
  // task prepare + search at most 3x the chained 2D searches; when the chain ran and took a
  // measurable time.
  std::optional<bool> plan_within_3x_chained;
};
BenchTargetVerdicts JudgeBenchTargets(const BenchRow& row);

// How many rows meet each target, and which miss it with what ratio, as lines for the end of
// the text report ("total <= flood: 27 of 29 (misses: gen100/P64/seq8 2.17, ...)").
std::vector<std::string> BenchTargetSummary(const std::vector<BenchRow>& rows);

// The row as JSON (the `ltlcg bench plan --json` array's element), its failures and target
// verdicts included.
nlohmann::ordered_json BenchRowToJson(const BenchRow& row);

}  // namespace ltlcg::plan
