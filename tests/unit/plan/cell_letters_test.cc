// cell_letters.h: the padded letter of every cell, and each letter's safe cells in row-major
// order (letter 0, the empty label set, by a scan), checked against the map's own labels.
#include "core/plan/cell_letters.h"

#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "tests/unit/plan/plan_test_util.h"

namespace ltlcg::plan {
namespace {

// The safe cells of `letter` by a scan of the map's row-major labels.
std::vector<PaddedIndex> ScannedSafeCells(const PreparedMap& map, std::uint32_t letter) {
  const GridGraph& g = *map.graph;
  std::vector<PaddedIndex> out;
  for (std::int32_t r = 0; r < g.height(); ++r) {
    for (std::int32_t c = 0; c < g.width(); ++c) {
      const PaddedIndex p = g.Pad({c, r});
      if (g.Safe(p) && map.labels.cell_label[map.grid->Index({c, r})] == letter) out.push_back(p);
    }
  }
  return out;
}

TEST(CellLetters, PadsTheLabelsAndListsEachLettersSafeCellsInRowMajorOrder) {
  // 'a' cells on both sides of a wall, 'b' once, free cells (letter 0) and walls (unsafe).
  auto map = testing::Prepare({"a.#a.",  //
                               ".##b.",  //
                               "a...a"});
  const CellLetters& letters = *map->letters;
  const GridGraph& g = *map->graph;
  ASSERT_EQ(letters.num_letters(), map->labels.label_sets.size());
  ASSERT_EQ(letters.of_cell.size(), g.padded_size());
  for (std::int32_t r = 0; r < g.height(); ++r) {
    for (std::int32_t c = 0; c < g.width(); ++c) {
      EXPECT_EQ(letters.of_cell[g.Pad({c, r})],
                static_cast<std::int32_t>(map->labels.cell_label[map->grid->Index({c, r})]));
    }
  }
  EXPECT_EQ(letters.of_cell[0], 0);  // the padding
  for (std::size_t a = 0; a < letters.num_letters(); ++a) {
    std::vector<PaddedIndex> listed;
    letters.ForEachSafeCell(g, a, [&](PaddedIndex p) { listed.push_back(p); });
    EXPECT_EQ(listed, ScannedSafeCells(*map, static_cast<std::uint32_t>(a))) << "letter " << a;
  }
  // Letter 0 is scanned, not listed: the lists hold the other letters' safe cells only.
  EXPECT_EQ(letters.cells.size(), 5u);  // four a, one b
}

TEST(CellLetters, AgreesWithAScanOnRandomMaps) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 30), h = 1 + static_cast<int>(rng() % 30);
    auto map = testing::Prepare(testing::RandomRows(rng, w, h, 0.2, 0.3, "abcd"));
    const CellLetters& letters = *map->letters;
    std::size_t total = 0;
    for (std::size_t a = 0; a < letters.num_letters(); ++a) {
      std::vector<PaddedIndex> listed;
      letters.ForEachSafeCell(*map->graph, a, [&](PaddedIndex p) { listed.push_back(p); });
      EXPECT_EQ(listed, ScannedSafeCells(*map, static_cast<std::uint32_t>(a)));
      total += a == 0 ? 0 : listed.size();
    }
    EXPECT_EQ(letters.cells.size(), total);
  }
}

}  // namespace
}  // namespace ltlcg::plan
