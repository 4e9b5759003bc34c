// A map's letters (label set ids, map::LabelMap::cell_label) in the motion graph's padded
// layout, and the safe cells of each letter but the empty label set's.
//
// Built once per prepared map, so a plan reads cells by letter (its automaton's classes map
// letters to classes, letter_classes.h) instead of writing a class per cell, and the heuristic
// finds the cells its formula cares about (objects, doorways) from their letters' lists
// instead of testing every cell of the map. Letter 0, the empty label set, is not listed: it
// is most of a map's cells, and a task rarely makes it an event; ForEachSafeCell scans the map
// for it. One pass over the cells and a counting sort of the listed ones; 4 bytes per cell and
// per listed cell kept.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/plan/grid_graph.h"

namespace ltlcg::plan {

struct CellLetters {
  // Per padded cell: its letter; 0 on the padding.
  std::vector<std::int32_t> of_cell;
  // Letter a's safe cells in row-major order: cells[begin[a], begin[a + 1]); none for a = 0.
  std::vector<std::uint32_t> begin;
  std::vector<PaddedIndex> cells;

  std::size_t num_letters() const { return begin.empty() ? 0 : begin.size() - 1; }

  // f(p) for every safe cell p of `letter`, in row-major order: from its list, or for letter
  // 0 by a pass over the map.
  template <typename F>
  void ForEachSafeCell(const GridGraph& graph, std::size_t letter, F&& f) const {
    if (letter != 0) {
      for (std::uint32_t i = begin[letter]; i < begin[letter + 1]; ++i) f(cells[i]);
      return;
    }
    for (std::int32_t r = 0; r < graph.height(); ++r) {
      for (PaddedIndex p = graph.Pad({0, r}), end = p + graph.width(); p < end; ++p) {
        if (of_cell[p] == 0 && graph.Safe(p)) f(p);
      }
    }
  }
};

// `cell_label` is row-major (width * height) with every value below `num_letters`.
CellLetters IndexCellLetters(const GridGraph& graph, std::span<const std::uint32_t> cell_label,
                             std::size_t num_letters);

}  // namespace ltlcg::plan
