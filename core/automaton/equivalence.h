// Satisfiability and equivalence of LTL formulas over infinite words.
//
// f is satisfiable iff its generalised Büchi automaton (ltl_to_gba.h) accepts some word
// (emptiness.h); f and g are equivalent iff neither f & !g nor !f & g is satisfiable. A
// difference comes with a lasso word over the union of the propositions (a letter lists the
// ones that hold, the others are false) on which exactly one of the formulas holds.
//
// Cost: two translations and emptiness checks of the conjunctions; exponential in the worst
// case, bounded by BuchiLimits (RESOURCE_EXHAUSTED). Thread-safe: no shared mutable state.
#pragma once

#include <optional>

#include "absl/status/statusor.h"
#include "core/automaton/lasso_word.h"
#include "core/automaton/ltl_to_gba.h"
#include "core/ltl/formula.h"
#include "core/util/cancel.h"

namespace ltlcg::automaton {

// A word satisfying f, or nullopt if f is unsatisfiable.
absl::StatusOr<std::optional<LassoWord>> FindModel(const ltl::Formula& f,
                                                   const BuchiLimits& limits = {},
                                                   const CancelToken* cancel = nullptr);

absl::StatusOr<bool> IsSatisfiable(const ltl::Formula& f, const BuchiLimits& limits = {});

struct EquivalenceResult {
  bool equivalent = false;
  // Set iff !equivalent: a word on which exactly one of the two formulas holds.
  std::optional<LassoWord> witness;
  // Which one: true if the witness satisfies the first formula (and not the second).
  bool witness_satisfies_first = false;
};

absl::StatusOr<EquivalenceResult> CheckEquivalence(const ltl::Formula& f1, const ltl::Formula& f2,
                                                   const BuchiLimits& limits = {},
                                                   const CancelToken* cancel = nullptr);

}  // namespace ltlcg::automaton
