// The label map l(x) of paper Definition 3, compressed: each cell points to one of the distinct
// label sets that occur in the map. Computed by labels.h; consumed by the planner.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ltlcg::map {

struct LabelMap {
  // Same order as SemanticGrid::Propositions().
  std::vector<std::string> propositions;
  // Distinct label sets present in the map; each a sorted list of indices into propositions.
  // Label 0 is always the empty set, present or not, so "no proposition" has a fixed id.
  std::vector<std::vector<std::uint32_t>> label_sets;
  // cell_label[cell index] = index into label_sets.
  std::vector<std::uint32_t> cell_label;

  // label_sets[i] as proposition names (the letters a PlanningDfa is built over).
  std::vector<std::vector<std::string>> LetterNames() const;
};

}  // namespace ltlcg::map
