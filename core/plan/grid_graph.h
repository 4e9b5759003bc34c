// The robot's motion graph on a grid (the "X" factor of the product graph X x Q): which cells
// the robot may occupy (safe cells) and which single-step moves are legal.
//
// Rules (issue 3 section 2): 8-connected moves (4-connected as an option); a diagonal move
// needs both orthogonal neighbours safe (no corner cutting); step cost 1 or sqrt 2 in cell
// units. A plan's reported cost is recomputed from its move counts (straight + diagonal x
// sqrt 2, times the resolution), so paths with the same moves report bit-identical costs; the
// searches' running sums g can differ in the last bit between such paths (floating-point
// addition is not associative), which is why tests compare g values up to rounding.
//
// Storage is padded with a one-cell unsafe border: the neighbours of any safe cell are
// `index + offset` with no bounds checks, which keeps the search's inner loop branch-light.
// Every search in core/plan works on padded indices; Pad/Unpad convert at the boundary.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "core/map/semantic_grid.h"

namespace ltlcg::plan {

enum class Connectivity { k4, k8 };

using PaddedIndex = std::uint32_t;

inline constexpr double kSqrt2 = 1.41421356237309504880;

// Cost of the cheapest path across dx columns and dy rows (both >= 0) of an obstacle-free grid:
// octile with diagonal moves, Manhattan without. A lower bound of every grid path, and the
// consistent heuristic of the planner's A* searches.
inline double FreeGridDistance(double dx, double dy, Connectivity connectivity) {
  return connectivity == Connectivity::k4 ? dx + dy
                                          : std::max(dx, dy) + (kSqrt2 - 1) * std::min(dx, dy);
}

// The bounding box of some cells (a single cell is a box too).
struct CellBox {
  std::int32_t min_col = std::numeric_limits<std::int32_t>::max(), max_col = -1;
  std::int32_t min_row = std::numeric_limits<std::int32_t>::max(), max_row = -1;

  static CellBox Of(map::Cell c) { return {c.col, c.col, c.row, c.row}; }
  bool empty() const { return max_col < 0; }
  void Add(map::Cell c) {
    min_col = std::min(min_col, c.col);
    max_col = std::max(max_col, c.col);
    min_row = std::min(min_row, c.row);
    max_row = std::max(max_row, c.row);
  }
};

// FreeGridDistance between the closest cells of two non-empty boxes (0 if they overlap): a
// lower bound of every grid path from a cell of one to a cell of the other.
inline double BoxGap(const CellBox& a, const CellBox& b, Connectivity connectivity) {
  const double dx = std::max({0, a.min_col - b.max_col, b.min_col - a.max_col});
  const double dy = std::max({0, a.min_row - b.max_row, b.min_row - a.max_row});
  return FreeGridDistance(dx, dy, connectivity);
}

class GridGraph {
 public:
  // `safe` is row-major, width * height entries, nonzero = the robot may occupy the cell.
  // Errors: INVALID_ARGUMENT for non-positive sizes, a wrong mask size, or a grid too large for
  // 32-bit padded indices.
  static absl::StatusOr<GridGraph> Create(std::int32_t width, std::int32_t height,
                                          std::span<const std::uint8_t> safe);

  std::int32_t width() const { return width_; }
  std::int32_t height() const { return height_; }
  std::int32_t stride() const { return width_ + 2; }
  std::size_t padded_size() const { return safe_.size(); }

  PaddedIndex Pad(map::Cell c) const {
    return static_cast<PaddedIndex>((c.row + 1) * stride() + (c.col + 1));
  }
  map::Cell Unpad(PaddedIndex p) const {
    return {static_cast<std::int32_t>(p % stride()) - 1,
            static_cast<std::int32_t>(p / stride()) - 1};
  }
  bool InBounds(map::Cell c) const {
    return c.col >= 0 && c.row >= 0 && c.col < width_ && c.row < height_;
  }
  bool Safe(PaddedIndex p) const { return safe_[p] != 0; }
  bool Safe(map::Cell c) const { return InBounds(c) && Safe(Pad(c)); }
  const std::vector<std::uint8_t>& padded_safe() const { return safe_; }

  // Directions 0..3 are orthogonal (+x, -x, +y, -y), 4..7 diagonal (+x+y, -x+y, +x-y, -x-y).
  static constexpr std::array<int, 8> kDx = {1, -1, 0, 0, 1, -1, 1, -1};
  static constexpr std::array<int, 8> kDy = {0, 0, 1, -1, 1, 1, -1, -1};
  static constexpr double StepCost(int dir) { return dir < 4 ? 1.0 : kSqrt2; }
  std::int32_t Offset(int dir) const { return kDx[dir] + kDy[dir] * stride(); }

  // Calls f(neighbour, dir) for every legal move out of safe cell p, orthogonal moves first.
  template <typename F>
  void ForEachMove(PaddedIndex p, Connectivity connectivity, F&& f) const {
    const std::uint8_t* s = safe_.data();
    const std::int32_t w = stride();
    const bool e = s[p + 1], west = s[p - 1], south = s[p + w], north = s[p - w];
    if (e) f(p + 1, 0);
    if (west) f(p - 1, 1);
    if (south) f(p + w, 2);
    if (north) f(p - w, 3);
    if (connectivity == Connectivity::k4) return;
    if (e && south && s[p + 1 + w]) f(p + 1 + w, 4);
    if (west && south && s[p - 1 + w]) f(p - 1 + w, 5);
    if (e && north && s[p + 1 - w]) f(p + 1 - w, 6);
    if (west && north && s[p - 1 - w]) f(p - 1 - w, 7);
  }

  // Direction of the legal move a -> b, or -1 if there is none (not adjacent, unsafe, corner
  // cut, or diagonal under 4-connectivity).
  int MoveDirection(map::Cell a, map::Cell b, Connectivity connectivity) const;

 private:
  std::int32_t width_ = 0, height_ = 0;
  std::vector<std::uint8_t> safe_;  // padded, (width + 2) * (height + 2)
};

// Lays a row-major per-cell array out in padded order, `border` on the one-cell frame.
template <typename T>
std::vector<T> PadArray(const GridGraph& g, std::span<const T> cells, T border) {
  std::vector<T> out(g.padded_size(), border);
  for (std::int32_t r = 0; r < g.height(); ++r) {
    const T* src = cells.data() + static_cast<std::size_t>(r) * g.width();
    std::copy(src, src + g.width(), out.begin() + g.Pad({0, r}));
  }
  return out;
}

}  // namespace ltlcg::plan
