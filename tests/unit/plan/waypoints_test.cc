#include "core/plan/waypoints.h"

#include <cmath>
#include <random>

#include "gtest/gtest.h"

namespace ltlcg::plan {
namespace {

TEST(Waypoints, CollinearRunsMerged) {
  const std::vector<map::Cell> path = {{0, 0}, {1, 0}, {2, 0}, {3, 1}, {4, 2}, {4, 3}};
  EXPECT_EQ(CollinearVertices(path), (std::vector<map::Cell>{{0, 0}, {2, 0}, {4, 2}, {4, 3}}));
  EXPECT_EQ(CollinearVertices({{1, 1}}), (std::vector<map::Cell>{{1, 1}}));
  // A reversal is a vertex, not a merge.
  EXPECT_EQ(CollinearVertices({{0, 0}, {1, 0}, {0, 0}}).size(), 3u);
}

// Every cell a segment's points fall in (dense sampling, away from exact corners) must be in
// the supercover, and the supercover must be 8-connected from a to b.
TEST(Waypoints, SupercoverCoversTheSegment) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    const map::Cell a{static_cast<int>(rng() % 15) - 7, static_cast<int>(rng() % 15) - 7};
    const map::Cell b{static_cast<int>(rng() % 15) - 7, static_cast<int>(rng() % 15) - 7};
    const std::vector<map::Cell> line = SupercoverLine(a, b);
    EXPECT_EQ(line.front(), a);
    EXPECT_EQ(line.back(), b);
    auto contains = [&](map::Cell c) {
      return std::find(line.begin(), line.end(), c) != line.end();
    };
    for (int s = 0; s <= 2000; ++s) {
      const double t = s / 2000.0;
      const double x = a.col + 0.5 + t * (b.col - a.col) + 1e-7;
      const double y = a.row + 0.5 + t * (b.row - a.row) + 3e-7;
      const map::Cell c{static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y))};
      EXPECT_TRUE(contains(c)) << trial;
    }
  }
}

// The visitor stops at the first cell it refuses and reports it; up to there it sees the
// supercover's cells in order (shortcutting relies on both).
TEST(Waypoints, SupercoverVisitorStopsAtTheFirstRefusedCell) {
  const map::Cell a{0, 0}, b{7, 3};
  const std::vector<map::Cell> line = SupercoverLine(a, b);
  for (std::size_t refuse = 0; refuse < line.size(); ++refuse) {
    std::vector<map::Cell> seen;
    const bool all = ForEachSupercoverCell(a, b, [&](map::Cell c) {
      seen.push_back(c);
      return seen.size() <= refuse;
    });
    EXPECT_FALSE(all);
    EXPECT_EQ(seen, std::vector<map::Cell>(line.begin(), line.begin() + refuse + 1));
  }
  EXPECT_TRUE(ForEachSupercoverCell(a, b, [](map::Cell) { return true; }));
}

TEST(Waypoints, CentresUseOriginAndResolution) {
  const auto w = CellCentres({{0, 0}, {2, 1}}, 0.5, 10, -1);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_DOUBLE_EQ(w[0][0], 10.25);
  EXPECT_DOUBLE_EQ(w[0][1], -0.75);
  EXPECT_DOUBLE_EQ(w[1][0], 11.25);
  EXPECT_DOUBLE_EQ(w[1][1], -0.25);
}

}  // namespace
}  // namespace ltlcg::plan
