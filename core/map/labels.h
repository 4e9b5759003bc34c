// The label map l(x) of paper Definition 3 / issue 3:
//   l(x) = { p : some cell y of p's class (or p's object instance) has
//                |centre(x) - centre(y)| <= r_p }.
//
// Algorithm: per proposition, an exact squared EDT (distance_transform.h) over only the
// bounding box of its cells dilated by its radius, so the cost is linear in that area, not in
// the map; for sparse seeds the box is further cut into tiles of side >= 2 x radius, and only
// tiles within the radius of a seed are transformed (each over itself dilated by the radius),
// whichever plan is cheaper. The per-proposition results are folded into one per-cell label id
// through a small old-id -> new-id table (label sets grow by one proposition at a time), so no
// per-proposition full-map mask is ever materialised.
// Total: O(N + sum_p min(area(box_p), tiles_p)) time, O(N) memory.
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

// Label sets are numbered in order of first creation after compaction; label 0 is always the
// empty set (present or not). Propositions are grid.Propositions().
absl::StatusOr<LabelMap> ComputeLabels(const SemanticGrid& grid);

// The squared radius threshold in cells^2 used above (exposed so tests and the planner use the
// identical rule).
double RadiusThresholdCells2(double radius_m, double resolution);

}  // namespace ltlcg::map
