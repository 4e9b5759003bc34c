#include "core/translate/example_variant.h"

#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "core/translate/absl_view.h"

namespace ltlcg::translate {
namespace {

constexpr absl::string_view kExplanationHeader = "# explanation of the instruction:";

// Offset of the '#' that starts a comment on this line, outside string literals; npos if none.
std::size_t CommentStart(absl::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == '\\') {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      return i;
    }
  }
  return absl::string_view::npos;
}

}  // namespace

std::string ApplyVariant(std::string_view code_in, PromptVariant variant) {
  const absl::string_view code = AbslView(code_in);
  if (variant == PromptVariant::kFull) return std::string(code);
  std::string out;
  out.reserve(code.size());
  bool in_explanation = false;
  absl::string_view docstring;  // the open docstring's delimiter, if inside one
  for (absl::string_view line : absl::StrSplit(code, '\n')) {
    const absl::string_view trimmed = absl::StripLeadingAsciiWhitespace(line);
    // Docstring lines are kept verbatim: a '#' there is text, not a comment.
    if (!docstring.empty()) {
      if (absl::StrContains(line, docstring)) docstring = {};
      absl::StrAppend(&out, line, "\n");
      continue;
    }
    for (absl::string_view delim : {absl::string_view("\"\"\""), absl::string_view("\'\'\'")}) {
      if (absl::StartsWith(trimmed, delim) &&
          !absl::StrContains(trimmed.substr(delim.size()), delim)) {
        docstring = delim;
      }
    }
    if (!docstring.empty()) {
      in_explanation = false;
      absl::StrAppend(&out, line, "\n");
      continue;
    }
    const bool whole_comment = absl::StartsWith(trimmed, "#");
    if (whole_comment && absl::StartsWith(trimmed, kExplanationHeader)) {
      in_explanation = true;
    } else if (!whole_comment) {
      in_explanation = false;
    }
    if (variant == PromptVariant::kNoExplanation) {
      if (in_explanation) continue;
    } else if (!in_explanation) {  // kNoComment
      if (whole_comment) continue;
      if (auto hash = CommentStart(line); hash != absl::string_view::npos) {
        line = absl::StripTrailingAsciiWhitespace(line.substr(0, hash));
      }
    }
    absl::StrAppend(&out, line, "\n");
  }
  // Every piece got a '\n', one more than the input had between its lines.
  if (!out.empty()) out.pop_back();
  return out;
}

}  // namespace ltlcg::translate
