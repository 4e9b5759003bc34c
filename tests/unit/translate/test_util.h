// Helpers for the translation tests: the repository's prompt set, and a scripted backend
// whose object-identification answers are computed from the prompt (so tests script only the
// interesting code-generation replies).
#pragma once

#include <map>
#include <memory>
#include <string>

#include "absl/strings/match.h"
#include "absl/strings/str_replace.h"
#include "core/llm/scripted_backend.h"
#include "core/translate/prompt_library.h"

namespace ltlcg::translate::testing {

inline std::shared_ptr<const PromptLibrary> RepoPrompts() {
  static auto lib = [] {
    auto l = PromptLibrary::LoadDir(LTLCG_SOURCE_DIR "/prompts");
    if (!l.ok()) {
      fprintf(stderr, "prompts do not load: %s\n", std::string(l.status().message()).c_str());
      abort();
    }
    return *l;
  }();
  return lib;
}

// The last "Input text:" line of an object-identification prompt.
inline std::string InputText(const std::string& prompt) {
  const std::size_t at = prompt.rfind("Input text: ");
  if (at == std::string::npos) return "";
  const std::size_t start = at + 12;
  return prompt.substr(start, prompt.find('\n', start) - start);
}

inline bool IsObjectPrompt(const llm::ChatRequest& r) {
  return absl::StrContains(r.messages.back().content, "Output text:");
}

inline bool IsCodegenPrompt(const llm::ChatRequest& r) {
  return absl::StrContains(r.messages.back().content, "def question():");
}

// Replaces object names by ids in the instruction (what a good LLM does).
inline std::string Rephrase(const std::string& text, const std::vector<std::string>& objects) {
  std::vector<std::pair<std::string, std::string>> repl;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    repl.emplace_back(objects[i], "object_" + std::to_string(i + 1));
  }
  return absl::StrReplaceAll(text, repl);
}

}  // namespace ltlcg::translate::testing
