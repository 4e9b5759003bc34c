// Debian's Abseil is built without ABSL_USES_STD_STRING_VIEW, so absl::string_view is a type
// of its own and std::string_view does not convert to it implicitly. Public headers of this
// module speak std::string_view; the .cc files use Abseil's string utilities and convert at
// the boundary with these two O(1) helpers.
#pragma once

#include <string_view>

#include "absl/strings/string_view.h"

namespace ltlcg::translate {

inline absl::string_view AbslView(std::string_view s) { return {s.data(), s.size()}; }
inline std::string_view StdView(absl::string_view s) { return {s.data(), s.size()}; }

}  // namespace ltlcg::translate
