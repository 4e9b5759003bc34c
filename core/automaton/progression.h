// Formula progression: the two primitives the planning automaton is made of
// (../shared/docs/semantics.md, "Stopping here").
//
// A letter is the set of propositions that hold (names not in the formula are irrelevant).
#pragma once

#include <string>
#include <vector>

#include "core/ltl/formula.h"

namespace ltlcg::automaton {

// Progress(f, s): the obligation on the rest of the word once `s` has been read, i.e. for every
// infinite word w, s.w satisfies f iff w satisfies Progress(f, s). Standard one-step unfolding
// (X f -> f, F f -> s(f) | F f, f U g -> s(g) | (s(f) & f U g), ...); constants are folded by
// the Formula constructors. The result is a Boolean combination of temporal subformulas of f.
// O(|f|) as a DAG.
ltl::Formula Progress(const ltl::Formula& obligation, const std::vector<std::string>& letter);

// HoldsOnConstantWord(f, s): whether the constant word s s s ... satisfies f. On a constant word
// every suffix is the same word, so X, F and G vanish, p U q = q, p R q = q, p W q = p | q.
// O(|f|) as a DAG.
bool HoldsOnConstantWord(const ltl::Formula& obligation, const std::vector<std::string>& letter);

}  // namespace ltlcg::automaton
