// The LTL heuristic is consistent (h(x,q) <= d + h(x',q') on every product edge), zero on
// goals, and never above the optimal cost: checked exhaustively on random small problems.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "core/automaton/build_planning_dfa.h"
#include "core/ltl/random_formula.h"
#include "core/plan/ltl_heuristic.h"
#include "core/plan/product_search.h"
#include "gtest/gtest.h"
#include "tests/unit/plan/plan_test_util.h"

namespace ltlcg::plan {
namespace {

// Every padded cell's class, for reading the heuristic's values (keyed by class) in the checks.
std::vector<std::int32_t> CellClasses(const ProductProblem& problem) {
  std::vector<std::int32_t> out(problem.letters->of_cell.size());
  for (std::size_t p = 0; p < out.size(); ++p) {
    out[p] = problem.ClassAt(static_cast<PaddedIndex>(p));
  }
  return out;
}

TEST(LtlHeuristic, ConsistentAndAdmissibleOnRandomProblems) {
  std::mt19937_64 rng(11);
  const std::vector<std::string> aps = {"a", "b", "c"};
  ltl::RandomFormulaOptions opts;
  int checked_edges = 0, informative = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int w = 3 + static_cast<int>(rng() % 7), h = 3 + static_cast<int>(rng() % 7);
    auto map = testing::Prepare(testing::RandomRows(rng, w, h, 0.2, 0.25, "abc"));
    const ltl::Formula f = ltl::RandomFormula(rng, aps, 2 + static_cast<int>(rng() % 7), opts);
    auto dfa = automaton::BuildPlanningDfa(f, map->labels.LetterNames());
    ASSERT_TRUE(dfa.ok()) << dfa.status();
    const LetterClasses lc = GroupLetters(*dfa);
    const Connectivity conn = trial % 2 ? Connectivity::k4 : Connectivity::k8;
    ProductProblem problem{
        map->graph.get(), conn, map->letters.get(), &lc, map->graph->Pad({0, 0}), 0, {}};
    const std::vector<std::int32_t> cls = CellClasses(problem);
    // Every third trial knows the components, as PlanTask's problems do: the bound must then
    // hold on the start's component, the only cells the search can reach.
    const std::vector<std::int32_t>& comp = map->components->component;
    const bool restricted = trial % 3 == 0 && comp[problem.start] >= 0;
    if (restricted) problem.component = comp;
    auto heur = LtlHeuristic::Build(problem);
    ASSERT_TRUE(heur.ok()) << heur.status();
    const GridGraph& g = *map->graph;
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) {
        const PaddedIndex p = g.Pad({c, r});
        if (!g.Safe(p)) continue;
        if (restricted && comp[p] != comp[problem.start]) continue;
        for (StateId q = 0; q < lc.num_states; ++q) {
          if (lc.IsSink(q)) continue;
          const double hv = heur->Value(p, q, cls[p]);
          if (lc.Stop(q, cls[p])) {
            EXPECT_EQ(hv, 0.0);
          }
          if (std::isfinite(hv) && hv > 0) ++informative;
          g.ForEachMove(p, conn, [&](PaddedIndex n, int dir) {
            const StateId q2 = lc.Next(q, cls[n]);
            if (lc.IsSink(q2)) return;
            const double h2 = heur->Value(n, q2, cls[n]);
            ++checked_edges;
            EXPECT_LE(hv, GridGraph::StepCost(dir) + h2 + 1e-4)
                << f.ToString() << " trial " << trial;
          });
          // Admissible: never above the optimal cost found by product Dijkstra from here.
          ProductProblem from = problem;
          from.start = p;
          from.start_state = q;
          if ((r * w + c + q) % 7 == 0) {
            auto d = SearchProductDijkstra(from);
            ASSERT_TRUE(d.ok());
            if (d->found) {
              EXPECT_LE(hv, d->CostCells() + 1e-4) << f.ToString();
            }
          }
        }
      }
    }
  }
  EXPECT_GT(checked_edges, 10000);
  EXPECT_GT(informative, 1000);  // the bound is not trivially zero
}

TEST(LtlHeuristic, ConsistentWithSeveralSearchesPerStateAndRefinedSeeds) {
  // Maps large enough that a state gets several reverse searches (entries more than
  // kNewFieldDistance apart) whose seeds are refined differently; nodes are asked in random
  // order, as a search would ask them, and every edge out of a node is checked right after.
  std::mt19937_64 rng(23);
  const std::vector<std::string> aps = {"a", "b", "c"};
  const std::vector<ltl::Formula> formulas = {
      ltl::Formula::Finally(ltl::Formula::And(
          ltl::Formula::Ap("a"),
          ltl::Formula::Finally(ltl::Formula::And(ltl::Formula::Ap("b"),
                                                  ltl::Formula::Finally(ltl::Formula::Ap("c")))))),
      ltl::Formula::And(ltl::Formula::Finally(ltl::Formula::Ap("a")),
                        ltl::Formula::Finally(ltl::Formula::Ap("b"))),
  };
  int checked_edges = 0, several = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 40 + static_cast<int>(rng() % 40), h = 40 + static_cast<int>(rng() % 40);
    auto map = testing::Prepare(testing::RandomRows(rng, w, h, 0.15, 0.03, "abc"));
    const ltl::Formula& f = formulas[trial % formulas.size()];
    auto dfa = automaton::BuildPlanningDfa(f, map->labels.LetterNames());
    ASSERT_TRUE(dfa.ok()) << dfa.status();
    const LetterClasses lc = GroupLetters(*dfa);
    const GridGraph& g = *map->graph;
    const Connectivity conn = trial % 3 ? Connectivity::k8 : Connectivity::k4;
    std::vector<PaddedIndex> cells;
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) {
        if (g.Safe(g.Pad({c, r}))) cells.push_back(g.Pad({c, r}));
      }
    }
    if (cells.empty()) continue;
    const PaddedIndex start = cells[rng() % cells.size()];
    ProductProblem problem{&g, conn, map->letters.get(), &lc, start, 0, {}};
    const std::vector<std::int32_t> cls = CellClasses(problem);
    problem.start_state = lc.Next(dfa->initial, cls[start]);
    // The nodes the search can reach: states reachable from the start state (the bound is
    // built for those only).
    std::vector<std::uint8_t> reachable(lc.num_states, 0);
    std::vector<StateId> todo = {problem.start_state};
    reachable[problem.start_state] = 1;
    while (!todo.empty()) {
      const StateId q = todo.back();
      todo.pop_back();
      for (std::int32_t k = 0; k < lc.num_classes; ++k) {
        if (!reachable[lc.Next(q, k)]) reachable[lc.Next(q, k)] = 1, todo.push_back(lc.Next(q, k));
      }
    }
    std::vector<std::pair<PaddedIndex, StateId>> nodes;
    for (PaddedIndex p : cells) {
      for (StateId q = 0; q < lc.num_states; ++q) {
        if (reachable[q] && !lc.IsSink(q)) nodes.push_back({p, q});
      }
    }
    std::shuffle(nodes.begin(), nodes.end(), rng);
    auto heur = LtlHeuristic::Build(problem);
    ASSERT_TRUE(heur.ok()) << heur.status();
    for (const auto& [p, q] : nodes) {
      const double hv = heur->Value(p, q, cls[p]);
      g.ForEachMove(p, conn, [&](PaddedIndex n, int dir) {
        const StateId q2 = lc.Next(q, cls[n]);
        if (lc.IsSink(q2)) return;
        const double h2 = heur->Value(n, q2, cls[n]);
        ++checked_edges;
        EXPECT_LE(hv, GridGraph::StepCost(dir) + h2 + 1e-4) << f.ToString() << " trial " << trial;
      });
    }
    several += heur->fields_computed() > lc.num_states;
  }
  EXPECT_GT(checked_edges, 100000);
  EXPECT_GT(several, 3);  // the case this test is about really happens
}

// The 8-connected product problem of `f` on an ASCII map, starting at `start` in the state
// after reading its cell, with the map, letter classes and cell classes it points into (so it
// must stay where it is made).
struct AsciiProblem {
  std::shared_ptr<const PreparedMap> map;
  LetterClasses lc;
  std::vector<std::int32_t> cls;
  ProductProblem problem;
};
std::unique_ptr<AsciiProblem> MakeAsciiProblem(const std::vector<std::string>& rows,
                                               const ltl::Formula& f, map::Cell start) {
  auto out = std::make_unique<AsciiProblem>();
  out->map = testing::Prepare(rows);
  auto dfa = automaton::BuildPlanningDfa(f, out->map->labels.LetterNames());
  if (!dfa.ok()) return nullptr;
  out->lc = GroupLetters(*dfa);
  const PaddedIndex s = out->map->graph->Pad(start);
  out->problem = {
      out->map->graph.get(), Connectivity::k8, out->map->letters.get(), &out->lc, s, 0, {}};
  out->cls = CellClasses(out->problem);
  out->problem.start_state = out->lc.Next(dfa->initial, out->cls[s]);
  return out;
}

// A* with `heur` finds a path, at product Dijkstra's cost.
void ExpectOptimal(const ProductProblem& problem, LtlHeuristic& heur) {
  auto astar = SearchProductAStar(problem, heur);
  auto dijkstra = SearchProductDijkstra(problem);
  ASSERT_TRUE(astar.ok() && dijkstra.ok());
  ASSERT_TRUE(astar->found && dijkstra->found);
  EXPECT_DOUBLE_EQ(astar->CostCells(), dijkstra->CostCells());
}

TEST(LtlHeuristic, SequenceBoundChainsLabelDistances) {
  // a at 0, b at 6, c at 12 on one row; from the start at 3, F(a & F(b & F c)) costs
  // 3 + 6 + 6 = 15, and the label-graph bound sees all of it.
  auto f = ltl::Formula::Finally(
      ltl::Formula::And(ltl::Formula::Ap("a"),
                        ltl::Formula::Finally(ltl::Formula::And(
                            ltl::Formula::Ap("b"), ltl::Formula::Finally(ltl::Formula::Ap("c"))))));
  auto made = MakeAsciiProblem({"a.....b.....c"}, f, {3, 0});
  ASSERT_NE(made, nullptr);
  const auto& [map, lc, cls, problem] = *made;
  const PaddedIndex start = problem.start;
  const StateId q0 = problem.start_state;
  auto heur = LtlHeuristic::Build(problem);
  ASSERT_TRUE(heur.ok());
  EXPECT_NEAR(heur->Value(start, q0, cls[start]), 15.0, 1e-4);
  auto astar = SearchProductAStar(problem, *heur);
  ASSERT_TRUE(astar.ok());
  ASSERT_TRUE(astar->found);
  EXPECT_DOUBLE_EQ(astar->CostCells(), 15.0);
  // A perfect bound on a corridor: only the path itself is expanded.
  EXPECT_LE(astar->stats.expanded, 16);
}

TEST(LtlHeuristic, RegionsKeepTheirOwnDistances) {
  // Two a's: the nearer (col 0) is 11 from b, the farther (col 5) only 6. Per region the bound
  // from the start (col 2) is exact, 3 + 6 = 9; per label class it would be 2 + 6 = 8.
  auto f = ltl::Formula::Finally(
      ltl::Formula::And(ltl::Formula::Ap("a"), ltl::Formula::Finally(ltl::Formula::Ap("b"))));
  auto made = MakeAsciiProblem({"a.s..a.....b"}, f, {2, 0});
  ASSERT_NE(made, nullptr);
  const auto& [map, lc, cls, problem] = *made;
  const PaddedIndex start = problem.start;
  const StateId q0 = problem.start_state;
  auto heur = LtlHeuristic::Build(problem);
  ASSERT_TRUE(heur.ok());
  EXPECT_EQ(heur->num_regions(), 3);  // two a, one b: free space is never an event here
  EXPECT_NEAR(heur->Value(start, q0, cls[start]), 9.0, 1e-4);
}

TEST(LtlHeuristic, RegionBoxesSpanEveryRowRun) {
  // One a region made of runs on three rows, cols 0..5; b at col 8 of the last row. The box gap
  // is 3 (cols 5 -> 8); a box that missed the end of the last run would give 6. So
  // g(a region, before a) = 0 + c(a, b) = 3 checks that the box spans every run.
  auto f = ltl::Formula::Finally(
      ltl::Formula::And(ltl::Formula::Ap("a"), ltl::Formula::Finally(ltl::Formula::Ap("b"))));
  auto made = MakeAsciiProblem({"aaa......", "..a......", "..aaaa..b"}, f, {8, 0});
  ASSERT_NE(made, nullptr);
  const auto& [map, lc, cls, problem] = *made;
  auto heur = LtlHeuristic::Build(problem);
  ASSERT_TRUE(heur.ok());
  EXPECT_EQ(heur->num_regions(), 2);
  const GridGraph& g = *map->graph;
  for (map::Cell a : {map::Cell{0, 0}, map::Cell{2, 1}, map::Cell{5, 2}}) {
    EXPECT_NEAR(heur->Potential(g.Pad(a), problem.start_state), 3.0, 1e-9);
  }
  EXPECT_EQ(heur->Potential(g.Pad({4, 0}), problem.start_state),
            std::numeric_limits<double>::infinity());  // free space is no region here
}

TEST(LtlHeuristic, AFinishedStateAddsNoRegions) {
  // F a & G !c: once a is reached every class but c stops the task, so the state after a is
  // finished (h = 0 on all its nodes) and free space must not become a region of its events.
  const ltl::Formula f =
      ltl::Formula::And(ltl::Formula::Finally(ltl::Formula::Ap("a")),
                        ltl::Formula::Globally(ltl::Formula::Not(ltl::Formula::Ap("c"))));
  auto made = MakeAsciiProblem({"......", ".a..c.", "......"}, f, {5, 0});
  ASSERT_NE(made, nullptr);
  const auto& [map, lc, cls, problem] = *made;
  auto heur = LtlHeuristic::Build(problem);
  ASSERT_TRUE(heur.ok());
  EXPECT_EQ(heur->num_regions(), 1);  // the a cell only
  const GridGraph& g = *map->graph;
  const PaddedIndex a = g.Pad({1, 1});
  const StateId done = lc.Next(problem.start_state, cls[a]);
  ASSERT_NE(done, problem.start_state);
  for (map::Cell c : {map::Cell{0, 0}, map::Cell{1, 1}, map::Cell{5, 2}}) {
    EXPECT_EQ(heur->Value(g.Pad(c), done, cls[g.Pad(c)]), 0.0f);
  }
  // (5,0) -> (1,1): 4 columns, 1 row.
  EXPECT_NEAR(heur->Value(problem.start, problem.start_state, cls[problem.start]), 3 + kSqrt2,
              1e-4);
  ExpectOptimal(problem, *heur);
}

TEST(LtlHeuristic, TooManyRegionsFallBackToWholeClasses) {
  // 35 x 35 isolated a cells (more than kMaxRegions) and one b: the regions become whole
  // classes, listed by the scan instead of the flood fill, and A* stays optimal.
  std::vector<std::string> rows(70, std::string(70, '.'));
  for (int r = 0; r < 70; r += 2) {
    for (int c = 0; c < 70; c += 2) rows[r][c] = 'a';
  }
  rows[69][69] = 'b';
  const ltl::Formula f = ltl::Formula::Finally(
      ltl::Formula::And(ltl::Formula::Ap("a"), ltl::Formula::Finally(ltl::Formula::Ap("b"))));
  auto made = MakeAsciiProblem(rows, f, {1, 1});
  ASSERT_NE(made, nullptr);
  const auto& [map, lc, cls, problem] = *made;
  auto heur = LtlHeuristic::Build(problem);
  ASSERT_TRUE(heur.ok());
  EXPECT_EQ(heur->num_regions(), 2);
  // g of the a class before a: the gap between the a class's box (cols and rows 0..68) and b
  // at (69, 69), one diagonal step; per-cell regions would give (0, 0) its own 69 sqrt 2.
  EXPECT_NEAR(heur->Potential(map->graph->Pad({0, 0}), problem.start_state), kSqrt2, 1e-9);
  ExpectOptimal(problem, *heur);
}

TEST(LtlHeuristic, RejectsLetterClassesOutOfRangeAndLettersOfAnotherGrid) {
  auto f = ltl::Formula::Finally(ltl::Formula::Ap("a"));
  auto made = MakeAsciiProblem({"..a.."}, f, {0, 0});
  ASSERT_NE(made, nullptr);
  for (std::int32_t bad : {-1, made->lc.num_classes}) {
    LetterClasses lc = made->lc;
    lc.class_of_letter.back() = bad;
    ProductProblem problem = made->problem;
    problem.classes = &lc;
    auto heur = LtlHeuristic::Build(problem);
    EXPECT_EQ(heur.status().code(), absl::StatusCode::kInvalidArgument) << bad;
    EXPECT_NE(heur.status().message().find("out of range"), std::string::npos);
  }
  CellLetters short_letters = *made->map->letters;
  short_letters.of_cell.pop_back();
  ProductProblem problem = made->problem;
  problem.letters = &short_letters;
  auto heur = LtlHeuristic::Build(problem);
  EXPECT_EQ(heur.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(heur.status().message().find("cell letters"), std::string::npos);
  EXPECT_TRUE(LtlHeuristic::Build(made->problem).ok());
}

TEST(LtlHeuristic, SeedsAreRefinedAroundWalls) {
  // a and b face each other across a wall: 2 apart as the crow flies (octile), 10 by the grid
  // (down column 3, along the bottom row, up column 5; no corner cutting at the wall's foot).
  // Eq. 5's g after a only knows the octile 2, but the start state's search refines its seed
  // at a with the next state's search, which goes around the wall, so the bound at the start
  // is exact: 3 to a, then 10 to b.
  auto f = ltl::Formula::Finally(
      ltl::Formula::And(ltl::Formula::Ap("a"), ltl::Formula::Finally(ltl::Formula::Ap("b"))));
  auto made = MakeAsciiProblem({"...a#b...",  //
                                "....#....",  //
                                "....#....",  //
                                "....#....",  //
                                "........."},
                               f, {0, 0});
  ASSERT_NE(made, nullptr);
  const auto& [map, lc, cls, problem] = *made;
  const PaddedIndex start = problem.start;
  const StateId q0 = problem.start_state;
  auto heur = LtlHeuristic::Build(problem);
  ASSERT_TRUE(heur.ok());
  const PaddedIndex a = map->graph->Pad({3, 0});
  EXPECT_NEAR(heur->Potential(a, lc.Next(q0, cls[a])), 2.0, 1e-9);
  EXPECT_NEAR(heur->Value(start, q0, cls[start]), 13.0, 1e-4);
  auto astar = SearchProductAStar(problem, *heur);
  ASSERT_TRUE(astar.ok());
  ASSERT_TRUE(astar->found);
  EXPECT_DOUBLE_EQ(astar->CostCells(), 13.0);
}

}  // namespace
}  // namespace ltlcg::plan
