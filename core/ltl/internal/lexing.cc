#include "core/ltl/internal/lexing.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace ltlcg::ltl::internal {

bool IsIdentifier(std::string_view s) {
  if (s.empty() || !IsIdentStart(s[0])) return false;
  for (char c : s) {
    if (!IsIdentChar(c)) return false;
  }
  return true;
}

std::size_t IdentifierLength(std::string_view text, std::size_t pos) {
  std::size_t end = pos + 1;
  while (end < text.size() && IsIdentChar(text[end])) ++end;
  return end - pos;
}

absl::Status LexQuoted(std::string_view text, std::size_t pos, std::size_t* end,
                       std::string* name) {
  name->clear();
  std::size_t i = pos + 1;
  while (i < text.size()) {
    char c = text[i];
    if (c == '"') {
      *end = i + 1;
      return absl::OkStatus();
    }
    if (c == '\\' && i + 1 < text.size() && (text[i + 1] == '"' || text[i + 1] == '\\')) {
      name->push_back(text[i + 1]);
      i += 2;
      continue;
    }
    name->push_back(c);
    ++i;
  }
  return SyntaxError(text.size(), absl::StrCat("expected '\"' to close the name quoted at column ",
                                               pos + 1, ", found end of input"));
}

void AppendQuoted(std::string_view name, std::string* out) {
  out->push_back('"');
  for (char c : name) {
    if (c == '"' || c == '\\') out->push_back('\\');
    out->push_back(c);
  }
  out->push_back('"');
}

absl::Status SyntaxError(std::size_t pos, std::string_view message) {
  return absl::InvalidArgumentError(absl::StrCat("column ", pos + 1, ": ", Sv(message)));
}

std::string DescribeToken(std::string_view token, bool is_name) {
  if (token.empty()) return "end of input";
  if (token.size() > 40) token = token.substr(0, 40);
  if (is_name)
    return token[0] == '"' ? absl::StrCat("name ", Sv(token))
                           : absl::StrCat("name '", Sv(token), "'");
  if (token.size() == 1 && (static_cast<unsigned char>(token[0]) < 0x20 ||
                            static_cast<unsigned char>(token[0]) >= 0x7f)) {
    return absl::StrFormat("character 0x%02x", static_cast<unsigned char>(token[0]));
  }
  return absl::StrCat("'", Sv(token), "'");
}

absl::Status DepthError(std::size_t pos, const ParseLimits& limits) {
  return SyntaxError(pos, absl::StrCat("formula nested deeper than the limit of ", limits.max_depth,
                                       " (max_depth)"));
}

absl::Status NodesError(std::size_t pos, const ParseLimits& limits) {
  return SyntaxError(pos, absl::StrCat("formula has more than ", limits.max_nodes,
                                       " operators and operands (max_nodes)"));
}

}  // namespace ltlcg::ltl::internal
