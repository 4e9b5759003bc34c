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
#include "core/plan/cell_letters.h"
#include "core/plan/grid_graph.h"
#include "core/plan/letter_classes.h"

namespace ltlcg::plan {

struct ProductProblem {
  const GridGraph* graph = nullptr;
  Connectivity connectivity = Connectivity::k8;
  // The map's letters per padded cell and its cells per letter (cell_letters.h); a cell's
  // class is classes->class_of_letter[its letter]. Letters rather than classes, so a plan
  // reads the map's arrays instead of writing a class per cell for each formula.
  const CellLetters* letters = nullptr;
  const LetterClasses* classes = nullptr;
  PaddedIndex start = 0;
  StateId start_state = 0;
  // Optional (empty = unknown): per padded cell its connected component of safe cells
  // (SafeComponents::component). Only the start's component can be entered, so the heuristic
  // builds its regions there alone instead of seeding reverse searches that can never meet
  // the start.
  std::span<const std::int32_t> component;

  std::int32_t ClassAt(PaddedIndex p) const {
    return classes->class_of_letter[letters->of_cell[p]];
  }
};

// INVALID_ARGUMENT naming the first inconsistency (missing pieces, sizes, class or state ids
// out of range, start outside the grid). A valid problem may still have an unsafe start.
// O(states x classes + letters): the cells' letters are not checked one by one (a pass over
// the map per plan); IndexCellLetters of the map's labels keeps them below the number of
// letters, which must be the automaton's.
absl::Status ValidateProblem(const ProductProblem& problem);

}  // namespace ltlcg::plan
