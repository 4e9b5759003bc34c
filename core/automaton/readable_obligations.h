// What is left to do in each state of a planning automaton (planning_dfa.h), as a formula a
// person can read: for display (dfa_io.h) and for the planner's diagnosis of an infeasible
// task. The automaton's construction leaves them out, since planning reads only the tables.
//
// The obligation of a state is the task formula progressed (progression.h) along the first
// word that reaches the state in breadth-first order (letters in order), then simplified: what
// a user would write next ("F b & G !c" once a is done in F(a & F b) & G !c). The initial
// state's is the formula itself, and any other dead state's is false: over these letters
// nothing it could still read ends accepted. A minimised state stands for every word reaching it,
// so its obligation is one of several equivalent ones (on stutter-ended words over these
// letters, not necessarily as LTL formulas).
//
// Complexity: O(S * L) for S states and L letters to find the words, plus one progression and
// simplification per state (linear in the formula's DAG).
#pragma once

#include <vector>

#include "core/automaton/planning_dfa.h"
#include "core/ltl/formula.h"

namespace ltlcg::automaton {

// `dfa` must be the planning automaton of `formula` (over any letters); one formula per state.
std::vector<ltl::Formula> ReadableObligations(const ltl::Formula& formula, const PlanningDfa& dfa);

}  // namespace ltlcg::automaton
