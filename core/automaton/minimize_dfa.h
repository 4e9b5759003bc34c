// Minimisation of a planning automaton by Moore partition refinement.
//
// The output of a state is its stop-accept vector over the letters (stop_accepts[q][.]), so the
// initial partition groups states with equal vectors; blocks are split until every letter
// maps all states of a block into one block. Two states end up merged iff no sequence of
// letters, followed by stopping, tells them apart. The result is renumbered in BFS order from
// the initial state (letters in order), so equal languages give identical automata. If the
// input has obligations, a merged state keeps that of its first-discovered member (all members
// are equivalent on stutter-ended words over these letters, though not necessarily as LTL
// formulas).
//
// Complexity: O(R * S * L) for S states, L letters and R <= S refinement rounds.
#pragma once

#include "core/automaton/planning_dfa.h"

namespace ltlcg::automaton {

// `dfa` must have next and stop_accepts filled, and obligations either for every state or
// none; sink is recomputed by the caller.
PlanningDfa MinimizePlanningDfa(const PlanningDfa& dfa);

}  // namespace ltlcg::automaton
