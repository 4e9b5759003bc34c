// SearchKey (search_key.h): f rounded down to a multiple of 2^-30, so that values equal up to
// their last bits order as equal, and a key never exceeds the value it stands for; and its
// fixed-point form, which must be the same key exactly.
#include "core/plan/search_key.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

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

// The reverse searches compare integer keys where the other searches compare SearchKey: the
// two must agree exactly, in value and in order, on every key a search can form (on both sides
// of 2^22, where SearchKey stops rounding, and of 2^33, where the integer key stops being fixed
// point).
TEST(FixedSearchKey, IsSearchKeyExactlyAndOrdersLikeIt) {
  std::mt19937_64 rng(23);
  for (const double top : {1.0, 5000.0, 0x1p22, 0x1p23, 0x1p33, 0x1p34, 0x1p50}) {
    std::uniform_real_distribution<double> value(0, top);
    for (int i = 0; i < 20000; ++i) {
      const double f = value(rng), g = value(rng);
      EXPECT_EQ(FixedKeyValue(FixedSearchKey(f)), SearchKey(f)) << f;
      EXPECT_EQ(FixedSearchKey(f) < FixedSearchKey(g), SearchKey(f) < SearchKey(g))
          << f << " " << g;
    }
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::vector<double> ascending = {0.0,        kQuantum,     1.0,        0x1p22 - kQuantum,
                                         0x1p22,     0x1p22 + 0.1, 0x1p33 - 1, 0x1p33,
                                         0x1p33 + 2, 0x1p40,       kInf};
  for (std::size_t i = 0; i < ascending.size(); ++i) {
    EXPECT_EQ(FixedKeyValue(FixedSearchKey(ascending[i])), SearchKey(ascending[i]));
    if (i > 0) {
      EXPECT_LT(FixedSearchKey(ascending[i - 1]), FixedSearchKey(ascending[i]));
    }
  }
}

TEST(FixedSearchKey, KeysBelowZeroAreZero) {
  // A question's need can be negative; such a key orders before every other.
  EXPECT_EQ(FixedSearchKey(-3.5), 0u);
  EXPECT_EQ(FixedSearchKey(-0.0), 0u);
  EXPECT_EQ(FixedSearchKey(0.0), 0u);
}

}  // namespace
}  // namespace ltlcg::plan
