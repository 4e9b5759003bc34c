#include "core/plan/octile_distance.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/plan/grid_graph.h"
#include "gtest/gtest.h"

namespace ltlcg::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Brute force: min over seeds of seed + octile distance.
TEST(OctileDistance, MatchesBruteForceWithWeightedSeeds) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 12), h = 1 + static_cast<int>(rng() % 12);
    std::vector<double> field((w + 2) * (h + 2), kInf);
    std::vector<std::tuple<int, int, double>> seeds;
    const int n = static_cast<int>(rng() % 5);
    for (int i = 0; i < n; ++i) {
      const int c = static_cast<int>(rng() % w), r = static_cast<int>(rng() % h);
      const double v = static_cast<double>(rng() % 100) / 7.0;
      seeds.emplace_back(c, r, v);
      double& f = field[(r + 1) * (w + 2) + c + 1];
      f = std::min(f, v);
    }
    OctileDistanceTransform(field, w, h);
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) {
        double want = kInf;
        for (auto [sc, sr, v] : seeds) {
          const double dx = std::abs(sc - c), dy = std::abs(sr - r);
          want = std::min(want, v + std::max(dx, dy) + (kSqrt2 - 1) * std::min(dx, dy));
        }
        const double got = field[(r + 1) * (w + 2) + c + 1];
        if (std::isinf(want)) {
          EXPECT_TRUE(std::isinf(got));
        } else {
          EXPECT_NEAR(got, want, 1e-9) << "trial " << trial << " cell " << c << "," << r;
        }
      }
    }
  }
}

}  // namespace
}  // namespace ltlcg::plan
