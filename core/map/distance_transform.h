// Exact squared Euclidean distance transform (Felzenszwalb & Huttenlocher, "Distance
// Transforms of Sampled Functions", Theory of Computing 2012).
//
// For every cell of a width x height row-major grid, the squared distance (in cells^2,
// centre to centre) to the nearest seed cell, or kEdtInfinity when the grid has no seed.
// Exact in integer arithmetic: the result is min over seeds of dx^2 + dy^2.
//
// Complexity: O(width * height) time (one pass down the columns, one lower-envelope pass per
// row), O(max(width, height)) scratch besides the output.
//
// Used for labels (labels.h), safety margins (safety.h) and by the planner for distance fields.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace ltlcg::map {

inline constexpr std::int64_t kEdtInfinity = std::numeric_limits<std::int64_t>::max();

// seeds and out both have width * height entries (seeds: non-zero = seed). out may not alias
// seeds. width, height > 0.
void SquaredDistanceTransform(std::int32_t width, std::int32_t height,
                              std::span<const std::uint8_t> seeds, std::span<std::int64_t> out);

std::vector<std::int64_t> SquaredDistanceTransform(std::int32_t width, std::int32_t height,
                                                   std::span<const std::uint8_t> seeds);

}  // namespace ltlcg::map
