// Text forms of a planning automaton (planning_dfa.h).
//
// JSON: {"propositions": [..], "letters": [[..], ..], "num_states": n, "states": [0..n-1],
//   "initial": q0, "transitions": [[next per letter] per state],
//   "stop_accepts": [[bool per letter] per state], "sink": [bool per state],
//   "obligations": [Spot string per state]}, the last only for an automaton with obligations
//   (planning_dfa.h; ReadableObligations adds them). DOT and HOA name states by their
//   obligations likewise when there are some.
//
// DOT (Graphviz): one node per state labelled with its id and obligation (sinks dashed); edges
// between the same two states are merged and labelled with their letters ({a,b} style).
// Bold green edges are those after which stopping is accepted.
//
// HOA v1: explicit letters become guards over the formula's propositions (full minterms, so
// the automaton is deterministic; complete iff every valuation occurs among the letters).
// Acceptance is transition-based Büchi: an edge (q, s) carries mark {0} iff stop_accepts at
// its target for letter s, i.e. stopping right after that edge is accepted. On a stutter-ended
// word u s s s ... the run eventually only reads s, whose stop verdict never changes, so the
// Büchi condition accepts exactly the words the planning semantics accepts; on other infinite
// words the HOA automaton has no meaning.
#pragma once

#include <string>

#include "core/automaton/planning_dfa.h"

namespace ltlcg::automaton {

std::string DfaToJson(const PlanningDfa& dfa);
std::string DfaToDot(const PlanningDfa& dfa);
std::string DfaToHoa(const PlanningDfa& dfa, const std::string& name = "");

}  // namespace ltlcg::automaton
