// Additively weighted octile distance transform:
//   out(x) = min_y [ seed(y) + octile(x, y) ],  octile(dx, dy) = max + (sqrt2 - 1) * min,
// i.e. the 8-connected shortest-path distance on an obstacle-free grid, from seeds with
// per-cell start values (+inf = not a seed). Obstacles are deliberately ignored: the result is
// a cheap lower bound on every robot path, which is what the LTL heuristic needs.
//
// Two raster passes with the 3x3 chamfer mask are exact here: an optimal octile path from y
// to x uses one straight and one diagonal direction, and its steps can be reordered so all
// steps of the forward mask {+x, -x+y, +y, +x+y} come before those of the backward mask
// {-x, +x-y, -y, -x-y}; the forward pass propagates the first part, the backward pass the rest.
//
// Works on a padded field (grid_graph.h): the one-cell frame is read as +inf and never written,
// which is exact because a monotone octile path between interior cells stays in their bounding
// box. Complexity: O(cells), two sweeps, no allocation.
#pragma once

#include <cstdint>
#include <span>

namespace ltlcg::plan {

// field: (width + 2) * (height + 2) values in padded row-major order; interior values are the
// seeds on input and the distances on output.
void OctileDistanceTransform(std::span<double> field, std::int32_t width, std::int32_t height);

}  // namespace ltlcg::plan
