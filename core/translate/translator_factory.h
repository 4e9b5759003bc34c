// Builds a ready Translator from deployment settings: the OpenAI-compatible backend
// (core/llm/openai_backend.h) and the prompt set (found with FindPromptDir when no directory
// is given). Shared by the CLI commands and the service so both configure translation alike.
#pragma once

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "core/llm/openai_backend.h"
#include "core/translate/translator.h"

namespace ltlcg::translate {

struct TranslatorSetup {
  llm::OpenAiConfig llm;
  std::string prompt_dir;  // empty: FindPromptDir()
  TranslatorOptions options;
};

absl::StatusOr<std::unique_ptr<Translator>> CreateTranslator(const TranslatorSetup& setup);

}  // namespace ltlcg::translate
