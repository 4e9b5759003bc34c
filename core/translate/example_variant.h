// The paper's ablations (section V-D) applied to a worked example written in full form.
//
// Example code marks its parts by convention: the explanation is the block of comment lines
// that starts with "# explanation of the instruction:" and runs until the first line that is
// not a comment; every other comment (a whole-line comment or a trailing "  # ...") is a line
// comment. kNoExplanation removes the explanation block, kNoComment removes the line comments,
// kFull returns the code unchanged. Docstrings are kept verbatim, and strings are respected
// ('#' inside quotes stays). Writing each example once and deriving the variants keeps
// the three prompt sets from drifting apart.
//
// O(length of the code).
#pragma once

#include <string>
#include <string_view>

#include "core/translate/modes.h"

namespace ltlcg::translate {

std::string ApplyVariant(std::string_view code, PromptVariant variant);

}  // namespace ltlcg::translate
