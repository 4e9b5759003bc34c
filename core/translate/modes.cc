#include "core/translate/modes.h"

#include "absl/strings/str_cat.h"

namespace ltlcg::translate {

absl::string_view ModeName(TranslateMode mode) {
  return mode == TranslateMode::kDirect ? "direct" : "codegen";
}

absl::string_view VariantName(PromptVariant variant) {
  switch (variant) {
    case PromptVariant::kFull:
      return "full";
    case PromptVariant::kNoExplanation:
      return "no-explanation";
    case PromptVariant::kNoComment:
      return "no-comment";
  }
  return "full";
}

absl::string_view StatusName(TranslationStatus status) {
  switch (status) {
    case TranslationStatus::kOk:
      return "OK";
    case TranslationStatus::kSyntaxFailure:
      return "SYNTAX_FAILURE";
    case TranslationStatus::kUnknownObject:
      return "UNKNOWN_OBJECT";
    case TranslationStatus::kUnsatisfiable:
      return "UNSATISFIABLE";
    case TranslationStatus::kInfeasible:
      return "INFEASIBLE";
    case TranslationStatus::kLlmUnavailable:
      return "LLM_UNAVAILABLE";
  }
  return "UNKNOWN";
}

absl::StatusOr<TranslateMode> ParseMode(absl::string_view name) {
  if (name == "codegen") return TranslateMode::kCodegen;
  if (name == "direct") return TranslateMode::kDirect;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown mode '", name, "' (expected codegen or direct)"));
}

absl::StatusOr<PromptVariant> ParseVariant(absl::string_view name) {
  if (name == "full") return PromptVariant::kFull;
  if (name == "no-explanation") return PromptVariant::kNoExplanation;
  if (name == "no-comment") return PromptVariant::kNoComment;
  return absl::InvalidArgumentError(absl::StrCat(
      "unknown variant '", name, "' (expected full, no-explanation or no-comment)"));
}

}  // namespace ltlcg::translate
