// The resumable reverse search of cost_to_go_field.h: exact against a brute-force Bellman
// fixed point on random grids, whatever order the questions come in, with seeds refined on
// the way too, and lazy (a question near the target does not flood the map, a seed that only
// looked cheap is not expanded).
#include "core/plan/cost_to_go_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "absl/status/statusor.h"
#include "gtest/gtest.h"

namespace ltlcg::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Kind = CostToGoField::Kind;

// F(x) = min over moves step + V(y) by repeated relaxation until nothing changes.
std::vector<double> BruteForce(const GridGraph& g, Connectivity conn,
                               const std::vector<std::int32_t>& cls, const std::vector<Kind>& kind,
                               const std::vector<CostToGoField::Seed>& seeds) {
  std::vector<double> seed(g.padded_size(), kInf), f(g.padded_size(), kInf);
  for (const auto& s : seeds) seed[s.cell] = s.value;
  bool changed = true;
  while (changed) {
    changed = false;
    for (PaddedIndex x = 0; x < g.padded_size(); ++x) {
      if (!g.Safe(x)) continue;
      g.ForEachMove(x, conn, [&](PaddedIndex y, int dir) {
        const Kind k = kind[cls[y]];
        const double v = k == Kind::kPass ? f[y] : k == Kind::kTerminal ? seed[y] : kInf;
        const double c = GridGraph::StepCost(dir) + v;
        if (c < f[x] - 1e-12) {
          f[x] = c;
          changed = true;
        }
      });
    }
  }
  return f;
}

// A random grid, each side in [min_side, min_side + side_range), each cell unsafe with
// probability 1 / unsafe_one_in.
GridGraph RandomGraph(std::mt19937_64& rng, int min_side, int side_range, int unsafe_one_in) {
  const int w = min_side + static_cast<int>(rng() % side_range);
  const int h = min_side + static_cast<int>(rng() % side_range);
  std::vector<std::uint8_t> safe(static_cast<std::size_t>(w) * h);
  for (auto& s : safe) s = rng() % unsafe_one_in != 0;
  absl::StatusOr<GridGraph> graph = GridGraph::Create(w, h, safe);
  EXPECT_TRUE(graph.ok()) << graph.status();
  return *std::move(graph);
}

TEST(CostToGoField, ExactOnRandomGridsInAnyQuestionOrder) {
  std::mt19937_64 rng(7);
  int finite = 0, infinite = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const GridGraph grid = RandomGraph(rng, 2, 14, 5);
    const int w = grid.width(), h = grid.height();
    const Connectivity conn = trial % 3 == 0 ? Connectivity::k4 : Connectivity::k8;
    // Four classes: pass, terminal, blocked, and a second terminal class without seeds.
    const std::vector<Kind> kind = {Kind::kPass, Kind::kTerminal, Kind::kBlocked, Kind::kTerminal};
    std::vector<std::int32_t> cls(grid.padded_size(), 0);
    std::vector<CostToGoField::Seed> seeds;
    std::vector<PaddedIndex> cells;
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) {
        const PaddedIndex p = grid.Pad({c, r});
        const int u = static_cast<int>(rng() % 20);
        cls[p] = u < 14 ? 0 : u < 17 ? 1 : u < 19 ? 2 : 3;
        if (cls[p] == 1 && grid.Safe(p)) {
          seeds.push_back({p, static_cast<double>(rng() % 4) + (rng() % 2) * kSqrt2});
        }
        if (grid.Safe(p)) cells.push_back(p);
      }
    }
    if (cells.empty()) continue;
    const std::vector<double> want = BruteForce(grid, conn, cls, kind, seeds);
    std::shuffle(cells.begin(), cells.end(), rng);
    CostToGoField field(grid, conn, cls, kind, seeds, cells.front());
    for (PaddedIndex p : cells) {
      const double got = field.Exact(p);
      if (std::isinf(want[p])) {
        EXPECT_TRUE(std::isinf(got)) << "trial " << trial;
        ++infinite;
      } else {
        EXPECT_NEAR(got, want[p], 1e-9) << "trial " << trial;
        ++finite;
      }
    }
    // Asking again changes nothing.
    for (PaddedIndex p : cells) {
      if (std::isfinite(want[p])) {
        EXPECT_NEAR(field.Exact(p), want[p], 1e-9);
      }
    }
  }
  EXPECT_GT(finite, 5000);
  EXPECT_GT(infinite, 100);
}

TEST(CostToGoField, LowerBoundsAreAdmissibleConsistentAndGrow) {
  std::mt19937_64 rng(99);
  int checked = 0, inexact = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const GridGraph grid = RandomGraph(rng, 3, 20, 6);
    const int w = grid.width(), h = grid.height();
    const Connectivity conn = trial % 3 == 0 ? Connectivity::k4 : Connectivity::k8;
    const std::vector<Kind> kind = {Kind::kPass, Kind::kTerminal, Kind::kBlocked};
    std::vector<std::int32_t> cls(grid.padded_size(), 0);
    std::vector<CostToGoField::Seed> seeds;
    std::vector<PaddedIndex> cells;
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) {
        const PaddedIndex p = grid.Pad({c, r});
        const int u = static_cast<int>(rng() % 40);
        cls[p] = u < 37 ? 0 : u < 39 ? 1 : 2;
        if (cls[p] == 1 && grid.Safe(p)) seeds.push_back({p, static_cast<double>(rng() % 3)});
        if (grid.Safe(p)) cells.push_back(p);
      }
    }
    if (cells.empty()) continue;
    const std::vector<double> exact = BruteForce(grid, conn, cls, kind, seeds);
    CostToGoField field(grid, conn, cls, kind, seeds, cells[rng() % cells.size()]);
    // Values as read so far; a later read of a neighbour must not be below an earlier read
    // minus the move (the forward search compares values read at different times).
    std::vector<double> read(grid.padded_size(), -1);
    for (int q = 0; q < 4 * static_cast<int>(cells.size()); ++q) {
      const PaddedIndex p = cells[rng() % cells.size()];
      const double v = field.LowerBound(p, static_cast<std::int64_t>(rng() % 4));
      ASSERT_LE(v, exact[p] + 1e-9) << "trial " << trial;
      EXPECT_GE(v, read[p] - 1e-9) << "values only grow";
      inexact += v < exact[p] - 1e-9;
      read[p] = v;
      if (cls[p] != 0) continue;
      grid.ForEachMove(p, conn, [&](PaddedIndex n, int dir) {
        if (cls[n] != 0 || read[n] < 0) return;
        // n was read earlier: read[n] <= step + v. (Both unsettled-infinite is fine.)
        if (std::isfinite(read[n])) {
          EXPECT_LE(read[n], GridGraph::StepCost(dir) + v + 1e-9) << "trial " << trial;
        }
        ++checked;
      });
    }
  }
  EXPECT_GT(checked, 20000);
  EXPECT_GT(inexact, 100);  // the budget really leaves cells unsettled
}

// A refiner that knows each seed's true value and gives it out in pieces, as the heuristic's
// does: never more than the question needs unless that reaches the truth, and an unreachable
// seed's +inf once asked for more than 64 (the heuristic's search runs out of cells).
struct PiecewiseRefiner {
  std::vector<double> truth;  // per padded cell, for seed cells
  std::int64_t calls = 0;
  CostToGoField::Refined operator()(PaddedIndex y, double need) {
    ++calls;
    if (truth[y] <= need || need > 64) return {truth[y], true};
    return {need, false};
  }
};

// A random grid of pass (class 0), terminal (1) and blocked (2) cells whose seeds start at a
// lower bound of their true values, which are higher and some unreachable (+inf); the refiner
// knows them. cells: the safe cells, row by row.
struct RefinedCase {
  RefinedCase(GridGraph g, Connectivity c) : grid(std::move(g)), conn(c) {}
  GridGraph grid;
  Connectivity conn;
  std::vector<std::int32_t> cls;
  std::vector<CostToGoField::Seed> seeds, truth_seeds;  // lower bounds; the finite truths
  std::shared_ptr<PiecewiseRefiner> refiner = std::make_shared<PiecewiseRefiner>();
  std::vector<PaddedIndex> cells;
  int unreachable = 0;  // seeds whose truth is +inf
};

RefinedCase RandomRefinedCase(std::mt19937_64& rng, int trial) {
  RefinedCase t(RandomGraph(rng, 2, 16, 5), trial % 3 == 0 ? Connectivity::k4 : Connectivity::k8);
  const GridGraph& grid = t.grid;
  t.cls.assign(grid.padded_size(), 0);
  t.refiner->truth.assign(grid.padded_size(), kInf);
  for (int r = 0; r < grid.height(); ++r) {
    for (int c = 0; c < grid.width(); ++c) {
      const PaddedIndex p = grid.Pad({c, r});
      const int u = static_cast<int>(rng() % 20);
      t.cls[p] = u < 15 ? 0 : u < 19 ? 1 : 2;
      if (!grid.Safe(p)) continue;
      t.cells.push_back(p);
      if (t.cls[p] != 1) continue;
      const double low = static_cast<double>(rng() % 3);
      const double truth = rng() % 6 == 0 ? kInf : low + static_cast<double>(rng() % 12);
      t.seeds.push_back({p, low});
      t.refiner->truth[p] = truth;
      if (std::isfinite(truth)) {
        t.truth_seeds.push_back({p, truth});
      } else {
        ++t.unreachable;
      }
    }
  }
  return t;
}

TEST(CostToGoField, RefinedSeedsGiveTheFieldOfTheirTrueValues) {
  std::mt19937_64 rng(5);
  int finite = 0, dropped = 0;
  std::int64_t calls = 0;
  for (int trial = 0; trial < 300; ++trial) {
    RefinedCase t = RandomRefinedCase(rng, trial);
    const GridGraph& grid = t.grid;
    const Connectivity conn = t.conn;
    const std::vector<Kind> kind = {Kind::kPass, Kind::kTerminal, Kind::kBlocked};
    const std::vector<std::int32_t>& cls = t.cls;
    const auto& seeds = t.seeds;
    const auto& refiner = t.refiner;
    std::vector<PaddedIndex>& cells = t.cells;
    dropped += t.unreachable;
    if (cells.empty()) continue;
    const std::vector<double> want = BruteForce(grid, conn, cls, kind, t.truth_seeds);
    std::shuffle(cells.begin(), cells.end(), rng);
    CostToGoField field(grid, conn, cls, kind, seeds, cells.front(),
                        [refiner](PaddedIndex y, double need) { return (*refiner)(y, need); });
    for (PaddedIndex p : cells) {
      const double got = field.Exact(p);
      if (std::isinf(want[p])) {
        EXPECT_TRUE(std::isinf(got)) << "trial " << trial;
      } else {
        EXPECT_NEAR(got, want[p], 1e-9) << "trial " << trial;
        ++finite;
      }
    }
    calls += refiner->calls;
  }
  EXPECT_GT(finite, 5000);
  EXPECT_GT(dropped, 100);
  EXPECT_GT(calls, 2000);
}

// A copy steered elsewhere (SteeredAt) goes on from its source's settled cells, frontier and
// refined seeds: exact against brute force, and it does not expand again what its source
// expanded (the source's and the copy's work together is about one search's).
TEST(CostToGoField, ASteeredCopyGoesOnFromWhereItsSourceIs) {
  std::mt19937_64 rng(11);
  int finite = 0;
  std::int64_t source_expanded = 0, copy_expanded = 0, fresh_expanded = 0;
  for (int trial = 0; trial < 300; ++trial) {
    RefinedCase t = RandomRefinedCase(rng, trial);
    const GridGraph& grid = t.grid;
    const Connectivity conn = t.conn;
    const std::vector<Kind> kind = {Kind::kPass, Kind::kTerminal, Kind::kBlocked};
    const std::vector<std::int32_t>& cls = t.cls;
    const auto& seeds = t.seeds;
    const auto& refiner = t.refiner;
    std::vector<PaddedIndex>& cells = t.cells;
    if (cells.size() < 2) continue;
    const std::vector<double> want = BruteForce(grid, conn, cls, kind, t.truth_seeds);
    std::shuffle(cells.begin(), cells.end(), rng);
    auto refine = [refiner](PaddedIndex y, double need) { return (*refiner)(y, need); };
    CostToGoField source(grid, conn, cls, kind, seeds, cells[0], refine);
    // Part of the way: one exact question and a bounded one.
    source.Exact(cells[0]);
    source.LowerBound(cells[1], static_cast<std::int64_t>(rng() % 20));
    source_expanded += source.expanded();
    std::unique_ptr<CostToGoField> copy = source.SteeredAt(cells.back());
    CostToGoField fresh(grid, conn, cls, kind, seeds, cells.back(), refine);
    for (PaddedIndex p : cells) {
      const double got = copy->Exact(p);
      // Equal up to rounding: equal-cost paths found in another order sum their 1 and sqrt 2
      // steps in another order.
      EXPECT_DOUBLE_EQ(fresh.Exact(p), got) << "trial " << trial;
      if (std::isinf(want[p])) {
        EXPECT_TRUE(std::isinf(got)) << "trial " << trial;
      } else {
        EXPECT_NEAR(got, want[p], 1e-9) << "trial " << trial;
        ++finite;
      }
    }
    copy_expanded += copy->expanded();
    fresh_expanded += fresh.expanded();
  }
  EXPECT_GT(finite, 5000);
  EXPECT_GT(source_expanded, 1000);
  EXPECT_LE(source_expanded + copy_expanded, fresh_expanded + fresh_expanded / 50)
      << "the copy expanded again what its source had";
}

TEST(CostToGoField, ASeedThatOnlyLooksCheapIsNotExpanded) {
  // 21 x 3 free cells; the question is about (0, 0). The seed at (2, 2) looks free (0) but
  // really costs 100 from there; the seed at (12, 0) costs 0. F(0, 0) = 12 by the far seed, and
  // the near one is refined just past the far one's key instead of flooding the map from
  // (2, 2): the search walks the top row from the far seed and nothing else.
  std::vector<std::uint8_t> safe(21 * 3, 1);
  auto graph = GridGraph::Create(21, 3, safe);
  ASSERT_TRUE(graph.ok());
  const std::vector<Kind> kind = {Kind::kPass, Kind::kTerminal};
  std::vector<std::int32_t> cls(graph->padded_size(), 0);
  const PaddedIndex query = graph->Pad({0, 0}), near = graph->Pad({2, 2}),
                    far = graph->Pad({12, 0});
  cls[near] = cls[far] = 1;
  auto refiner = std::make_shared<PiecewiseRefiner>();
  refiner->truth.assign(graph->padded_size(), kInf);
  refiner->truth[near] = 100;
  refiner->truth[far] = 0;
  const std::vector<CostToGoField::Seed> seeds = {{near, 0.0}, {far, 0.0}};
  CostToGoField field(*graph, Connectivity::k8, cls, kind, seeds, query,
                      [refiner](PaddedIndex y, double need) { return (*refiner)(y, need); });
  EXPECT_DOUBLE_EQ(field.Exact(query), 12.0);
  EXPECT_LE(field.expanded(), 12);  // the far seed and the 11 cells between it and (0, 0)
  EXPECT_LE(refiner->calls, 2);
  // Questions next to the near seed later refine it further; every answer is the field of
  // the true seed values.
  const std::vector<double> want =
      BruteForce(*graph, Connectivity::k8, cls, kind, {{near, 100.0}, {far, 0.0}});
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 21; ++c) {
      const PaddedIndex p = graph->Pad({c, 2 - r});
      EXPECT_NEAR(field.Exact(p), want[p], 1e-9) << c << "," << 2 - r;
    }
  }
}

// A field's inputs with one terminal cell of the given value; every other cell passes.
struct OneTerminal {
  OneTerminal(const GridGraph& graph, PaddedIndex cell, double value)
      : cls(graph.padded_size(), 0), seeds{{cell, value}} {
    cls[cell] = 1;
  }
  std::vector<std::int32_t> cls;
  std::vector<CostToGoField::Seed> seeds;
  std::vector<Kind> kind = {Kind::kPass, Kind::kTerminal};
};

TEST(CostToGoField, SeesWallsAndStaysLocal) {
  // 200 x 200 open grid, one terminal cell at (100, 100) with value 5; a wall from (50, 0)
  // to (50, 150) separates the question at (40, 10) from it.
  const int n = 200;
  std::vector<std::uint8_t> safe(n * n, 1);
  for (int r = 0; r <= 150; ++r) safe[r * n + 50] = 0;
  auto graph = GridGraph::Create(n, n, safe);
  ASSERT_TRUE(graph.ok());
  const OneTerminal goal(*graph, graph->Pad({100, 100}), 5.0);
  {
    // Near and in the open: exact octile, and only the cells of optimal paths are expanded
    // (the 30 x 30 parallelogram between the two cells, breadth-first: radix_heap.h), not the
    // 40,000 of the map.
    CostToGoField field(*graph, Connectivity::k8, goal.cls, goal.kind, goal.seeds,
                        graph->Pad({160, 130}));
    EXPECT_NEAR(field.Exact(graph->Pad({160, 130})), 5.0 + 30 + 30 * kSqrt2, 1e-9);
    EXPECT_LT(field.expanded(), 31 * 31 + 60);
  }
  CostToGoField field(*graph, Connectivity::k8, goal.cls, goal.kind, goal.seeds,
                      graph->Pad({40, 10}));
  const double v = field.Exact(graph->Pad({40, 10}));
  // Around the wall's end at row 150 (about 5 + 145 + 72): the octile bound 5 + 30 + 60 sqrt 2
  // would be far off.
  const double octile = 5.0 + 30 + 60 * kSqrt2;
  EXPECT_GT(v, octile + 80);
  EXPECT_LT(field.expanded(), static_cast<std::int64_t>(n) * n);
}

// Reading a search's state about a cell it never reached (Settled, CurrentBound, LowerBound
// with no budget) allocates no page for it: the heuristic asks every search of a state about
// every cell any of them is asked about.
TEST(CostToGoField, ReadingACellItNeverReachedAllocatesNothing) {
  const int n = 600;  // pages of 256 cells: the far corner is pages away from the target
  auto graph = GridGraph::Create(n, n, std::vector<std::uint8_t>(n * n, 1));
  ASSERT_TRUE(graph.ok());
  const OneTerminal seed(*graph, graph->Pad({10, 10}), 0.0);
  CostToGoField field(*graph, Connectivity::k8, seed.cls, seed.kind, seed.seeds,
                      graph->Pad({20, 10}));
  EXPECT_NEAR(field.Exact(graph->Pad({20, 10})), 10.0, 1e-9);
  const std::int64_t pages = field.pages();
  const PaddedIndex far = graph->Pad({n - 1, n - 1});
  EXPECT_FALSE(field.Settled(far));
  const double bound = field.CurrentBound(far);
  EXPECT_GE(bound, 0.0);
  EXPECT_LE(bound, (n - 11) * kSqrt2);  // a lower bound of the true octile distance
  EXPECT_EQ(field.LowerBound(far, 0), bound);
  EXPECT_EQ(field.pages(), pages);
  // Resuming for it does allocate, and then the bound can only have grown.
  EXPECT_GE(field.LowerBound(far, 1000), bound);
  EXPECT_GT(field.pages(), pages);
}

}  // namespace
}  // namespace ltlcg::plan
