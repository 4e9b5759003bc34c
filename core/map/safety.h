// Safety margin r_o (issue 3): a cell is safe iff it is traversable and every cell whose centre
// lies within r_o of its centre is traversable. Margin 0: safe = traversable.
//
// Outside the map counts as unknown, hence not traversable: a cell closer than r_o to the map
// border is unsafe. This is the conservative choice; treating outside as free space would let a
// robot graze whatever lies past the edge of what was mapped.
//
// Algorithm: one exact squared EDT (distance_transform.h) from the non-traversable cells over
// the whole map, plus the closed-form distance to the outside (the nearest outside cell of a
// rectangle is straight across the nearest border). O(N) time and memory.
//
// The boundary uses the same rule as labels (RadiusThresholdCells2): a blocked cell at exactly
// r_o makes a cell unsafe.
#pragma once

#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "core/map/semantic_grid.h"

namespace ltlcg::map {

// OK iff margin_m is finite and >= 0; callers taking a margin from outside check with this.
absl::Status ValidateSafetyMargin(double margin_m);

// safe[cell index] = 1 iff safe. A margin failing ValidateSafetyMargin (NaN, negative,
// infinite) fails closed: no cell is safe.
std::vector<std::uint8_t> ComputeSafeCells(const SemanticGrid& grid, double margin_m);

}  // namespace ltlcg::map
