#include "core/translate/translator_factory.h"

namespace ltlcg::translate {

absl::StatusOr<std::unique_ptr<Translator>> CreateTranslator(const TranslatorSetup& setup) {
  std::string dir = setup.prompt_dir;
  if (dir.empty()) {
    auto found = FindPromptDir();
    if (!found.ok()) return found.status();
    dir = *found;
  }
  auto prompts = PromptLibrary::LoadDir(dir);
  if (!prompts.ok()) return prompts.status();
  auto backend = llm::CreateOpenAiBackend(setup.llm);
  if (!backend.ok()) return backend.status();
  return std::make_unique<Translator>(std::shared_ptr<llm::LlmBackend>(*std::move(backend)),
                                      *std::move(prompts), setup.options);
}

}  // namespace ltlcg::translate
