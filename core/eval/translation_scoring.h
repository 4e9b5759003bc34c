// Shared machinery of the translation evaluations (eng2ltl.h: paper Table II, tiers.h:
// Table IV): scoring one translation against a reference formula by LTL equivalence,
// running cases on a bounded pool of threads, and mean / standard deviation.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/automaton/equivalence.h"
#include "core/ltl/formula.h"
#include "core/translate/translator.h"
#include "core/util/cancel.h"
#include "nlohmann/json.hpp"

namespace ltlcg::eval {

enum class Verdict {
  kCorrect,           // a formula equivalent to the reference
  kSemanticFailure,   // a valid formula with another meaning (or unknown object, unsat, ...)
  kSyntacticFailure,  // no valid formula after the retries (SYNTAX_FAILURE)
  kError,             // the LLM could not be reached, or the call was cut by a deadline
};
std::string_view VerdictName(Verdict v);  // "correct" | "semantic" | "syntactic" | "error"

struct ScoredCase {
  Verdict verdict = Verdict::kError;
  std::string status;   // translation status name, or the transport status
  std::string formula;  // what the translator produced (Spot), empty if none
  std::string witness;  // a lasso word on which formula and reference differ
  std::string message;
  std::string rephrased;
  int attempts = 0;
  bool cached = false;
  double llm_ms = 0;   // LLM time as reported by the backend (retries and back-off included)
  double wall_ms = 0;  // the whole Translate() call
};

// Scores `translated` against `reference` (both over the same proposition names). An
// equivalence check that exceeds `limits` counts as a semantic failure with that message.
ScoredCase ScoreTranslation(const absl::StatusOr<translate::TranslationResult>& translated,
                            const ltl::Formula& reference,
                            const automaton::BuchiLimits& limits = {});

// How an evaluation translates every one of its cases (the translator flags of `ltlcg eval`).
struct TranslationSettings {
  translate::TranslateMode mode = translate::TranslateMode::kCodegen;
  translate::PromptVariant variant = translate::PromptVariant::kFull;
  int samples = 1;
  // {"mode", "variant", "samples"}, for a report.
  nlohmann::json ToJson() const;
};

// One evaluation case: translates `instruction` over `objects` (with the prompt examples of
// `domain`, empty for the default), scores the result against `reference`, and times the
// whole Translate() call (wall_ms).
ScoredCase TranslateAndScore(translate::Translator& translator, const TranslationSettings& settings,
                             std::string instruction, std::vector<std::string> objects,
                             std::string domain, const ltl::Formula& reference,
                             const CancelToken& cancel);

nlohmann::json ScoredCaseJson(const ScoredCase& c);

// Runs fn(0) .. fn(n-1) on min(concurrency, n) threads (at least one); progress(done) is
// called after each case from the finishing thread, serialised. Returns once all are done.
void ParallelFor(int n, int concurrency, const std::function<void(int)>& fn,
                 const std::function<void(int done)>& progress = {});

struct MeanStd {
  double mean = 0, std = 0;  // population standard deviation, as Table IV reports spread
};
MeanStd ComputeMeanStd(const std::vector<double>& values);

// Counts per verdict over a set of cases, as JSON {"cases", "correct", "semantic_failure",
// "syntactic_failure", "errors", "accuracy", and the percentages}.
nlohmann::json VerdictSummary(const std::vector<const ScoredCase*>& cases);

}  // namespace ltlcg::eval
