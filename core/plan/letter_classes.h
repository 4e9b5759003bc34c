// Letters of a planning automaton grouped into classes that the automaton cannot tell apart.
//
// A map may have hundreds of distinct label sets, but a formula over three propositions sees at
// most 2^3 of them; two letters are equivalent iff their columns of the transition and
// stop-accept tables agree in every state. The planner and its heuristic work on classes, so
// their cost grows with the classes the formula distinguishes, never with 2^|AP| or with the
// number of label sets.
//
// Complexity: O(Q * L) for Q states and L letters (columns are hashed).
#pragma once

#include <cstdint>
#include <vector>

#include "core/automaton/planning_dfa.h"

namespace ltlcg::plan {

using automaton::StateId;

struct LetterClasses {
  std::int32_t num_states = 0;
  std::int32_t num_classes = 0;
  std::vector<std::int32_t> class_of_letter;  // letter id -> class
  std::vector<std::int32_t> representative;   // class -> first letter of the class
  std::vector<StateId> next;                  // next[q * num_classes + k]
  std::vector<std::uint8_t> stop;             // stop[q * num_classes + k]
  std::vector<std::uint8_t> sink;             // sink[q]

  StateId Next(StateId q, std::int32_t k) const { return next[q * num_classes + k]; }
  bool Stop(StateId q, std::int32_t k) const { return stop[q * num_classes + k] != 0; }
  bool IsSink(StateId q) const { return sink[q] != 0; }
};

LetterClasses GroupLetters(const automaton::PlanningDfa& dfa);

}  // namespace ltlcg::plan
