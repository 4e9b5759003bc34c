// Whether a planning automaton can still accept when the robot only ever reads some of the
// letters: some nonempty word of allowed letters, read from state `from`, ends in a state and
// letter where stopping is accepted (planning_dfa.h). It ignores in which order the letters can
// actually be read, so "false" proves that no path over cells with those letters does the
// task (the planner's reachability pre-check, and the infeasibility diagnosis).
//
// Breadth-first over states: O(states x letters).
#pragma once

#include "absl/functional/function_ref.h"
#include "core/automaton/planning_dfa.h"

namespace ltlcg::automaton {

bool AcceptsOver(const PlanningDfa& dfa, StateId from, absl::FunctionRef<bool(LetterId)> allowed);

}  // namespace ltlcg::automaton
