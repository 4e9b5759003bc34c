// Pieces shared by the infix and prefix parsers and the printers: character classes, quoted
// names, error messages. Internal to core/ltl.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "core/ltl/parser.h"

namespace ltlcg::ltl::internal {

// Debian's Abseil is built with its own absl::string_view (ABSL_OPTION_USE_STD_STRING_VIEW
// 0), which absl::StrCat needs; std::string_view does not convert implicitly.
inline absl::string_view Sv(std::string_view s) { return absl::string_view(s.data(), s.size()); }

inline bool IsIdentStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
inline bool IsIdentChar(char c) { return IsIdentStart(c) || (c >= '0' && c <= '9') || c == '.'; }
inline bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool IsIdentifier(std::string_view s);

// Length of the identifier starting at text[pos] (text[pos] must be IsIdentStart).
std::size_t IdentifierLength(std::string_view text, std::size_t pos);

// Reads the double-quoted name starting at text[pos] == '"'. On success sets *end to the
// index after the closing quote and *name to the unescaped name; `\"` and `\\` are the only
// escapes, a backslash before any other character stands for itself.
absl::Status LexQuoted(std::string_view text, std::size_t pos, std::size_t* end, std::string* name);

// Appends name double-quoted and escaped.
void AppendQuoted(std::string_view name, std::string* out);

// "column C: message" as InvalidArgument; column is 1-based, pos 0-based.
absl::Status SyntaxError(std::size_t pos, std::string_view message);

// How a token is named in "found ..." messages: `end of input` for an empty token,
// `name 'foo'` / `name "x y"` for names, `'&'` for operators, `character 0x07` for control
// bytes. Long tokens are cut at 40 bytes.
std::string DescribeToken(std::string_view token, bool is_name);

// Checks shared by both parsers.
absl::Status DepthError(std::size_t pos, const ParseLimits& limits);
absl::Status NodesError(std::size_t pos, const ParseLimits& limits);

absl::StatusOr<Formula> ParseSpot(std::string_view text, const ParseOptions& options);
absl::StatusOr<Formula> ParseLbt(std::string_view text, const ParseOptions& options);

}  // namespace ltlcg::ltl::internal
