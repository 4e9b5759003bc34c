// Parsing LTL formulas from text: Spot-style infix and LBT-style prefix.
//
// Spot infix (Syntax::kSpot), loosest to tightest binding:
//   `->` `=>` `<->` `<=>`          right associative, one level (a -> b <-> c = a -> (b <-> c))
//   `|` `||`                       n-ary
//   `&` `&&`                       n-ary
//   `U` `R` `W`                    right associative (a U b U c = a U (b U c))
//   `!` `~` `X` `F` `G` `<>` `[]`  prefix unary (!a U b = (!a) U b)
//   atoms: `true` `false` `1` `0`, names `[A-Za-z_][A-Za-z0-9_.]*`, double-quoted names
//   (backslash escapes `\"` and `\\`), parentheses.
//   The keywords true false X F G U R W are never names; quote them ("X") to use them as
//   propositions. A word made only of the letters F, G, X (e.g. `GF`, `XX`) is read as that
//   sequence of unary operators, so `GF a` = `G F a`; any other word is a single name
//   (`Fa`, `Xray` and `GFa` are propositions).
//
// LBT prefix (Syntax::kLbt), tokens separated by white space where needed:
//   `t` `f`, `! a`, `& a b`, `| a b`, `i a b` (implies), `e a b` (equivalence), `X a`, `F a`,
//   `G a`, `U a b`, `R a b` (also `V a b`), `W a b`, names as above, double-quoted names.
//   No parentheses. ParseOptions::prefix_letter_aps lists words that are propositions in
//   this syntax although they are operators otherwise: the data-set dialects (dialects.h)
//   use single letters such as `X` and `R` as propositions.
//
// Syntax::kAuto: parse as Spot infix; if that fails, parse as LBT prefix. The first success
// wins, so input valid in both (only possible with t, f, i, e, which are names in infix) is
// read as infix. If both fail, the LBT error is reported when the input begins with an LBT
// binary operator (& | i e U R V W as a separate word), the infix error otherwise.
//
// Errors are absl::InvalidArgumentError with a 1-based byte column and what was expected,
// e.g. `column 7: expected ')' to close '(' at column 3, found end of input`. Both parsers are
// iterative (explicit stacks), so hostile input hits ParseLimits, never the C stack.
//
// The result is built with the Formula constructors (flattening, constant absorption), so
// ToSpot/ToLbt of any parsed formula parses back to the identical (==) formula.
// Complexity: O(input length) tokens, each O(1) amortised plus interning.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/ltl/formula.h"

namespace ltlcg::ltl {

struct ParseLimits {
  std::size_t max_length = 1 << 20;  // bytes of input
  // Tree depth of the formula (an AP has depth 1); the infix parser also rejects more than
  // 2 * max_depth open parentheses and pending operators at any point.
  std::size_t max_depth = 1000;
  std::size_t max_nodes = 100000;  // operators + operands in the input
};

enum class Syntax { kAuto, kSpot, kLbt };

struct ParseOptions {
  Syntax syntax = Syntax::kAuto;
  // Only for LBT (and the LBT attempt of kAuto): words that are propositions, not operators.
  std::vector<std::string> prefix_letter_aps;
  ParseLimits limits;
};

absl::StatusOr<Formula> ParseFormula(std::string_view text, const ParseOptions& options = {});
// Shorthand: the given syntax, no prefix_letter_aps, default limits.
absl::StatusOr<Formula> ParseFormula(std::string_view text, Syntax syntax);

// "auto" | "spot" | "lbt" (for CLIs and config files).
absl::StatusOr<Syntax> ParseSyntaxName(std::string_view name);

}  // namespace ltlcg::ltl
