// Dead-state detection for a planning automaton.
//
// A state is a sink iff no continuation over the automaton's letters ever stops accepted:
// backward reachability from the accepting (state, letter) pairs, i.e. the states q with some
// letter a such that stopping after reading a from q is accepted. (A state entered by a letter
// under which stopping is accepted is never a sink, because reading that letter again keeps the
// verdict.) O(S * L).
#pragma once

#include <cstdint>
#include <vector>

#include "core/automaton/planning_dfa.h"

namespace ltlcg::automaton {

// sink[q] for every state of `dfa` (next and stop_accepts must be filled).
std::vector<std::uint8_t> ComputeSinkStates(const PlanningDfa& dfa);

}  // namespace ltlcg::automaton
