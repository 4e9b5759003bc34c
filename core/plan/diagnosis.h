// Why a task has no accepting path, in words a person can act on (issue 3 section 2).
//
// Checked in order, every finding reported:
//  1. propositions the task needs that no cell of the map carries ("the map has no
//     'chair'");
//  2. propositions the task needs that the map has, but on no safe cell reachable from the
//     start (walls, the safety margin, or another component of the map).
//     "Needs": every accepted continuation from the start state reads the proposition, even
//     with every other label set of the map reachable (if no word over the map's label sets
//     is accepted at all, over all letters of the formula instead). An avoided proposition
//     (`G !c`), or one alternative of a disjunction whose other side is available, is never
//     blamed;
//  3. the formula itself: unsatisfiable under the planning semantics (over all 2^|AP|
//     letters), or over the label sets this map has (e.g. two propositions that never occur
//     together);
//  4. the start: its label already violates the task (e.g. `G !chair` with the start on a
//     chair), or the given start state is dead;
//  5. otherwise a constraint blocks every path; the obligations the search could reach are
//     listed (what was left to do when it ran out of paths).
// Called once a task is known infeasible (a search failed, or the reachability pre-check), so
// it may spend small automata; O(cells) besides.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/automaton/planning_dfa.h"
#include "core/ltl/formula.h"
#include "core/map/label_map.h"
#include "core/map/semantic_grid.h"
#include "core/plan/grid_graph.h"
#include "core/util/cancel.h"

namespace ltlcg::plan {

struct DiagnosisInput {
  const ltl::Formula* formula = nullptr;
  const map::LabelMap* labels = nullptr;
  const GridGraph* graph = nullptr;
  // reachable_labels[l] != 0 iff label l occurs on a safe cell connected to the start
  // (SafeComponents::LabelsReachableFrom; the same for both connectivities). Computed from
  // `graph` and `labels` when null.
  const std::vector<std::uint8_t>* reachable_labels = nullptr;
  map::Cell start;
  const automaton::PlanningDfa* dfa = nullptr;  // over labels->LetterNames()
  automaton::StateId start_state = 0;           // after reading the start label
  bool start_state_given = false;
  // reached[q]: the search generated a node in state q (may be empty).
  const std::vector<std::uint8_t>* reached = nullptr;
};

std::string DiagnoseInfeasible(const DiagnosisInput& in, const CancelToken& cancel = {});

}  // namespace ltlcg::plan
