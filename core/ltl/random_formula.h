// Random formulas for property tests and fuzzing.
//
// RandomFormula draws a random tree with exactly `tree_size` nodes before construction
// (each node: an AP or constant if it has no budget left, otherwise a unary or binary
// operator chosen uniformly from options.ops, with the remaining budget split uniformly
// between the operands). The Formula constructors then flatten and absorb constants, so the
// result's tree_size() can be smaller. Deterministic for a given generator state.
// Complexity: O(tree_size); recursion depth <= tree_size.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "core/ltl/formula.h"

namespace ltlcg::ltl {

struct RandomFormulaOptions {
  // Operators to draw from; default: all of ! X F G & | -> <-> U R W.
  std::vector<Op> ops = {Op::kNot,   Op::kNext,    Op::kFinally,  Op::kGlobally,
                         Op::kAnd,   Op::kOr,      Op::kImplies,  Op::kEquiv,
                         Op::kUntil, Op::kRelease, Op::kWeakUntil};
  // Probability that a leaf is `true` or `false` rather than an AP.
  double constant_probability = 0.05;
};

// aps must be non-empty unless constant_probability == 1; tree_size < 1 is treated as 1.
Formula RandomFormula(std::mt19937_64& rng, const std::vector<std::string>& aps, int tree_size,
                      const RandomFormulaOptions& options = {});

}  // namespace ltlcg::ltl
