#include "core/plan/octile_distance.h"

#include <algorithm>

#include "core/plan/grid_graph.h"

namespace ltlcg::plan {

void OctileDistanceTransform(std::span<double> field, std::int32_t width, std::int32_t height) {
  const std::int32_t w = width + 2;
  double* f = field.data();
  for (std::int32_t r = 1; r <= height; ++r) {
    double* row = f + static_cast<std::size_t>(r) * w;
    const double* up = row - w;
    for (std::int32_t c = 1; c <= width; ++c) {
      double v = row[c];
      v = std::min(v, row[c - 1] + 1.0);
      v = std::min(v, up[c] + 1.0);
      v = std::min(v, up[c - 1] + kSqrt2);
      v = std::min(v, up[c + 1] + kSqrt2);
      row[c] = v;
    }
  }
  for (std::int32_t r = height; r >= 1; --r) {
    double* row = f + static_cast<std::size_t>(r) * w;
    const double* down = row + w;
    for (std::int32_t c = width; c >= 1; --c) {
      double v = row[c];
      v = std::min(v, row[c + 1] + 1.0);
      v = std::min(v, down[c] + 1.0);
      v = std::min(v, down[c + 1] + kSqrt2);
      v = std::min(v, down[c - 1] + kSqrt2);
      row[c] = v;
    }
  }
}

}  // namespace ltlcg::plan
