// Flags shared by the commands that translate (`translate`, `eval eng2ltl`, `eval tiers`,
// `eval gtb --translator llm`): the LLM endpoint, the prompt set and the translation knobs.
// Header-only so each command file stays self-contained.
//
//   --llm-url URL        OpenAI-compatible base URL, e.g. https://api.openai.com/v1 or the
//                        mock's http://127.0.0.1:PORT/v1 (required)
//   --model M            model name (required)
//   --prompt-dir DIR     prompt set (default: the repository's prompts/, see FindPromptDir)
//   --api-key-file F     file whose first line is the API key (default: $OPENAI_API_KEY)
//   --timeout-ms T       deadline of one whole translation (default 180000)
//   --max-attempts N     code-generation calls per translation (default 3)
//   --mode codegen|direct, --variant full|no-explanation|no-comment, --samples K
#pragma once

#include <chrono>
#include <memory>
#include <set>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "client/ltlcg/args.h"
#include "core/translate/translator_factory.h"

namespace ltlcg::cli {

inline const std::set<std::string>& TranslatorValueFlags() {
  static const std::set<std::string> flags = {"llm-url",      "model",      "prompt-dir",
                                              "api-key-file", "timeout-ms", "max-attempts",
                                              "mode",         "variant",    "samples"};
  return flags;
}

inline std::set<std::string> WithTranslatorFlags(std::set<std::string> own) {
  own.insert(TranslatorValueFlags().begin(), TranslatorValueFlags().end());
  return own;
}

struct TranslatorFlags {
  std::unique_ptr<translate::Translator> translator;
  translate::TranslateMode mode = translate::TranslateMode::kCodegen;
  translate::PromptVariant variant = translate::PromptVariant::kFull;
  int samples = 1;
  std::chrono::milliseconds timeout{180000};
};

// Errors: InvalidArgument for a bad or missing flag (exit 2), others from loading (prompts
// that do not load are bad input too: NotFound / InvalidArgument).
inline absl::StatusOr<TranslatorFlags> TranslatorFromArgs(const Args& args) {
  TranslatorFlags out;
  translate::TranslatorSetup setup;
  auto url = args.Get("llm-url");
  auto model = args.Get("model");
  if (!url || url->empty()) return absl::InvalidArgumentError("--llm-url is required");
  if (!model || model->empty()) return absl::InvalidArgumentError("--model is required");
  setup.llm.base_url = *url;
  setup.llm.model = *model;
  setup.llm.api_key_file = args.GetOr("api-key-file", "");
  setup.prompt_dir = args.GetOr("prompt-dir", "");
  auto timeout = args.GetInt("timeout-ms", 180000);
  auto attempts = args.GetInt("max-attempts", 3);
  auto samples = args.GetInt("samples", 1);
  for (const auto* s : {&timeout, &attempts, &samples}) {
    if (!s->ok()) return s->status();
  }
  if (*timeout <= 0) return absl::InvalidArgumentError("--timeout-ms must be positive");
  if (*attempts < 1) return absl::InvalidArgumentError("--max-attempts must be at least 1");
  out.timeout = std::chrono::milliseconds(*timeout);
  out.samples = *samples;
  setup.llm.total_timeout = out.timeout;
  setup.options.max_attempts = *attempts;
  auto mode = translate::ParseMode(args.GetOr("mode", "codegen"));
  if (!mode.ok()) return mode.status();
  auto variant = translate::ParseVariant(args.GetOr("variant", "full"));
  if (!variant.ok()) return variant.status();
  out.mode = *mode;
  out.variant = *variant;
  if (out.samples < 1 || out.samples > setup.options.max_samples) {
    return absl::InvalidArgumentError(
        absl::StrCat("--samples must be between 1 and ", setup.options.max_samples));
  }
  auto translator = translate::CreateTranslator(setup);
  if (!translator.ok()) return translator.status();
  out.translator = *std::move(translator);
  return out;
}

}  // namespace ltlcg::cli
