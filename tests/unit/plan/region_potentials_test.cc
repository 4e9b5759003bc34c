// Eq. 5's region potentials (region_potentials.h): on random automata, acyclic and cyclic,
// both algorithms return tables that satisfy eq. 5 exactly (the oracle below recomputes every
// entry from the table itself), and the sweep's table is the Dijkstra's, bit for bit; plus a
// worked example.
#include "core/plan/region_potentials.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gtest/gtest.h"

namespace ltlcg::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Instance {
  LetterClasses lc;
  std::vector<std::uint8_t> reachable;
  std::vector<std::int32_t> region_class;
  std::vector<CellBox> boxes;
};

// The last state is the sink. Acyclic: a state moves only to itself, a later state or the
// sink; otherwise anywhere.
Instance RandomInstance(std::mt19937& rng, bool acyclic) {
  Instance in;
  LetterClasses& lc = in.lc;
  lc.num_states = 2 + static_cast<std::int32_t>(rng() % 7);
  lc.num_classes = 1 + static_cast<std::int32_t>(rng() % 6);
  const StateId sink = lc.num_states - 1;
  lc.sink.assign(lc.num_states, 0);
  lc.sink[sink] = 1;
  lc.next.resize(static_cast<std::size_t>(lc.num_states) * lc.num_classes);
  lc.stop.resize(lc.next.size());
  for (StateId q = 0; q < lc.num_states; ++q) {
    for (std::int32_t k = 0; k < lc.num_classes; ++k) {
      StateId to;
      const unsigned pick = rng() % 4;
      if (q == sink || pick == 0) {
        to = q == sink ? sink : (rng() % 2 ? q : sink);
      } else if (acyclic) {
        to = q + static_cast<StateId>(rng() % (lc.num_states - q));  // q .. sink
      } else {
        to = static_cast<StateId>(rng() % lc.num_states);
      }
      lc.next[q * lc.num_classes + k] = to;
      lc.stop[q * lc.num_classes + k] = to != sink && rng() % 5 == 0;
    }
  }
  in.reachable.resize(lc.num_states);
  for (StateId q = 0; q < lc.num_states; ++q) in.reachable[q] = q != sink && rng() % 6 != 0;
  const int regions = 1 + static_cast<int>(rng() % 40);
  for (int r = 0; r < regions; ++r) {
    in.region_class.push_back(static_cast<std::int32_t>(rng() % lc.num_classes));
    const std::int32_t col = static_cast<std::int32_t>(rng() % 60);
    const std::int32_t row = static_cast<std::int32_t>(rng() % 60);
    in.boxes.push_back({col, col + static_cast<std::int32_t>(rng() % 5), row,
                        row + static_cast<std::int32_t>(rng() % 5)});
  }
  return in;
}

// Recomputes every entry of `g` by eq. 5 from `g` itself (reachable states), or checks the
// constants (other states), and counts the finite nonzero entries.
void ExpectEq5(const Instance& in, const std::vector<double>& g, int* nonzero) {
  const LetterClasses& lc = in.lc;
  const std::int32_t num_q = lc.num_states;
  const std::size_t n = in.region_class.size();
  ASSERT_EQ(g.size(), n * num_q);
  for (std::size_t r = 0; r < n; ++r) {
    for (StateId q = 0; q < num_q; ++q) {
      const double got = g[r * num_q + q];
      if (!lc.IsSink(q) && lc.Stop(q, in.region_class[r])) {
        EXPECT_EQ(got, 0) << "r " << r << " q " << q;
        continue;
      }
      double want = kInf;
      if (in.reachable[q]) {
        for (std::size_t r2 = 0; r2 < n; ++r2) {
          const std::int32_t k2 = in.region_class[r2];
          if (!IsEvent(lc, q, k2)) continue;
          want = std::min(want, g[r2 * num_q + lc.Next(q, k2)] +
                                    BoxGap(in.boxes[r], in.boxes[r2], Connectivity::k8));
        }
      }
      EXPECT_EQ(got, want) << "r " << r << " q " << q;
      if (got > 0 && got < kInf) ++*nonzero;
    }
  }
}

TEST(RegionPotentials, BothAlgorithmsSolveEq5AndAgreeOnRandomAutomata) {
  std::mt19937 rng(11);
  for (bool acyclic : {true, false}) {
    int nonzero = 0;
    for (int round = 0; round < 500; ++round) {
      const Instance in = RandomInstance(rng, acyclic);
      const std::vector<double> dijkstra =
          RegionPotentialsByDijkstra(in.lc, in.reachable, in.region_class, in.boxes);
      const std::vector<double> table =
          RegionPotentials(in.lc, in.reachable, in.region_class, in.boxes);
      ExpectEq5(in, dijkstra, &nonzero);
      ASSERT_EQ(table.size(), dijkstra.size());
      for (std::size_t i = 0; i < table.size(); ++i) {
        // Bit for bit: the same sums, so the heuristic (and every count) does not depend on
        // which algorithm ran.
        ASSERT_EQ(std::signbit(table[i]), std::signbit(dijkstra[i]));
        ASSERT_EQ(table[i], dijkstra[i]) << "round " << round << " entry " << i;
      }
    }
    // The random instances must exercise chains of events, not only stops and +inf.
    EXPECT_GT(nonzero, 1000) << (acyclic ? "acyclic" : "cyclic");
  }
}

TEST(RegionPotentials, ASequenceChainsTheBoxGaps) {
  // F(a & F b): state 0 needs a (class 0) and moves to 1, which stops on b (class 1); 2 is the
  // sink. Class 2 keeps the state. Regions: a at column 0, a at column 30, b at column 10, all
  // on row 0.
  Instance in;
  LetterClasses& lc = in.lc;
  lc.num_states = 3;
  lc.num_classes = 3;
  lc.sink = {0, 0, 1};
  lc.next = {1, 0, 0, /**/ 1, 1, 1, /**/ 2, 2, 2};
  lc.stop = {0, 0, 0, /**/ 0, 1, 0, /**/ 0, 0, 0};
  in.reachable = {1, 1, 0};
  in.region_class = {0, 0, 1};
  in.boxes = {CellBox::Of({0, 0}), CellBox::Of({30, 0}), CellBox::Of({10, 0})};
  const std::vector<double> g = RegionPotentials(lc, in.reachable, in.region_class, in.boxes);
  auto at = [&](int r, StateId q) { return g[r * lc.num_states + q]; };
  EXPECT_EQ(at(2, 1), 0);   // b stops in state 1
  EXPECT_EQ(at(0, 1), 10);  // from the first a: 10 cells to b
  EXPECT_EQ(at(1, 1), 20);
  // In state 0 the robot still needs an a, then b: g(r, 0) = min over the a regions r' of
  // gap(r, r') + g(r', 1). From b's region: the first a (10 + 10) beats the second (20 + 20).
  EXPECT_EQ(at(2, 0), 20);
  EXPECT_EQ(at(0, 0), 10);
  EXPECT_EQ(at(1, 0), 20);
  EXPECT_EQ(g, RegionPotentialsByDijkstra(lc, in.reachable, in.region_class, in.boxes));
}

}  // namespace
}  // namespace ltlcg::plan
