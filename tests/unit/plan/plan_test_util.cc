#include "tests/unit/plan/plan_test_util.h"

#include <map>

#include "gtest/gtest.h"

namespace ltlcg::plan::testing {

std::shared_ptr<const map::SemanticGrid> AsciiGrid(const std::vector<std::string>& rows,
                                                   double resolution) {
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows.at(0).size());
  std::vector<map::SemanticClass> classes = {{0, "free", true, 0, map::Reserved::kFree},
                                             {1, "null", false, 0, map::Reserved::kNull}};
  std::map<char, int> ids;
  std::vector<std::int32_t> cells;
  for (const std::string& row : rows) {
    EXPECT_EQ(static_cast<int>(row.size()), w);
    for (char ch : row) {
      if (ch == '.') {
        cells.push_back(0);
      } else if (ch == '#') {
        cells.push_back(1);
      } else {
        auto [it, inserted] = ids.emplace(ch, static_cast<int>(classes.size()));
        if (inserted) classes.push_back({it->second, std::string(1, ch), true, 0.0});
        cells.push_back(it->second);
      }
    }
  }
  auto grid = map::SemanticGrid::Create(w, h, resolution, 0, 0, classes, cells, {});
  EXPECT_TRUE(grid.ok()) << grid.status();
  return std::make_shared<const map::SemanticGrid>(*std::move(grid));
}

std::shared_ptr<const PreparedMap> Prepare(const std::vector<std::string>& rows,
                                           double resolution) {
  auto prepared = PrepareMap(AsciiGrid(rows, resolution), 0.0);
  EXPECT_TRUE(prepared.ok()) << prepared.status();
  return *prepared;
}

std::vector<std::string> RandomRows(std::mt19937_64& rng, int width, int height, double wall_p,
                                    double letter_p, const std::string& letters) {
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<std::size_t> pick(0, letters.size() - 1);
  std::vector<std::string> rows(height, std::string(width, '.'));
  for (auto& row : rows) {
    for (char& ch : row) {
      const double x = u(rng);
      if (x < wall_p) {
        ch = '#';
      } else if (x < wall_p + letter_p) {
        ch = letters[pick(rng)];
      }
    }
  }
  return rows;
}

}  // namespace ltlcg::plan::testing
