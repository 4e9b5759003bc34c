#include "core/plan/grid_graph.h"

#include <set>
#include <utility>

#include "gtest/gtest.h"

namespace ltlcg::plan {
namespace {

GridGraph Make(int w, int h, const std::vector<std::uint8_t>& safe) {
  auto g = GridGraph::Create(w, h, safe);
  EXPECT_TRUE(g.ok()) << g.status();
  return *std::move(g);
}

std::set<std::pair<int, int>> Moves(const GridGraph& g, map::Cell c, Connectivity conn) {
  std::set<std::pair<int, int>> out;
  g.ForEachMove(g.Pad(c), conn, [&](PaddedIndex n, int dir) {
    const map::Cell m = g.Unpad(n);
    EXPECT_EQ(m.col - c.col, GridGraph::kDx[dir]);
    EXPECT_EQ(m.row - c.row, GridGraph::kDy[dir]);
    out.insert({m.col, m.row});
  });
  return out;
}

TEST(GridGraph, RejectsBadInput) {
  EXPECT_FALSE(GridGraph::Create(0, 3, {}).ok());
  EXPECT_FALSE(GridGraph::Create(2, 2, std::vector<std::uint8_t>(3, 1)).ok());
}

TEST(GridGraph, EightAndFourConnectedMovesStayInside) {
  const GridGraph g = Make(3, 3, std::vector<std::uint8_t>(9, 1));
  EXPECT_EQ(Moves(g, {1, 1}, Connectivity::k8).size(), 8u);
  EXPECT_EQ(Moves(g, {1, 1}, Connectivity::k4).size(), 4u);
  // Corners have 3 / 2 neighbours: the padded frame is never entered.
  EXPECT_EQ(Moves(g, {0, 0}, Connectivity::k8),
            (std::set<std::pair<int, int>>{{1, 0}, {0, 1}, {1, 1}}));
  EXPECT_EQ(Moves(g, {2, 2}, Connectivity::k4).size(), 2u);
}

TEST(GridGraph, DiagonalNeedsBothOrthogonalNeighboursSafe) {
  // . #
  // . .
  const GridGraph g = Make(2, 2, {1, 0, 1, 1});
  EXPECT_EQ(Moves(g, {0, 0}, Connectivity::k8), (std::set<std::pair<int, int>>{{0, 1}}));
  EXPECT_EQ(g.MoveDirection({0, 0}, {1, 1}, Connectivity::k8), -1);  // corner cut
  EXPECT_EQ(g.MoveDirection({0, 1}, {1, 1}, Connectivity::k8), 0);
  EXPECT_EQ(g.MoveDirection({0, 0}, {1, 0}, Connectivity::k8), -1);  // unsafe target
  const GridGraph open = Make(2, 2, {1, 1, 1, 1});
  EXPECT_EQ(open.MoveDirection({0, 0}, {1, 1}, Connectivity::k8), 4);
  EXPECT_EQ(open.MoveDirection({0, 0}, {1, 1}, Connectivity::k4), -1);
  EXPECT_EQ(open.MoveDirection({0, 0}, {0, 0}, Connectivity::k8), -1);
}

TEST(GridGraph, PadRoundTrips) {
  const GridGraph g = Make(5, 4, std::vector<std::uint8_t>(20, 1));
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 5; ++c) {
      EXPECT_EQ(g.Unpad(g.Pad({c, r})), (map::Cell{c, r}));
    }
  }
  EXPECT_FALSE(g.Safe(map::Cell{-1, 0}));
  EXPECT_FALSE(g.Safe(map::Cell{5, 0}));
}

}  // namespace
}  // namespace ltlcg::plan
