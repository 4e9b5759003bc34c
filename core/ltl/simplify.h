// Meaning-preserving rewrites.
//
// ToNnf: negation normal form. The result uses only true, false, APs, !AP, &, |, X, F, G, U,
// R, W: -> and <-> are expanded (a -> b = !a | b, a <-> b = (a & b) | (!a & !b)) and
// negations pushed to the propositions with the dualities !X a = X !a, !F a = G !a,
// !(a U b) = !a R !b, !(a R b) = !a U !b, !(a W b) = !b U (!a & !b). Computed bottom-up over
// the formula DAG (both polarities of each distinct subformula once): O(|DAG|) constructor
// calls, although expanding <-> can make the tree (not the DAG) exponentially larger.
//
// Simplify: local rewrites that never change the meaning on any infinite word, applied
// bottom-up until none applies: constant folding (by the constructors), FF a = F a,
// GG a = G a, F(a U b) = F b, G(a R b) = G b, a U F b = F b, a R G b = G b, true U b = F b,
// false R b = G b, a W false = G a, true W b = true, X/F/G of a suffix-invariant formula
// (G F a, F G a) is that formula, F a | F b = F(a | b), G a & G b = G(a & b),
// X a & X b = X(a & b), X a | X b = X(a | b), a & !a = false, a | !a = true, and absorption
// by syntactic implication (Somenzi & Bloem): a | b = b and a & b = a when a -> b is shown by
// structural rules (e.g. F b | F(a & F b) = F b, the shape formula progression leaves behind).
// The result is never larger than the input. O(|DAG| * arity^2) per pass (each implication
// check has a fixed budget).
#pragma once

#include "core/ltl/formula.h"

namespace ltlcg::ltl {

Formula ToNnf(const Formula& f);
Formula Simplify(const Formula& f);

}  // namespace ltlcg::ltl
