#include "core/plan/waypoints.h"

#include <cstddef>
#include <cstdint>

namespace ltlcg::plan {

std::vector<map::Cell> CollinearVertices(const std::vector<map::Cell>& cells) {
  std::vector<map::Cell> out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i == 0 || i + 1 == cells.size()) {
      out.push_back(cells[i]);
      continue;
    }
    const std::int64_t dx1 = cells[i].col - cells[i - 1].col;
    const std::int64_t dy1 = cells[i].row - cells[i - 1].row;
    const std::int64_t dx2 = cells[i + 1].col - cells[i].col;
    const std::int64_t dy2 = cells[i + 1].row - cells[i].row;
    const bool same_direction = dx1 * dy2 == dy1 * dx2 && dx1 * dx2 + dy1 * dy2 > 0;
    if (!same_direction) out.push_back(cells[i]);
  }
  return out;
}

std::vector<map::Cell> SupercoverLine(map::Cell a, map::Cell b) {
  std::vector<map::Cell> out;
  ForEachSupercoverCell(a, b, [&](map::Cell c) {
    out.push_back(c);
    return true;
  });
  return out;
}

std::vector<map::Cell> ShortcutVertices(const ProductProblem& problem,
                                        const std::vector<map::Cell>& cells,
                                        const std::vector<StateId>& states,
                                        std::int32_t max_segment_cells) {
  if (cells.size() <= 2) return cells;
  const GridGraph& graph = *problem.graph;
  const LetterClasses& classes = *problem.classes;
  auto segment_ok = [&](std::size_t i, std::size_t j) {
    StateId q = states[i];
    bool first = true;  // the segment's start cell was read when the path entered it
    const bool legal = ForEachSupercoverCell(cells[i], cells[j], [&](map::Cell c) {
      if (first) {
        first = false;
        return true;
      }
      if (!graph.Safe(c)) return false;
      q = classes.Next(q, problem.ClassAt(graph.Pad(c)));
      return !classes.IsSink(q);
    });
    return legal && q == states[j];
  };
  std::vector<map::Cell> out{cells.front()};
  std::size_t i = 0;
  while (i + 1 < cells.size()) {
    std::size_t best = i + 1;  // a single grid move is always valid
    for (std::size_t j = i + 2;
         j < cells.size() && j - i <= static_cast<std::size_t>(max_segment_cells); ++j) {
      if (!segment_ok(i, j)) break;
      best = j;
    }
    out.push_back(cells[best]);
    i = best;
  }
  return CollinearVertices(out);
}

std::vector<std::array<double, 2>> CellCentres(const std::vector<map::Cell>& cells,
                                               double resolution, double origin_x,
                                               double origin_y) {
  std::vector<std::array<double, 2>> out;
  out.reserve(cells.size());
  for (const map::Cell& c : cells) {
    out.push_back({origin_x + resolution * (c.col + 0.5), origin_y + resolution * (c.row + 0.5)});
  }
  return out;
}

}  // namespace ltlcg::plan
