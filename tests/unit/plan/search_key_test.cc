// SearchKey (search_key.h): f rounded down to a multiple of 2^-30, so that values equal up to
// their last bits order as equal, and a key never exceeds the value it stands for.
#include "core/plan/search_key.h"

#include <cmath>
#include <limits>
#include <random>

#include "gtest/gtest.h"

namespace ltlcg::plan {
namespace {

constexpr double kQuantum = 0x1p-30;

TEST(SearchKey, RoundsDownToAQuantumAndKeepsOrder) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> value(0, 5000);
  for (int i = 0; i < 10000; ++i) {
    const double f = value(rng);
    const double key = SearchKey(f);
    EXPECT_LE(key, f);
    EXPECT_GT(key, f - kQuantum);
    EXPECT_EQ(std::fmod(key, kQuantum), 0.0);
    EXPECT_EQ(SearchKey(key), key);
    const double g = value(rng);
    if (f <= g) {
      EXPECT_LE(key, SearchKey(g));
    }
  }
}

TEST(SearchKey, SumsOfTheSameStepsInAnotherOrderGetTheSameKey) {
  // 300 diagonal and 200 straight steps added in two orders differ in their last bits.
  const double diagonal = std::sqrt(2.0);
  double straight_first = 0, diagonal_first = 0;
  for (int i = 0; i < 200; ++i) straight_first += 1;
  for (int i = 0; i < 300; ++i) straight_first += diagonal;
  for (int i = 0; i < 300; ++i) diagonal_first += diagonal;
  for (int i = 0; i < 200; ++i) diagonal_first += 1;
  EXPECT_NE(straight_first, diagonal_first);
  EXPECT_EQ(SearchKey(straight_first), SearchKey(diagonal_first));
}

TEST(SearchKey, LeavesInfinityAndHugeValuesAlone) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(SearchKey(kInf), kInf);
  EXPECT_EQ(SearchKey(0x1p22 + 0.1), 0x1p22 + 0.1);
  EXPECT_EQ(SearchKey(0.0), 0.0);
}

}  // namespace
}  // namespace ltlcg::plan
