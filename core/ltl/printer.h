// Printing formulas as text that ParseFormula reads back to the identical formula.
//
// ToSpot: infix with the fewest parentheses the precedence and associativity of parser.h
// allow, e.g. `F(a & F b)`, `!a U b`, `(a U b) U c`, `a -> b -> c`. Constants print as `true`
// and `false`; unary operators are written `!a`, `X a`, `F a`, `G F a`, `F(a | b)`. Names that
// are not identifiers, are keywords (true false X F G U R W) or consist only of F/G/X letters
// are double-quoted, with `"` and `\` escaped. Formula::ToString() == ToSpot.
//
// ToLbt: LBT prefix, tokens separated by single spaces, e.g. `F & a F b`, `U ! a b`; n-ary
// & and | are written as nested binary operators (left-leaning, so `& & a b c`). Names that
// are LBT operators (t f i e X F G U R V W) or not identifiers are double-quoted, so the
// output never depends on a dialect's prefix_letter_aps.
//
// Both are iterative (no recursion on the formula) and O(tree size of the output).
#pragma once

#include <string>

#include "core/ltl/formula.h"

namespace ltlcg::ltl {

std::string ToSpot(const Formula& f);
std::string ToLbt(const Formula& f);

}  // namespace ltlcg::ltl
