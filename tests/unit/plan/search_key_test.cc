// SearchKey (search_key.h): f rounded down to a multiple of 2^-30, so that values equal up to
// their last bits order as equal, and a key never exceeds the value it stands for; and its
// fixed-point form, which must be the same key exactly.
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

// The reverse searches compare fixed-point keys where the other searches compare SearchKey: the
// two must agree exactly, in value and in order, on every key a search can form (below 2^33,
// on both sides of 2^22 where SearchKey stops rounding).
TEST(FixedSearchKey, IsSearchKeyExactlyAndOrdersLikeIt) {
  std::mt19937_64 rng(23);
  for (const double top : {1.0, 5000.0, 0x1p22, 0x1p23, 0x1p33}) {
    std::uniform_real_distribution<double> value(0, top);
    for (int i = 0; i < 20000; ++i) {
      const double f = value(rng), g = value(rng);
      EXPECT_EQ(FixedKeyValue(FixedSearchKey(f)), SearchKey(f)) << f;
      EXPECT_EQ(FixedSearchKey(f) < FixedSearchKey(g), SearchKey(f) < SearchKey(g))
          << f << " " << g;
    }
  }
  for (const double f : {0x1p22 - kQuantum, 0x1p22, 0x1p22 + 0.1, 0x1p33 - 1}) {
    EXPECT_EQ(FixedKeyValue(FixedSearchKey(f)), SearchKey(f)) << f;
  }
}

TEST(FixedSearchKey, ClampsBelowZeroAndSaturatesAtInfinity) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(FixedSearchKey(0.0), 0u);
  EXPECT_EQ(FixedSearchKey(-3.5), 0u);  // a question's need can be negative; 0 orders first
  EXPECT_EQ(FixedSearchKey(kInf), kInfiniteFixedKey);
  EXPECT_EQ(FixedSearchKey(std::nan("")), kInfiniteFixedKey);
  EXPECT_EQ(FixedSearchKey(0x1p33), kInfiniteFixedKey);
  EXPECT_LT(FixedSearchKey(0x1p33 - 1), kInfiniteFixedKey);
  EXPECT_EQ(FixedKeyValue(kInfiniteFixedKey), kInf);
}

}  // namespace
}  // namespace ltlcg::plan
