// Direct evaluation of standard LTL on a lasso word prefix . loop^omega.
//
// This is the test ORACLE for the automaton module, so it is deliberately independent of
// progression and automata: it computes the truth value of every subformula at every
// position of the lasso (positions 0..|prefix|+|loop|-1, the successor of the last one is
// the first loop position), children before parents. Boolean operators and X are pointwise;
// for U, R, W (and F = true U f, G = false R f) the value at a loop position is found by
// walking once around the loop, directly from the definition, and the value at a prefix
// position by the expansion law  a U b = b | (a & X(a U b))  from the end of the prefix back.
//
// Complexity: O(|DAG| * (|prefix| + |loop|^2 + |loop| * max letter size)).
#pragma once

#include <string>
#include <vector>

#include "core/ltl/formula.h"

namespace ltlcg::ltl {

// The propositions that hold in one letter of a word.
using Letter = std::vector<std::string>;

// Truth of f at position 0 of prefix . loop^omega. loop must be non-empty (an empty loop is
// treated as the one-letter loop {}, i.e. nothing holds forever).
bool EvaluateOnLasso(const Formula& f, const std::vector<Letter>& prefix,
                     const std::vector<Letter>& loop);

// The word of a finite path under the planning semantics (../shared/docs/semantics.md):
// letters w_1..w_T extended by stuttering the last one, i.e. prefix w_1..w_{T-1}, loop w_T.
// An empty word is evaluated as the one-letter word {}.
bool EvaluateOnStutteredWord(const Formula& f, const std::vector<Letter>& word);

}  // namespace ltlcg::ltl
