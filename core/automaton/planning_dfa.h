// The planning automaton: a deterministic automaton over the letters that occur in a map,
// for the stutter-extended semantics of docs (../shared/docs/semantics.md):
//   a path x_1..x_T satisfies phi iff l(x_1)..l(x_T) l(x_T) l(x_T)... satisfies phi.
//
// States are obligations (formulas) reached by progression, normalised modulo propositional
// equivalence and minimised. This header is data only; the construction lives in
// build_planning_dfa.h so planners depend on the data, not on how it was made.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/ltl/formula.h"

namespace ltlcg::automaton {

using StateId = std::int32_t;
using LetterId = std::int32_t;

struct PlanningDfa {
  // The formula's propositions, in first-occurrence order.
  std::vector<std::string> propositions;
  // The letters the automaton was built over, as given by the caller (e.g. the distinct label
  // sets of a map), each a set of proposition names that hold; names the formula does not use
  // are irrelevant to it.
  std::vector<std::vector<std::string>> letters;

  std::int32_t num_states = 0;
  // State before anything is read (the formula itself). A path's first letter is read from here.
  StateId initial = 0;
  // next[state * letters.size() + letter]: state after reading `letter` in `state`.
  std::vector<StateId> next;
  // stop_accepts[state * letters.size() + letter]: with `state` reached by reading `letter`
  // last, stopping there (the letter repeating forever) satisfies the formula.
  std::vector<std::uint8_t> stop_accepts;
  // sink[state]: no continuation over these letters ever stops accepted (dead state).
  std::vector<std::uint8_t> sink;
  // obligations[state]: what is left to do, for display and diagnostics; empty unless the
  // caller filled it (ReadableObligations, readable_obligations.h). The planners do not read
  // it.
  std::vector<ltl::Formula> obligations;

  std::size_t num_letters() const { return letters.size(); }
  StateId Next(StateId q, LetterId a) const { return next[q * letters.size() + a]; }
  bool StopAccepts(StateId q, LetterId a) const { return stop_accepts[q * letters.size() + a]; }
  bool IsSink(StateId q) const { return sink[q]; }
};

}  // namespace ltlcg::automaton
