// The label map l(x) of paper Definition 3 / issue 3:
//   l(x) = { p : some cell y of p's class (or p's object instance) has
//                |centre(x) - centre(y)| <= r_p }.
//
// Algorithm: propositions are processed 64 at a time, one bit each in a per-cell 64-bit mask.
// One pass over the map by runs of equal class writes every cell's own-class bit and collects
// each class's boundary seeds (cells with an in-map 4-neighbour of another class; the nearest
// seed of any other cell is one, and seed cells hold their own proposition as r >= 0). Each
// proposition then takes the cheaper exact plan: stamping, per run of consecutive boundary seeds
// in a row, one column span per row offset (the union of their discs), or a squared EDT
// (distance_transform.h) over the boundary seeds' bounding box dilated by the radius, or over
// only the tiles (side >= 2 x radius) near a seed. A last pass interns the distinct masks (one
// hash look-up per change from the left or upper neighbour); with more than 64 propositions each
// further word refines the previous labels the same way.
// Total: O(N * ceil(P / 64) + sum_p min(b_p * r_p + runs_p * r_p^2, area(box_p), tiles_p)) time
// for N cells, P propositions, b_p boundary seeds in runs_p row runs (r_p in cells); O(N) memory.
//
// Boundary rule: the squared distance in cells^2 (an exact integer) is compared with
// (r_p / resolution)^2 * (1 + 1e-9). The relative epsilon only absorbs the rounding of the
// division (0.3 / 0.1 = 2.9999999999999996), so a cell exactly at distance r_p counts as near;
// no real distance is within 1e-9 relative of the threshold on a grid.
#pragma once

#include "absl/status/statusor.h"
#include "core/map/label_map.h"
#include "core/map/semantic_grid.h"

namespace ltlcg::map {

// Label 0 is always the empty set (present or not); the other sets are numbered in order of the
// first cell (by index) holding them. Propositions are grid.Propositions().
absl::StatusOr<LabelMap> ComputeLabels(const SemanticGrid& grid);

// The squared radius threshold in cells^2 used above (exposed so tests and the planner use the
// identical rule).
double RadiusThresholdCells2(double radius_m, double resolution);

}  // namespace ltlcg::map
