// A prompt template: text with named placeholders `{name}` (`{{` and `}}` stand for literal
// braces). Parsed once when the prompt set loads, so every malformed template, unknown
// placeholder or missing placeholder is an error at start-up, never at request time.
//
// Parse is O(text length); Render is O(output length) with one map lookup per placeholder.
#pragma once

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace ltlcg::translate {

class PromptTemplate {
 public:
  // `placeholders`: the exact set the template must use. A placeholder outside the set, one
  // of the set that never occurs, or an unbalanced brace is InvalidArgument naming `name`.
  static absl::StatusOr<PromptTemplate> Parse(std::string_view name, std::string_view text,
                                              const std::set<std::string>& placeholders);

  // Every placeholder gets its value (missing values render empty: callers pass the full
  // set, and an optional part such as a retry note is simply "").
  std::string Render(const std::map<std::string, std::string, std::less<>>& values) const;

  const std::string& name() const { return name_; }

 private:
  struct Segment {
    bool placeholder;
    std::string text;  // literal text, or the placeholder name
  };
  std::string name_;
  std::vector<Segment> segments_;
  std::size_t literal_size_ = 0;
};

}  // namespace ltlcg::translate
