#include "core/translate/modes.h"

#include "absl/strings/str_cat.h"
#include "core/translate/absl_view.h"

namespace ltlcg::translate {

std::string_view ModeName(TranslateMode mode) {
  return mode == TranslateMode::kDirect ? "direct" : "codegen";
}

std::string_view VariantName(PromptVariant variant) {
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

std::string_view StatusName(TranslationStatus status) {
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

absl::StatusOr<TranslateMode> ParseMode(std::string_view name_in) {
  const absl::string_view name = AbslView(name_in);
  if (name == "codegen") return TranslateMode::kCodegen;
  if (name == "direct") return TranslateMode::kDirect;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown mode '", name, "' (expected codegen or direct)"));
}

absl::StatusOr<PromptVariant> ParseVariant(std::string_view name_in) {
  const absl::string_view name = AbslView(name_in);
  if (name == "full") return PromptVariant::kFull;
  if (name == "no-explanation") return PromptVariant::kNoExplanation;
  if (name == "no-comment") return PromptVariant::kNoComment;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown variant '", name, "' (expected full, no-explanation or no-comment)"));
}

}  // namespace ltlcg::translate
