// From a grid path to the polyline a robot follows.
//  - CollinearVertices: the first and last vertex and every vertex where the direction
//    direction changes (collinear runs merged). Exact: the polyline visits the same cells.
//  - SupercoverLine: every cell the straight segment between two cell centres touches,
//    including both side cells where it passes exactly through a corner.
//  - ShortcutVertices: greedy line-of-sight shortcutting that never changes the task: a
//    segment replaces a stretch of the path only if every supercover cell is safe and the
//    automaton, run over the labels of those cells from the state at the segment's start,
//    ends in the same state the grid path has there (so the rest of the word, and its
//    acceptance, is unchanged) without passing a sink.
// Complexity: collinear O(n); shortcut O(n * max_segment) cell checks.
#pragma once

#include <array>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/map/semantic_grid.h"
#include "core/plan/grid_graph.h"
#include "core/plan/product_problem.h"

namespace ltlcg::plan {

std::vector<map::Cell> CollinearVertices(const std::vector<map::Cell>& cells);

std::vector<map::Cell> SupercoverLine(map::Cell a, map::Cell b);

// Calls f(cell) on the cells of SupercoverLine(a, b) in the same order, without building the
// list, until f returns false; returns whether every call returned true. Shortcutting tests
// up to max_segment_cells lines per vertex, most ending at their first unsafe cell, so neither
// a vector per line nor the cells past the first failure are worth paying for.
template <typename F>
bool ForEachSupercoverCell(map::Cell a, map::Cell b, F&& f) {
  const std::int64_t nx = std::abs(b.col - a.col), ny = std::abs(b.row - a.row);
  const int sx = b.col > a.col ? 1 : -1, sy = b.row > a.row ? 1 : -1;
  map::Cell c = a;
  if (!f(c)) return false;
  std::int64_t ix = 0, iy = 0;
  while (ix < nx || iy < ny) {
    // Which cell boundary the segment crosses next: x at t = (ix + 0.5) / nx, y at
    // (iy + 0.5) / ny; compared exactly in integers.
    const std::int64_t decision = (1 + 2 * ix) * ny - (1 + 2 * iy) * nx;
    if (decision == 0) {  // exactly through a corner: both side cells are touched
      if (!f(map::Cell{c.col + sx, c.row}) || !f(map::Cell{c.col, c.row + sy})) return false;
      c.col += sx;
      c.row += sy;
      ++ix;
      ++iy;
    } else if (decision < 0) {
      c.col += sx;
      ++ix;
    } else {
      c.row += sy;
      ++iy;
    }
    if (!f(c)) return false;
  }
  return true;
}

// cells/states: a path of `problem` and the automaton state after each cell.
// Returns polyline vertices (a subsequence of cells, first and last included).
std::vector<map::Cell> ShortcutVertices(const ProductProblem& problem,
                                        const std::vector<map::Cell>& cells,
                                        const std::vector<StateId>& states,
                                        std::int32_t max_segment_cells = 256);

// Cell centres in world coordinates: origin + resolution * (index + 0.5).
std::vector<std::array<double, 2>> CellCentres(const std::vector<map::Cell>& cells,
                                               double resolution, double origin_x, double origin_y);

}  // namespace ltlcg::plan
