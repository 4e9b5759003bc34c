#include "core/automaton/lasso_word.h"

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"

namespace ltlcg::automaton {
namespace {

bool IsNameChar(char c) {
  return absl::ascii_isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '"' ||
         c == '-';
}

}  // namespace

std::string FormatLetters(const std::vector<ltl::Letter>& letters) {
  return absl::StrJoin(letters, ";", [](std::string* out, const ltl::Letter& l) {
    absl::StrAppend(out, absl::StrJoin(l, ","));
  });
}

std::string FormatLasso(const LassoWord& word) {
  std::string out = FormatLetters(word.prefix);
  if (!word.prefix.empty()) out += ";";
  absl::StrAppend(&out, "cycle{", FormatLetters(word.loop), "}");
  return out;
}

// Debian's Abseil has its own string_view type, so std::string_view is converted on entry.
absl::StatusOr<std::vector<ltl::Letter>> ParseLetters(std::string_view input) {
  const absl::string_view text(input.data(), input.size());
  std::vector<ltl::Letter> letters;
  for (absl::string_view part : absl::StrSplit(text, ';')) {
    ltl::Letter letter;
    for (absl::string_view name : absl::StrSplit(part, ',')) {
      name = absl::StripAsciiWhitespace(name);
      if (name.empty()) {
        if (absl::StripAsciiWhitespace(part).empty()) break;  // the empty letter
        return absl::InvalidArgumentError(
            absl::StrCat("empty proposition name in letter '", part, "'"));
      }
      for (char c : name) {
        if (!IsNameChar(c)) {
          return absl::InvalidArgumentError(
              absl::StrCat("invalid character '", std::string(1, c), "' in proposition '", name,
                           "' (letters are separated by ';', propositions by ',')"));
        }
      }
      letter.emplace_back(name.data(), name.size());
    }
    letters.push_back(std::move(letter));
  }
  return letters;
}

absl::StatusOr<LassoWord> ParseLasso(std::string_view input) {
  const absl::string_view text =
      absl::StripAsciiWhitespace(absl::string_view(input.data(), input.size()));
  const std::size_t open = text.find("cycle{");
  if (open == absl::string_view::npos || !absl::EndsWith(text, "}")) {
    return absl::InvalidArgumentError("lasso word: expected PREFIX;cycle{LOOP}");
  }
  LassoWord word;
  absl::string_view prefix = text.substr(0, open);
  if (!prefix.empty()) {
    if (!absl::EndsWith(prefix, ";")) {
      return absl::InvalidArgumentError("lasso word: expected ';' before cycle{");
    }
    absl::string_view letters = prefix.substr(0, prefix.size() - 1);
    absl::StatusOr<std::vector<ltl::Letter>> p =
        ParseLetters(std::string_view(letters.data(), letters.size()));
    if (!p.ok()) return p.status();
    word.prefix = *std::move(p);
  }
  const std::size_t body = open + 6;
  const absl::string_view loop_text = text.substr(body, text.size() - 1 - body);
  absl::StatusOr<std::vector<ltl::Letter>> loop =
      ParseLetters(std::string_view(loop_text.data(), loop_text.size()));
  if (!loop.ok()) return loop.status();
  word.loop = *std::move(loop);
  return word;
}

}  // namespace ltlcg::automaton
