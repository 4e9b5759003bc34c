// The knobs of a translation request (paper section IV-B and the ablations of V-D) and the
// outcome statuses, with their stable text names used by the CLI, the JSON reports and the
// service. Kept apart from translator.h so the prompt library can use them too.
#pragma once

#include <string_view>

#include "absl/status/statusor.h"

namespace ltlcg::translate {

// kCodegen: LTLCodeGen (the LLM writes code, the sandbox runs it). kDirect: the NL2LTL
// baseline (the LLM writes the formula, the parser checks it).
enum class TranslateMode { kCodegen, kDirect };
// The paper's ablations: kNoExplanation drops the explanation comment block of the examples
// and asks for none; kNoComment drops the per-line comments.
enum class PromptVariant { kFull, kNoExplanation, kNoComment };

enum class TranslationStatus {
  kOk,
  kSyntaxFailure,   // no valid formula after max_attempts code-generation calls
  kUnknownObject,   // the LLM kept using object ids or propositions that do not exist
  kUnsatisfiable,   // every formula it wrote was unsatisfiable
  kInfeasible,      // satisfiable, but the planner proves it impossible on the given map
  kLlmUnavailable,  // the LLM could not be reached (or kept refusing: 429, 5xx, auth)
};

std::string_view ModeName(TranslateMode mode);          // "codegen" | "direct"
std::string_view VariantName(PromptVariant variant);    // "full" | "no-explanation" | ...
std::string_view StatusName(TranslationStatus status);  // "OK" | "SYNTAX_FAILURE" | ...
absl::StatusOr<TranslateMode> ParseMode(std::string_view name);
absl::StatusOr<PromptVariant> ParseVariant(std::string_view name);

}  // namespace ltlcg::translate
