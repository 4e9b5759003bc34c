#include "core/eval/translation_scoring.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "absl/strings/str_cat.h"
#include "core/automaton/lasso_word.h"
#include "core/ltl/printer.h"

namespace ltlcg::eval {

std::string_view VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kCorrect:
      return "correct";
    case Verdict::kSemanticFailure:
      return "semantic";
    case Verdict::kSyntacticFailure:
      return "syntactic";
    case Verdict::kError:
      return "error";
  }
  return "error";
}

ScoredCase ScoreTranslation(const absl::StatusOr<translate::TranslationResult>& translated,
                            const ltl::Formula& reference, const automaton::BuchiLimits& limits) {
  ScoredCase c;
  if (!translated.ok()) {
    c.verdict = Verdict::kError;
    c.status = std::string(absl::StatusCodeToString(translated.status().code()));
    c.message = std::string(translated.status().message());
    return c;
  }
  const auto& r = *translated;
  c.status = std::string(translate::StatusName(r.status));
  c.message = r.message;
  c.rephrased = r.rephrased;
  c.attempts = static_cast<int>(r.attempts.size());
  c.cached = r.cached;
  c.llm_ms = r.llm_ms;
  if (!r.formula_spot.empty()) c.formula = r.formula_spot;
  switch (r.status) {
    case translate::TranslationStatus::kLlmUnavailable:
      c.verdict = Verdict::kError;
      return c;
    case translate::TranslationStatus::kSyntaxFailure:
      c.verdict = Verdict::kSyntacticFailure;
      return c;
    case translate::TranslationStatus::kOk:
      break;
    default:  // unknown object, unsatisfiable, infeasible: valid output, wrong meaning
      c.verdict = Verdict::kSemanticFailure;
      return c;
  }
  if (r.formula == reference) {  // hash-consed: structural equality is O(1) and decisive
    c.verdict = Verdict::kCorrect;
    return c;
  }
  auto eq = automaton::CheckEquivalence(r.formula, reference, limits);
  if (!eq.ok()) {
    c.verdict = Verdict::kSemanticFailure;
    c.message = absl::StrCat("equivalence check failed: ", eq.status().message());
    return c;
  }
  if (eq->equivalent) {
    c.verdict = Verdict::kCorrect;
  } else {
    c.verdict = Verdict::kSemanticFailure;
    if (eq->witness) c.witness = automaton::FormatLasso(*eq->witness);
    c.message = absl::StrCat("not equivalent to the reference ", ltl::ToSpot(reference));
  }
  return c;
}

nlohmann::json TranslationSettings::ToJson() const {
  return {{"mode", translate::ModeName(mode)},
          {"variant", translate::VariantName(variant)},
          {"samples", samples}};
}

ScoredCase TranslateAndScore(translate::Translator& translator, const TranslationSettings& settings,
                             std::string instruction, std::vector<std::string> objects,
                             std::string domain, const ltl::Formula& reference,
                             const CancelToken& cancel) {
  translate::TranslateRequest request;
  request.instruction = std::move(instruction);
  request.objects = std::move(objects);
  request.mode = settings.mode;
  request.variant = settings.variant;
  request.samples = settings.samples;
  request.domain = std::move(domain);
  const auto start = std::chrono::steady_clock::now();
  auto result = translator.Translate(request, cancel);
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ScoredCase scored = ScoreTranslation(result, reference);
  scored.wall_ms = wall_ms;
  return scored;
}

nlohmann::json ScoredCaseJson(const ScoredCase& c) {
  nlohmann::json j = {{"verdict", VerdictName(c.verdict)},
                      {"status", c.status},
                      {"formula", c.formula},
                      {"attempts", c.attempts},
                      {"cached", c.cached},
                      {"llm_ms", c.llm_ms},
                      {"wall_ms", c.wall_ms}};
  if (!c.rephrased.empty()) j["rephrased"] = c.rephrased;
  if (!c.message.empty()) j["message"] = c.message;
  if (!c.witness.empty()) j["witness"] = c.witness;
  return j;
}

void ParallelFor(int n, int concurrency, const std::function<void(int)>& fn,
                 const std::function<void(int done)>& progress) {
  std::atomic<int> next{0};
  std::mutex progress_mu;
  int done = 0;
  auto worker = [&] {
    for (int i = next.fetch_add(1); i < n; i = next.fetch_add(1)) {
      fn(i);
      std::lock_guard<std::mutex> lock(progress_mu);
      ++done;
      if (progress) progress(done);
    }
  };
  const int threads = std::max(1, std::min(concurrency, n));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

MeanStd ComputeMeanStd(const std::vector<double>& values) {
  MeanStd m;
  if (values.empty()) return m;
  for (double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  double var = 0;
  for (double v : values) var += (v - m.mean) * (v - m.mean);
  m.std = std::sqrt(var / static_cast<double>(values.size()));
  return m;
}

nlohmann::json VerdictSummary(const std::vector<const ScoredCase*>& cases) {
  int counts[4] = {0, 0, 0, 0};
  for (const ScoredCase* c : cases) ++counts[static_cast<int>(c->verdict)];
  const double n = static_cast<double>(cases.size());
  auto pct = [&](int k) { return n > 0 ? 100.0 * k / n : 0.0; };
  return {{"cases", cases.size()},
          {"correct", counts[0]},
          {"semantic_failure", counts[1]},
          {"syntactic_failure", counts[2]},
          {"errors", counts[3]},
          {"accuracy_pct", pct(counts[0])},
          {"semantic_failure_pct", pct(counts[1])},
          {"syntactic_failure_pct", pct(counts[2])},
          {"error_pct", pct(counts[3])}};
}

}  // namespace ltlcg::eval
