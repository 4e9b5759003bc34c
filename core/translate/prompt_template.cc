#include "core/translate/prompt_template.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/translate/absl_view.h"

namespace ltlcg::translate {
namespace {

bool IsNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

}  // namespace

absl::StatusOr<PromptTemplate> PromptTemplate::Parse(std::string_view name_in,
                                                     std::string_view text_in,
                                                     const std::set<std::string>& placeholders) {
  const absl::string_view name = AbslView(name_in), text = AbslView(text_in);
  PromptTemplate t;
  t.name_ = std::string(name);
  std::string literal;
  std::set<std::string> used;
  int line = 1;
  auto flush = [&] {
    if (literal.empty()) return;
    t.literal_size_ += literal.size();
    t.segments_.push_back({false, std::move(literal)});
    literal.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (c == '}') {
      if (i + 1 < text.size() && text[i + 1] == '}') {
        literal += '}';
        ++i;
        continue;
      }
      return absl::InvalidArgumentError(
          absl::StrCat(name, " line ", line, ": unmatched '}' (write '}}' for a literal brace)"));
    }
    if (c != '{') {
      literal += c;
      continue;
    }
    if (i + 1 < text.size() && text[i + 1] == '{') {
      literal += '{';
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < text.size() && IsNameChar(text[j])) ++j;
    if (j >= text.size() || text[j] != '}' || j == i + 1) {
      return absl::InvalidArgumentError(absl::StrCat(
          name, " line ", line, ": '{' must start a placeholder {name} (write '{{' for a brace)"));
    }
    std::string ph(text.substr(i + 1, j - i - 1));
    if (!placeholders.count(ph)) {
      return absl::InvalidArgumentError(absl::StrCat(name, " line ", line,
                                                     ": unknown placeholder {", ph, "} (allowed: {",
                                                     absl::StrJoin(placeholders, "}, {"), "})"));
    }
    flush();
    used.insert(ph);
    t.segments_.push_back({true, std::move(ph)});
    i = j;
  }
  flush();
  for (const auto& ph : placeholders) {
    if (!used.count(ph)) {
      return absl::InvalidArgumentError(
          absl::StrCat(name, ": placeholder {", ph, "} is missing from the template"));
    }
  }
  return t;
}

std::string PromptTemplate::Render(
    const std::map<std::string, std::string, std::less<>>& values) const {
  std::size_t size = literal_size_;
  for (const auto& s : segments_) {
    if (!s.placeholder) continue;
    if (auto it = values.find(s.text); it != values.end()) size += it->second.size();
  }
  std::string out;
  out.reserve(size);
  for (const auto& s : segments_) {
    if (!s.placeholder) {
      out += s.text;
    } else if (auto it = values.find(s.text); it != values.end()) {
      out += it->second;
    }
  }
  return out;
}

}  // namespace ltlcg::translate
