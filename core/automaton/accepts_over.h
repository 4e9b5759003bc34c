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

// Whether a task in state q, reached by reading `last` (the letter where the robot stands), can
// still be completed over the allowed letters: stopping right there is accepted, or AcceptsOver.
// The planner's reachability pre-check, with `allowed` the start component's label sets.
bool CanStillAccept(const PlanningDfa& dfa, StateId q, LetterId last,
                    absl::FunctionRef<bool(LetterId)> allowed);

}  // namespace ltlcg::automaton
