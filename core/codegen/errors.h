// Python-like error messages of the sandbox. These strings are the `failure_reason` the
// translation loop feeds back to the LLM, so they follow Python's wording (which the model
// knows) and add the line of the reply's code and, where one exists, a fix:
//   NameError: name 'ltl_untill' is not defined (line 7); did you mean ltl_until?
#pragma once

#include <concepts>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"

namespace ltlcg::codegen {

// String concatenation over std::string_view and integers. (Debian's Abseil is built with
// its own absl::string_view, which absl::StrCat does not accept from std::string_view.)
namespace internal {
inline void AppendPiece(std::string& out, std::string_view s) { out.append(s); }
inline void AppendPiece(std::string& out, const char* s) { out.append(s); }
template <std::integral T>
requires(!std::same_as<T, char> && !std::same_as<T, bool>) void AppendPiece(std::string& out, T v) {
  out.append(std::to_string(v));
}
}  // namespace internal

template <typename... Args>
void Append(std::string* out, const Args&... args) {
  (internal::AppendPiece(*out, args), ...);
}
template <typename... Args>
std::string Cat(const Args&... args) {
  std::string out;
  Append(&out, args...);
  return out;
}

// "<kind>: <message> (line N)[; <hint>]" as INVALID_ARGUMENT; line <= 0 omits the line.
absl::Status PyError(std::string_view kind, int line, std::string_view message,
                     std::string_view hint = {});
// The same for a broken resource limit (RESOURCE_EXHAUSTED), so callers can tell runaway
// code from wrong code.
absl::Status LimitError(std::string_view kind, int line, std::string_view message);

// The candidate closest to `name` by edit distance, if it is close enough to be a likely
// typo (distance <= 2, and less than a third of the length); empty otherwise. O(total
// length of the candidates x |name|).
std::string ClosestName(std::string_view name, const std::vector<std::string>& candidates);

// Python's repr of a string: single quotes, escapes, truncated after `max_chars`.
std::string QuoteForMessage(std::string_view s, std::size_t max_chars = 40);

}  // namespace ltlcg::codegen
