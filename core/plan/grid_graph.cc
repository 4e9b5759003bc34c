#include "core/plan/grid_graph.h"

#include <algorithm>
#include <cstdlib>
#include <limits>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace ltlcg::plan {

absl::StatusOr<GridGraph> GridGraph::Create(std::int32_t width, std::int32_t height,
                                            std::span<const std::uint8_t> safe) {
  if (width <= 0 || height <= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("grid dimensions must be positive, got ", width, " x ", height));
  }
  const std::int64_t n = static_cast<std::int64_t>(width) * height;
  if (static_cast<std::int64_t>(safe.size()) != n) {
    return absl::InvalidArgumentError(
        absl::StrCat("safe mask has ", safe.size(), " entries, expected ", n));
  }
  const std::int64_t padded = static_cast<std::int64_t>(width + 2) * (height + 2);
  if (padded >= std::numeric_limits<PaddedIndex>::max()) {
    return absl::InvalidArgumentError(
        absl::StrCat("grid ", width, " x ", height, " is too large for the planner"));
  }
  GridGraph g;
  g.width_ = width;
  g.height_ = height;
  g.safe_.assign(static_cast<std::size_t>(padded), 0);
  for (std::int32_t r = 0; r < height; ++r) {
    for (std::int32_t c = 0; c < width; ++c) {
      g.safe_[g.Pad({c, r})] = safe[static_cast<std::size_t>(r) * width + c] ? 1 : 0;
    }
  }
  return g;
}

int GridGraph::MoveDirection(map::Cell a, map::Cell b, Connectivity connectivity) const {
  if (!Safe(a) || !Safe(b)) return -1;
  const int dx = b.col - a.col, dy = b.row - a.row;
  for (int dir = 0; dir < 8; ++dir) {
    if (kDx[dir] != dx || kDy[dir] != dy) continue;
    if (dir < 4) return dir;
    if (connectivity == Connectivity::k4) return -1;
    const bool ortho_safe =
        Safe(map::Cell{a.col + dx, a.row}) && Safe(map::Cell{a.col, a.row + dy});
    return ortho_safe ? dir : -1;
  }
  return -1;
}

}  // namespace ltlcg::plan
