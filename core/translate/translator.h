// Natural language -> LTL (paper section IV-B), with the checks the paper lacks.
//
// Pipeline of Translate():
//   1. Object identification: one LLM call rephrases the instruction with object ids
//      (object_N = request.objects[N-1]); ids outside the list are fed back and retried.
//   2. kCodegen: the LLM writes `def question():`, the sandbox extracts and runs it
//      (core/codegen). kDirect (NL2LTL baseline): the LLM writes the formula, the parser
//      reads it. Any failure text becomes failure_reason, the previous answer
//      previous_answer, and the call is retried, up to max_attempts calls in all.
//   3. Checks on a formula that ran, each fed back the same way: every proposition is one of
//      the objects; the formula is satisfiable (automaton/equivalence.h); with a map and a
//      start cell, the planner finds a path with the request's connectivity (else its
//      diagnosis is the failure reason), and that plan is returned with the formula.
//   4. samples > 1: self-consistency. Step 2-3 run `samples` times at sample_temperature;
//      successful formulas are grouped by LTL equivalence and the largest group wins
//      (ties: the group found first).
//   5. A thread-safe LRU cache keyed by model, prompt version, domain, mode, variant,
//      samples, objects and instruction answers repeated requests (successes only, and only
//      without a map, whose feasibility is not part of the key).
// Statuses are kept apart: the final status is the category of the last attempt's failure.
// Only transport-level failures are a non-OK StatusOr: CANCELLED, DEADLINE_EXCEEDED, and
// INVALID_ARGUMENT for a malformed request; an unreachable LLM is kLlmUnavailable inside
// the result. The CancelToken reaches every LLM call and the feasibility search.
//
// Cost outside the LLM calls: rendering (linear in the prompt), the sandbox (bounded by
// SandboxLimits), the satisfiability check (exponential in the formula in theory, a
// millisecond for task-sized formulas), and with a map one PlanTask.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/automaton/equivalence.h"
#include "core/codegen/limits.h"
#include "core/llm/backend.h"
#include "core/ltl/formula.h"
#include "core/map/semantic_grid.h"
#include "core/plan/planning_dfa_cache.h"
#include "core/plan/task_planner.h"
#include "core/translate/lru_cache.h"
#include "core/translate/modes.h"
#include "core/translate/prompt_library.h"
#include "core/util/cancel.h"

namespace ltlcg::translate {

struct TranslatorOptions {
  int max_attempts = 3;             // code-generation (or formula) calls per sample, as the paper
  int max_object_attempts = 3;      // object identification calls
  double temperature = 0;           // single-sample calls
  double sample_temperature = 0.7;  // self-consistency samples
  int max_tokens = 1024;
  std::size_t cache_capacity = 1024;  // 0 disables the cache
  int max_samples = 16;
  std::size_t max_instruction_bytes = 4096;
  std::size_t max_objects = 512;
  codegen::SandboxLimits sandbox;
  automaton::BuchiLimits buchi;
  std::string default_domain = std::string(kDefaultDomain);
};

struct TranslateRequest {
  std::string instruction;
  std::vector<std::string> objects;  // proposition names; ids object_1.. in order
  TranslateMode mode = TranslateMode::kCodegen;
  PromptVariant variant = PromptVariant::kFull;
  int samples = 1;
  const plan::PreparedMap* map = nullptr;  // optional: enables the feasibility check
  std::optional<map::Cell> start;          // start cell for the feasibility check
  // The motion model of the check's plan (TranslationResult::plan): the one the caller plans
  // with, so that plan can be used as it is. (Feasibility itself does not depend on it: no
  // corner cutting means every diagonal move has an orthogonal detour.)
  plan::Connectivity connectivity = plan::Connectivity::k8;
  // Optional, with `map`: that map's automata, so the check and the plan that follows it
  // build the formula's automaton once.
  plan::PlanningDfaCache* automata = nullptr;
  std::string domain;  // prompt example set; empty = default_domain
};

struct TranslationResult {
  TranslationStatus status = TranslationStatus::kOk;
  std::string message;   // why it failed (empty when kOk)
  ltl::Formula formula;  // over object names (the last formula that ran, also on failure)
  std::string formula_spot, formula_lbt;
  std::string code;       // the code (or formula text in direct mode) that produced it
  std::string rephrased;  // the instruction with object ids
  std::map<std::string, std::string> object_ids;  // "object_1" -> "chair"
  struct Attempt {
    std::string code, error;  // error empty for the attempt that succeeded
  };
  std::vector<Attempt> attempts;  // code-generation calls, all samples, in order
  double llm_ms = 0;
  int prompt_tokens = 0, completion_tokens = 0;
  int llm_calls = 0;  // object identification included
  int votes = 0;      // size of the winning equivalence group (samples > 1), else 1 if ok
  bool cached = false;
  std::string prompt_version;
  // The feasibility check's plan of `formula` (status kOk with a map and a start): the
  // optimal plan a PlanTask with the same start and connectivity would return, so a caller
  // that plans next does not search twice.
  std::optional<plan::PlanResult> plan;
};

class Translator {
 public:
  Translator(std::shared_ptr<llm::LlmBackend> backend, std::shared_ptr<const PromptLibrary> prompts,
             TranslatorOptions options = {});

  absl::StatusOr<TranslationResult> Translate(const TranslateRequest& request,
                                              const CancelToken& cancel = {});

  const TranslatorOptions& options() const { return options_; }
  const PromptLibrary& prompts() const { return *prompts_; }
  std::string model() const { return backend_->model(); }
  std::size_t cache_size() const { return cache_.size(); }

 private:
  std::shared_ptr<llm::LlmBackend> backend_;
  std::shared_ptr<const PromptLibrary> prompts_;
  TranslatorOptions options_;
  LruCache<TranslationResult> cache_;
};

}  // namespace ltlcg::translate
