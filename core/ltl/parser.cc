// Entry point: input limits, syntax selection (kAuto), dispatch to parse_spot.cc/parse_lbt.cc.
#include "core/ltl/parser.h"

#include "absl/strings/str_cat.h"
#include "core/ltl/internal/lexing.h"

namespace ltlcg::ltl {
namespace {

// True if the first word of text is an LBT binary operator, which can not begin an infix
// formula (& |) or would be a lone name there (i e U R V W): the author meant prefix syntax.
bool StartsWithLbtBinary(std::string_view text, const ParseOptions& options) {
  std::size_t pos = 0;
  while (pos < text.size() && internal::IsSpace(text[pos])) ++pos;
  if (pos >= text.size()) return false;
  if (text[pos] == '&' || text[pos] == '|') return true;
  if (!internal::IsIdentStart(text[pos])) return false;
  const std::string_view word = text.substr(pos, internal::IdentifierLength(text, pos));
  if (word.size() != 1 || std::string_view("ieURVW").find(word[0]) == std::string_view::npos) {
    return false;
  }
  for (const std::string& l : options.prefix_letter_aps) {
    if (l == word) return false;
  }
  return true;
}

}  // namespace

absl::StatusOr<Formula> ParseFormula(std::string_view text, const ParseOptions& options) {
  if (text.size() > options.limits.max_length) {
    return absl::InvalidArgumentError(absl::StrCat("formula is ", text.size(),
                                                   " bytes long, more than the limit of ",
                                                   options.limits.max_length, " (max_length)"));
  }
  switch (options.syntax) {
    case Syntax::kSpot:
      return internal::ParseSpot(text, options);
    case Syntax::kLbt:
      return internal::ParseLbt(text, options);
    case Syntax::kAuto:
      break;
  }
  absl::StatusOr<Formula> infix = internal::ParseSpot(text, options);
  if (infix.ok()) return infix;
  absl::StatusOr<Formula> prefix = internal::ParseLbt(text, options);
  if (prefix.ok()) return prefix;
  return StartsWithLbtBinary(text, options) ? prefix : infix;
}

absl::StatusOr<Formula> ParseFormula(std::string_view text, Syntax syntax) {
  ParseOptions options;
  options.syntax = syntax;
  return ParseFormula(text, options);
}

absl::StatusOr<Syntax> ParseSyntaxName(std::string_view name) {
  if (name == "auto") return Syntax::kAuto;
  if (name == "spot") return Syntax::kSpot;
  if (name == "lbt") return Syntax::kLbt;
  return absl::InvalidArgumentError(absl::StrCat("unknown formula syntax '", internal::Sv(name),
                                                 "' (expected auto, spot or lbt)"));
}

}  // namespace ltlcg::ltl
