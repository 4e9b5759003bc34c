// Construction of the planning automaton (planning_dfa.h) by formula progression.
//
// States are obligations: the initial state is the formula; reading letter s in obligation psi
// leads to Progress(psi, s) (progression.h). Obligations are kept as BDDs over their "atoms"
// (propositions and temporal subformulas, i.e. everything that is not a Boolean connective), so
// two obligations that are propositionally equivalent are the same state. The atoms are
// subformulas of the input, hence the state set is finite.
//
// Only the given letters are explored (BFS from the initial state), and letters are first
// projected onto the formula's propositions: a map with dozens of label sets but a formula over
// three propositions costs at most 2^3 letter columns. The automaton is then minimised
// (minimize_dfa.h), its stop-accept table filled (HoldsOnConstantWord) and its dead states
// marked (sink_states.h). The states' readable obligations are left out (empty): planning
// reads only the tables, and ReadableObligations (readable_obligations.h) adds them for
// display; they were a third to a half of the construction's cost for a small task on a map
// (BENCHMARKS.md, session 24).
//
// Complexity: O(S * C * P) for S obligations, C distinct projected letters and P the cost of
// one BDD composition (memoised per letter), plus one unfolding per atom and letter (each atom's
// progression is composed from its operands' BDDs, never re-derived from the formula); S is at
// worst doubly exponential in |formula|, hence the limits.
//
// Thread-safe: every construction owns its BDD; Formula interning is thread-safe.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/automaton/planning_dfa.h"
#include "core/ltl/formula.h"
#include "core/util/cancel.h"

namespace ltlcg::automaton {

struct DfaLimits {
  // Obligations explored before minimisation; more is RESOURCE_EXHAUSTED, not a hang.
  std::int32_t max_states = 100000;
  // states x letters of the final tables.
  std::int64_t max_table_entries = std::int64_t{1} << 26;
  // BDD nodes of the obligation space.
  std::int64_t max_bdd_nodes = std::int64_t{1} << 22;
  // Full-alphabet builds enumerate 2^|AP| letters.
  int max_full_alphabet_aps = 16;
};

// Builds the minimal planning automaton of `formula` over `letters` (each the propositions that
// hold; e.g. map::LabelMap::LetterNames(), so DFA letter id == map label id). Errors:
// INVALID_ARGUMENT for no letters, RESOURCE_EXHAUSTED past a limit, CANCELLED /
// DEADLINE_EXCEEDED from `cancel`.
absl::StatusOr<PlanningDfa> BuildPlanningDfa(const ltl::Formula& formula,
                                             std::vector<std::vector<std::string>> letters,
                                             const DfaLimits& limits = {},
                                             const CancelToken* cancel = nullptr);

// All 2^|AP| letters over the formula's propositions: letter i holds proposition j iff bit j of
// i is set (propositions in first-occurrence order). INVALID_ARGUMENT above
// limits.max_full_alphabet_aps propositions.
absl::StatusOr<PlanningDfa> BuildPlanningDfaFullAlphabet(const ltl::Formula& formula,
                                                         const DfaLimits& limits = {},
                                                         const CancelToken* cancel = nullptr);

// Verdict of the finite path word l(x_1)..l(x_T) (T >= 1) under the stutter-extended semantics:
// builds the automaton over the word's distinct letters only and runs it.
absl::StatusOr<bool> AcceptsFiniteWord(const ltl::Formula& formula,
                                       const std::vector<std::vector<std::string>>& word,
                                       const DfaLimits& limits = {});

}  // namespace ltlcg::automaton
