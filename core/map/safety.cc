// Safe cells by inflating non-traversable cells with an exact EDT (see safety.h).
#include "core/map/safety.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/map/distance_transform.h"
#include "core/map/labels.h"

namespace ltlcg::map {

absl::Status ValidateSafetyMargin(double margin_m) {
  if (!std::isfinite(margin_m) || margin_m < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("safety margin must be finite and >= 0 metres, got ", margin_m));
  }
  return absl::OkStatus();
}

std::vector<std::uint8_t> ComputeSafeCells(const SemanticGrid& grid, double margin_m) {
  const std::size_t n = static_cast<std::size_t>(grid.num_cells());
  if (!ValidateSafetyMargin(margin_m).ok()) return std::vector<std::uint8_t>(n, 0);
  std::vector<std::uint8_t> traversable = grid.TraversableMask();
  const double thr = RadiusThresholdCells2(margin_m, grid.resolution());
  if (thr == 0) return traversable;
  std::vector<std::uint8_t> safe(n, 0);
  std::vector<std::uint8_t> blocked(n);
  bool any_blocked = false;
  for (std::size_t i = 0; i < n; ++i) {
    blocked[i] = traversable[i] ^ 1;
    any_blocked |= blocked[i] != 0;
  }
  std::vector<std::int64_t> dist;
  if (any_blocked) dist = SquaredDistanceTransform(grid.width(), grid.height(), blocked);
  const std::int32_t w = grid.width(), h = grid.height();
  for (std::int32_t r = 0; r < h; ++r) {
    for (std::int32_t c = 0; c < w; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * w + c;
      if (blocked[i]) continue;
      const double border = std::min(std::min(c + 1, r + 1), std::min(w - c, h - r));
      if (border * border <= thr) continue;
      if (any_blocked && dist[i] != kEdtInfinity && static_cast<double>(dist[i]) <= thr) continue;
      safe[i] = 1;
    }
  }
  return safe;
}

}  // namespace ltlcg::map
