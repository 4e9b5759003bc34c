// The connected components of a map's safe cells, and the label sets each component holds:
// which letters a robot starting anywhere can ever read. PlanTask uses it to reject, before
// building any heuristic, tasks whose automaton cannot accept over the start's component (a
// needed object walled off, enclosed by the safety margin, or never reachable together with
// another); the infeasibility diagnosis uses it to say which propositions are out of reach.
//
// With no corner cutting, 8-connected and 4-connected moves reach the same cells (a diagonal
// step needs both orthogonal neighbours safe), so one 4-connected labelling serves both
// connectivities. Computed once per prepared map: O(cells) time, 4 bytes per cell.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/plan/grid_graph.h"

namespace ltlcg::plan {

struct SafeComponents {
  // Per padded cell: its component, -1 for unsafe cells (and the padding).
  std::vector<std::int32_t> component;
  // Per component: the distinct label ids of its cells, ascending.
  std::vector<std::vector<std::uint32_t>> labels;

  // reachable[l] != 0 iff label l occurs in p's component; all zero if p is unsafe.
  std::vector<std::uint8_t> LabelsReachableFrom(PaddedIndex p, std::size_t num_labels) const;
};

// `cell_label` is row-major (width * height), as map::LabelMap::cell_label.
SafeComponents ComputeSafeComponents(const GridGraph& graph,
                                     std::span<const std::uint32_t> cell_label);

}  // namespace ltlcg::plan
