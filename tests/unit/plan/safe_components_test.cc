// SafeComponents (connected safe cells and their label sets) and the planner's reachability
// pre-check built on it: components agree with a flood under both connectivities, and a task
// the pre-check rejects has no accepting path in the full product graph either.
#include "core/plan/safe_components.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/automaton/accepts_over.h"
#include "core/automaton/build_planning_dfa.h"
#include "core/ltl/parser.h"
#include "core/ltl/random_formula.h"
#include "core/plan/grid_search.h"
#include "core/plan/letter_classes.h"
#include "core/plan/product_problem.h"
#include "core/plan/product_search.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/unit/plan/plan_test_util.h"

namespace ltlcg::plan {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::Prepare;

std::uint32_t LabelOf(const PreparedMap& m, map::Cell c) {
  return m.labels.cell_label[static_cast<std::size_t>(c.row) * m.grid->width() + c.col];
}

TEST(SafeComponents, WallsAndCornersSeparateAndEachComponentKnowsItsLabels) {
  // Left room (a, free), right room (b, free); (2,3) and (3,2) touch only at a corner, which
  // no move may cut, so they stay in separate components.
  auto m = Prepare({"a.#..", "..#.b", "..#..", "...#."});
  const GridGraph& g = *m->graph;
  const SafeComponents& sc = *m->components;
  const auto comp = [&](int col, int row) { return sc.component[g.Pad({col, row})]; };
  EXPECT_EQ(comp(2, 0), -1);  // a wall
  EXPECT_EQ(comp(0, 0), comp(2, 3));
  EXPECT_EQ(comp(3, 0), comp(3, 2));
  EXPECT_EQ(comp(3, 0), comp(4, 3));
  EXPECT_NE(comp(0, 0), comp(3, 0));
  EXPECT_EQ(sc.num_components(), 2);
  EXPECT_EQ(sc.largest_component_cells, 9);  // left: 6 + 3 cells; right: 7
  const std::uint32_t free = LabelOf(*m, {1, 1}), a = LabelOf(*m, {0, 0}), b = LabelOf(*m, {4, 1});
  std::vector<std::uint32_t> left = {free, a}, right = {free, b};
  std::sort(left.begin(), left.end());
  std::sort(right.begin(), right.end());
  EXPECT_THAT(sc.LabelsOf(comp(0, 0)), ::testing::ElementsAreArray(left));
  EXPECT_THAT(sc.LabelsOf(comp(4, 1)), ::testing::ElementsAreArray(right));
  const auto reach = sc.LabelsReachableFrom(g.Pad({1, 3}), m->labels.label_sets.size());
  EXPECT_TRUE(reach[a]);
  EXPECT_TRUE(reach[free]);
  EXPECT_FALSE(reach[b]);
  // From a wall nothing is reachable.
  EXPECT_THAT(sc.LabelsReachableFrom(g.Pad({2, 0}), 3), ElementsAre(0, 0, 0));
}

TEST(SafeComponents, ACheckerboardIsOneComponentPerSafeCell) {
  // Diagonal neighbours without a safe orthogonal cell between them never connect.
  std::vector<std::string> rows;
  for (int r = 0; r < 20; ++r) {
    std::string row;
    for (int c = 0; c < 20; ++c) row += (r + c) % 2 ? '#' : ((r * 20 + c) % 3 ? '.' : 'a');
    rows.push_back(row);
  }
  auto m = Prepare(rows);
  const SafeComponents& sc = *m->components;
  ASSERT_EQ(sc.num_components(), 200);
  for (std::int32_t c = 0; c < sc.num_components(); ++c) EXPECT_EQ(sc.LabelsOf(c).size(), 1u);
  EXPECT_EQ(sc.label_ids.size(), 200u);
  EXPECT_EQ(sc.largest_component_cells, 1);
}

TEST(SafeComponents, MatchTheFloodUnderBothConnectivitiesOnRandomMaps) {
  std::mt19937_64 rng(77);
  for (int trial = 0; trial < 400; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 14), h = 1 + static_cast<int>(rng() % 14);
    auto m = Prepare(testing::RandomRows(rng, w, h, 0.35, 0.2, "ab"));
    const GridGraph& g = *m->graph;
    const SafeComponents& sc = *m->components;
    // The largest component's size, counted cell by cell (ComputeSafeComponents counts runs).
    std::vector<std::int64_t> cells(static_cast<std::size_t>(sc.num_components()), 0);
    for (std::int32_t id : sc.component) {
      if (id >= 0) ++cells[id];
    }
    EXPECT_EQ(sc.largest_component_cells,
              cells.empty() ? 0 : *std::max_element(cells.begin(), cells.end()))
        << "trial " << trial;
    const map::Cell start{static_cast<int>(rng() % w), static_cast<int>(rng() % h)};
    if (!g.Safe(start)) continue;
    for (Connectivity conn : {Connectivity::k4, Connectivity::k8}) {
      auto flood = DijkstraFlood(g, conn, g.Pad(start));
      ASSERT_TRUE(flood.ok());
      EXPECT_LE(std::count_if(flood->dist.begin(), flood->dist.end(),
                              [](double d) { return std::isfinite(d); }),
                sc.largest_component_cells);
      for (int r = 0; r < h; ++r) {
        for (int c = 0; c < w; ++c) {
          const PaddedIndex p = g.Pad({c, r});
          const bool same = sc.component[p] >= 0 && sc.component[p] == sc.component[g.Pad(start)];
          EXPECT_EQ(std::isfinite(flood->dist[p]), same)
              << "trial " << trial << " cell " << c << "," << r;
        }
      }
    }
  }
}

TEST(SafeComponents, WideRowsOfLongRunsMatchAFloodCellByCellWithTheirLabels) {
  // Rows of 9 to 60 cells with long free and wall runs (the labelling skips runs eight cells at
  // a time), against a 4-connected flood per component: same partition, same label lists.
  std::mt19937_64 rng(78);
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 9 + static_cast<int>(rng() % 52), h = 1 + static_cast<int>(rng() % 12);
    std::vector<std::string> rows;
    for (int r = 0; r < h; ++r) {
      std::string row;
      while (static_cast<int>(row.size()) < w) {
        const char kind = "..#a"[rng() % 4];
        row.append(1 + rng() % 12, kind);
      }
      row.resize(static_cast<std::size_t>(w));
      rows.push_back(row);
    }
    auto m = Prepare(rows);
    const GridGraph& g = *m->graph;
    const SafeComponents& sc = *m->components;
    std::vector<std::int32_t> reference(g.padded_size(), -1);
    std::vector<std::vector<std::uint32_t>> labels;
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) {
        const PaddedIndex p0 = g.Pad({c, r});
        if (!g.Safe(p0) || reference[p0] >= 0) continue;
        const auto id = static_cast<std::int32_t>(labels.size());
        labels.emplace_back();
        std::vector<PaddedIndex> stack{p0};
        reference[p0] = id;
        while (!stack.empty()) {
          const PaddedIndex p = stack.back();
          stack.pop_back();
          labels[id].push_back(LabelOf(*m, g.Unpad(p)));
          for (int off : {1, -1, g.stride(), -g.stride()}) {
            const PaddedIndex n = p + off;
            if (g.Safe(n) && reference[n] < 0) {
              reference[n] = id;
              stack.push_back(n);
            }
          }
        }
        std::sort(labels[id].begin(), labels[id].end());
        labels[id].erase(std::unique(labels[id].begin(), labels[id].end()), labels[id].end());
      }
    }
    // Both number components in order of their first cell, row by row.
    ASSERT_EQ(sc.component, reference) << "trial " << trial;
    ASSERT_EQ(sc.num_components(), static_cast<std::int32_t>(labels.size()));
    for (std::int32_t c = 0; c < sc.num_components(); ++c) {
      EXPECT_EQ(std::vector<std::uint32_t>(sc.LabelsOf(c).begin(), sc.LabelsOf(c).end()), labels[c])
          << "trial " << trial << " component " << c;
    }
  }
}

TEST(ReachabilityPreCheck, RejectsWithoutSearchingAndNamesWhatIsOutOfReach) {
  auto m = Prepare({"a..#b", "...#.", "...#c"});
  PlanRequest req;
  req.formula = *ltl::ParseFormula("F a & F b");
  req.start = {1, 1};
  auto r = PlanTask(*m, req);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, PlanStatus::kInfeasible);
  EXPECT_EQ(r->expanded, 0);
  EXPECT_EQ(r->heuristic_expanded, 0);
  EXPECT_THAT(r->diagnosis, HasSubstr("'b' is on the map but on no safe cell reachable"));
  // The same start with a task the reachable cells can do is searched as before.
  req.formula = *ltl::ParseFormula("F a");
  auto ok = PlanTask(*m, req);
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->status, PlanStatus::kOk);
  EXPECT_GT(ok->expanded, 0);
}

// The pre-check is sound: whenever it rejects, product Dijkstra over the whole product graph
// (no pre-check, no heuristic) finds no accepting path either.
TEST(ReachabilityPreCheck, NeverRejectsAFeasibleTask) {
  std::mt19937_64 rng(4242);
  const std::vector<std::string> aps = {"a", "b", "c"};
  ltl::RandomFormulaOptions opts;
  int rejected = 0, passed = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const int w = 2 + static_cast<int>(rng() % 9), h = 2 + static_cast<int>(rng() % 9);
    auto m = Prepare(testing::RandomRows(rng, w, h, 0.35, 0.2, "abc"));
    const ltl::Formula f = ltl::RandomFormula(rng, aps, 1 + static_cast<int>(rng() % 9), opts);
    const map::Cell start{static_cast<int>(rng() % w), static_cast<int>(rng() % h)};
    const GridGraph& g = *m->graph;
    if (!g.Safe(start)) continue;
    auto dfa = automaton::BuildPlanningDfa(f, m->labels.LetterNames());
    ASSERT_TRUE(dfa.ok()) << dfa.status();
    const auto start_label = static_cast<automaton::LetterId>(LabelOf(*m, start));
    const automaton::StateId q0 = dfa->Next(dfa->initial, start_label);
    const auto reach =
        m->components->LabelsReachableFrom(g.Pad(start), m->labels.label_sets.size());
    // The rule PlanTask applies to a safe start.
    const bool may_accept = automaton::CanStillAccept(
        *dfa, q0, start_label, [&](automaton::LetterId a) { return reach[a] != 0; });
    if (may_accept) {
      ++passed;
      continue;
    }
    ++rejected;
    const LetterClasses classes = GroupLetters(*dfa);
    for (Connectivity conn : {Connectivity::k4, Connectivity::k8}) {
      ProductProblem problem{&g, conn, m->letters.get(), &classes, g.Pad(start), q0, {}};
      auto path = SearchProductDijkstra(problem);
      ASSERT_TRUE(path.ok()) << path.status();
      EXPECT_FALSE(path->found) << "trial " << trial << " " << f.ToString();
    }
    PlanRequest req;
    req.formula = f;
    req.start = start;
    auto planned = PlanTask(*m, req);
    ASSERT_TRUE(planned.ok());
    EXPECT_EQ(planned->status, PlanStatus::kInfeasible);
    EXPECT_EQ(planned->expanded, 0);
  }
  // Both outcomes must be exercised.
  EXPECT_GT(rejected, 100);
  EXPECT_GT(passed, 300);
}

}  // namespace
}  // namespace ltlcg::plan
