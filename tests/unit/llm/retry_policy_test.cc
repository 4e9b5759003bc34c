#include "core/llm/retry_policy.h"

#include <gtest/gtest.h>

#include <random>

namespace ltlcg::llm {
namespace {

using std::chrono::milliseconds;

TEST(BackoffCeiling, GrowsGeometricallyUntilTheCap) {
  RetryPolicy p{.max_attempts = 10,
                .initial_backoff = milliseconds(100),
                .max_backoff = milliseconds(1000),
                .multiplier = 2.0};
  EXPECT_EQ(BackoffCeiling(p, 1), milliseconds(100));
  EXPECT_EQ(BackoffCeiling(p, 2), milliseconds(200));
  EXPECT_EQ(BackoffCeiling(p, 3), milliseconds(400));
  EXPECT_EQ(BackoffCeiling(p, 4), milliseconds(800));
  EXPECT_EQ(BackoffCeiling(p, 5), milliseconds(1000));
  EXPECT_EQ(BackoffCeiling(p, 1000), milliseconds(1000));  // no overflow for huge exponents
}

TEST(BackoffCeiling, MultiplierBelowOneDoesNotShrink) {
  RetryPolicy p{
      .initial_backoff = milliseconds(300), .max_backoff = milliseconds(5000), .multiplier = 0.5};
  EXPECT_EQ(BackoffCeiling(p, 4), milliseconds(300));
}

TEST(RetryDelay, FullJitterSpansZeroToTheCeiling) {
  RetryPolicy p{.initial_backoff = milliseconds(100), .max_backoff = milliseconds(10000)};
  EXPECT_EQ(RetryDelay(p, 3, 0.0, std::nullopt), milliseconds(0));
  EXPECT_EQ(RetryDelay(p, 3, 0.5, std::nullopt), milliseconds(200));
  EXPECT_EQ(RetryDelay(p, 3, 1.0, std::nullopt), milliseconds(400));
  EXPECT_EQ(RetryDelay(p, 3, 7.0, std::nullopt), milliseconds(400));  // clamped input
}

TEST(RetryDelay, RandomisedDelaysStayInTheWindowAndSpreadOut) {
  RetryPolicy p{.initial_backoff = milliseconds(250), .max_backoff = milliseconds(4000)};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int retry = 1; retry <= 8; ++retry) {
    const milliseconds ceiling = BackoffCeiling(p, retry);
    milliseconds lo = ceiling, hi(0);
    for (int i = 0; i < 500; ++i) {
      const milliseconds d = RetryDelay(p, retry, u(rng), std::nullopt);
      ASSERT_GE(d, milliseconds(0));
      ASSERT_LE(d, ceiling);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    // Full jitter: the draws cover most of the window, not a point.
    EXPECT_LT(lo.count(), ceiling.count() / 10) << retry;
    EXPECT_GT(hi.count(), ceiling.count() * 9 / 10) << retry;
  }
}

TEST(RetryDelay, RetryAfterIsALowerBound) {
  RetryPolicy p{.initial_backoff = milliseconds(100), .max_backoff = milliseconds(1000)};
  EXPECT_EQ(RetryDelay(p, 1, 0.0, milliseconds(2000)), milliseconds(2000));
  EXPECT_EQ(RetryDelay(p, 1, 1.0, milliseconds(30)), milliseconds(100));  // jitter larger
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const double u = std::uniform_real_distribution<double>(0, 1)(rng);
    EXPECT_GE(RetryDelay(p, 1 + i % 5, u, milliseconds(700)), milliseconds(700));
  }
}

TEST(ParseRetryAfter, DeltaSeconds) {
  const auto now = std::chrono::system_clock::now();
  EXPECT_EQ(ParseRetryAfter("2", now), milliseconds(2000));
  EXPECT_EQ(ParseRetryAfter("  0 ", now), milliseconds(0));
  EXPECT_EQ(ParseRetryAfter("1.5", now), milliseconds(1500));
  EXPECT_EQ(ParseRetryAfter("120", now), milliseconds(120000));
}

TEST(ParseRetryAfter, RejectsGarbage) {
  const auto now = std::chrono::system_clock::now();
  for (const char* bad : {"", "   ", "-1", "abc", "1s", "1e400x", "Sun, 06 Nov 1994", "+3",
                          "Sun, 06 Nov 1994 08:49:37 PST"}) {
    EXPECT_FALSE(ParseRetryAfter(bad, now).has_value()) << "'" << bad << "'";
  }
}

TEST(ParseRetryAfter, HttpDateRelativeToNow) {
  // 1994-11-06 08:49:37 UTC = 784111777 s since the epoch.
  const auto date = std::chrono::system_clock::from_time_t(784111777);
  EXPECT_EQ(ParseRetryAfter("Sun, 06 Nov 1994 08:49:37 GMT", date - std::chrono::seconds(5)),
            milliseconds(5000));
  EXPECT_EQ(ParseRetryAfter("Sun, 06 Nov 1994 08:49:37 GMT", date + std::chrono::seconds(5)),
            milliseconds(0));  // a date in the past: retry now
}

TEST(ParseRetryAfter, HugeValuesStayFinite) {
  const auto d = ParseRetryAfter("99999999999999999999", std::chrono::system_clock::now());
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(*d, milliseconds(365LL * 24 * 3600 * 1000));
}

}  // namespace
}  // namespace ltlcg::llm
