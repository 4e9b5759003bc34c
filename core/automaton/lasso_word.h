// Ultimately periodic ("lasso") words prefix . loop^omega, the counterexamples of the
// equivalence check, and their text form.
//
// Text form: the prefix letters, then `cycle{...}` around the loop letters; letters are
// separated by `;` and list the propositions that hold, comma-separated (empty for none), the
// same letter syntax as `ltlcg ltl accepts` words. Examples: `a,b;;cycle{c}` (a and b, then
// nothing, then c forever), `cycle{a;}` (a, nothing, a, nothing, ...).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/ltl/lasso_eval.h"

namespace ltlcg::automaton {

struct LassoWord {
  std::vector<ltl::Letter> prefix, loop;  // loop non-empty
};

std::string FormatLasso(const LassoWord& word);
// Inverse of FormatLasso; INVALID_ARGUMENT on anything else (or an empty loop).
absl::StatusOr<LassoWord> ParseLasso(std::string_view text);

// One `;`-separated word of letters, e.g. "a,b;;c" -> {{a,b},{},{c}}. Names are trimmed of
// blanks; an empty text is one empty letter. INVALID_ARGUMENT for malformed names.
absl::StatusOr<std::vector<ltl::Letter>> ParseLetters(std::string_view text);
std::string FormatLetters(const std::vector<ltl::Letter>& letters);

}  // namespace ltlcg::automaton
