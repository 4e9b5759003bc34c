// Randomised: thousands of small maps x formulas. A* and product Dijkstra must agree on
// feasibility and on the optimal cost, and every returned path is checked independently
// (safe cells, legal moves, word accepted by direct LTL evaluation, cost recomputed), as are
// the shortcut waypoints (every segment's supercover safe).
#include <cmath>
#include <random>

#include "core/ltl/random_formula.h"
#include "core/plan/path_check.h"
#include "core/plan/task_planner.h"
#include "core/plan/waypoints.h"
#include "gtest/gtest.h"
#include "tests/unit/plan/plan_test_util.h"

namespace ltlcg::plan {
namespace {

TEST(RandomPlans, AStarMatchesProductDijkstraAndPathsCheckOut) {
  std::mt19937_64 rng(2024);
  const std::vector<std::string> aps = {"a", "b", "c"};
  ltl::RandomFormulaOptions opts;
  int feasible = 0, infeasible = 0, nontrivial = 0;
  for (int trial = 0; trial < 2500; ++trial) {
    const int w = 2 + static_cast<int>(rng() % 9), h = 2 + static_cast<int>(rng() % 9);
    const auto rows = testing::RandomRows(rng, w, h, 0.25, 0.2, "abc");
    auto map = testing::Prepare(rows);
    PlanRequest req;
    req.formula = ltl::RandomFormula(rng, aps, 1 + static_cast<int>(rng() % 9), opts);
    req.connectivity = rng() % 3 == 0 ? Connectivity::k4 : Connectivity::k8;
    req.start = {static_cast<int>(rng() % w), static_cast<int>(rng() % h)};
    auto astar = PlanTask(*map, req);
    ASSERT_TRUE(astar.ok()) << astar.status();
    req.algorithm = PlanRequest::Algorithm::kProductDijkstra;
    auto dijkstra = PlanTask(*map, req);
    ASSERT_TRUE(dijkstra.ok()) << dijkstra.status();
    const std::string what = "trial " + std::to_string(trial) + " " + req.formula.ToString();
    ASSERT_EQ(astar->status, dijkstra->status) << what;
    if (astar->status == PlanStatus::kInfeasible) {
      ++infeasible;
      EXPECT_FALSE(astar->diagnosis.empty()) << what;
      continue;
    }
    ++feasible;
    nontrivial += astar->cells.size() > 1;
    // Costs are recomputed from move counts, so equal-cost paths give identical doubles.
    EXPECT_EQ(astar->cost, dijkstra->cost) << what;
    EXPECT_LE(astar->expanded, dijkstra->expanded) << what;
    // The bound at the start is admissible, and Dijkstra reports none.
    EXPECT_LE(astar->heuristic_at_start, astar->cost) << what;
    EXPECT_GE(astar->heuristic_at_start, 0.0) << what;
    EXPECT_EQ(dijkstra->heuristic_at_start, 0.0) << what;
    const auto letters = map->labels.LetterNames();
    PathCheckInput in{w, h, 1.0, map->safe, map->labels.cell_label, &letters, req.connectivity};
    EXPECT_TRUE(CheckPlan(in, req.formula, astar->cells, astar->cost).ok())
        << what << ": " << CheckPlan(in, req.formula, astar->cells, astar->cost);
    EXPECT_TRUE(CheckPlan(in, req.formula, dijkstra->cells, dijkstra->cost).ok()) << what;
    ASSERT_EQ(astar->states.size(), astar->cells.size());
    // Waypoint segments never leave the safe cells.
    for (std::size_t i = 1; i < astar->waypoints.size(); ++i) {
      const map::Cell a{static_cast<int>(std::floor(astar->waypoints[i - 1][0])),
                        static_cast<int>(std::floor(astar->waypoints[i - 1][1]))};
      const map::Cell b{static_cast<int>(std::floor(astar->waypoints[i][0])),
                        static_cast<int>(std::floor(astar->waypoints[i][1]))};
      for (const map::Cell& c : SupercoverLine(a, b)) {
        EXPECT_TRUE(map->safe[c.row * w + c.col]) << what;
      }
    }
  }
  // The generator must exercise both outcomes and real paths.
  EXPECT_GT(feasible, 500);
  EXPECT_GT(infeasible, 100);
  EXPECT_GT(nontrivial, 200);
}

}  // namespace
}  // namespace ltlcg::plan
