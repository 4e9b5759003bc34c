// The planning problem on the product graph G = X x Q (paper IV-C), OMPL-style: the problem is
// data, planners (product_search.h) solve it, results (search_result.h) are separate.
//
// Nodes are (cell, state) where the state is the automaton state AFTER reading the cell's
// label. A move (x, q) -> (x', T(q, l(x'))) follows a legal grid move (grid_graph.h). The
// search starts at (start, start_state); a node (x, q) is a goal iff stopping there is
// accepted, i.e. LetterClasses::Stop(q, class(x)). Sink states never lead to a goal.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "absl/status/status.h"
#include "core/plan/grid_graph.h"
#include "core/plan/letter_classes.h"

namespace ltlcg::plan {

struct ProductProblem {
  const GridGraph* graph = nullptr;
  Connectivity connectivity = Connectivity::k8;
  // Padded index -> letter class (LetterClasses). Border cells may hold any valid class.
  std::span<const std::int32_t> cell_class;
  const LetterClasses* classes = nullptr;
  PaddedIndex start = 0;
  StateId start_state = 0;
  // Optional (empty = unknown): per padded cell its connected component of safe cells
  // (SafeComponents::component). Only the start's component can be entered, so the heuristic
  // builds its regions there alone instead of seeding reverse searches that can never meet
  // the start.
  std::span<const std::int32_t> component;
};

// INVALID_ARGUMENT naming the first inconsistency (missing pieces, sizes, class or state ids
// out of range, start outside the grid). A valid problem may still have an unsafe start.
absl::Status ValidateProblem(const ProductProblem& problem);

// cell_letter[cell] (row-major, e.g. LabelMap::cell_label) mapped to classes, padded.
std::vector<std::int32_t> PaddedCellClasses(const GridGraph& graph,
                                            std::span<const std::uint32_t> cell_letter,
                                            const LetterClasses& classes);

}  // namespace ltlcg::plan
