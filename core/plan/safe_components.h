// The connected components of a map's safe cells, and the label sets each component holds:
// which letters a robot starting anywhere can ever read. PlanTask uses it to reject, before
// building any heuristic, tasks whose automaton cannot accept over the start's component (a
// needed object walled off, enclosed by the safety margin, or never reachable together with
// another); the infeasibility diagnosis uses it to say which propositions are out of reach.
//
// With no corner cutting, 8-connected and 4-connected moves reach the same cells (a diagonal
// step needs both orthogonal neighbours safe), so one 4-connected labelling serves both
// connectivities. Computed once per prepared map: two sequential passes over the cells, then
// a sort of the distinct (component, label) runs (few on real maps; at most one per safe cell),
// and 4 bytes per cell kept.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/plan/grid_graph.h"

namespace ltlcg::plan {

struct SafeComponents {
  // Per padded cell: its component, -1 for unsafe cells (and the padding).
  std::vector<std::int32_t> component;
  // Component c's distinct label ids, ascending: label_ids[label_begin[c], label_begin[c + 1]).
  // Flat, so a map of many tiny components (a hostile checkerboard has one per two cells)
  // costs 4 bytes per component and per label, not a vector each.
  std::vector<std::uint32_t> label_begin;
  std::vector<std::uint32_t> label_ids;
  // Safe cells of the largest component (0 if no cell is safe): with num_components(), what a
  // map summary shows, so an operator sees a map that the margin or a wall has split.
  std::int64_t largest_component_cells = 0;

  std::int32_t num_components() const { return static_cast<std::int32_t>(label_begin.size()) - 1; }
  std::span<const std::uint32_t> LabelsOf(std::int32_t c) const {
    return std::span(label_ids).subspan(label_begin[c], label_begin[c + 1] - label_begin[c]);
  }
  // reachable[l] != 0 iff label l occurs in p's component; all zero if p is unsafe.
  std::vector<std::uint8_t> LabelsReachableFrom(PaddedIndex p, std::size_t num_labels) const;
};

// `cell_label` is row-major (width * height), as map::LabelMap::cell_label.
SafeComponents ComputeSafeComponents(const GridGraph& graph,
                                     std::span<const std::uint32_t> cell_label);

}  // namespace ltlcg::plan
