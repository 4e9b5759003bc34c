#include "core/translate/translator.h"

#include <algorithm>
#include <set>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "core/codegen/extract.h"
#include "core/codegen/sandbox.h"
#include "core/ltl/parser.h"
#include "core/ltl/printer.h"
#include "core/translate/absl_view.h"
#include "core/translate/object_ids.h"

namespace ltlcg::translate {
namespace {

// How much of a bad answer is shown back to the LLM: enough to see its mistake, bounded so a
// runaway reply cannot blow up the next prompt.
constexpr std::size_t kMaxAnswerEcho = 6000;

bool IsTransportError(const absl::Status& s) {
  return absl::IsCancelled(s) || absl::IsDeadlineExceeded(s);
}

std::string Truncate(absl::string_view s, std::size_t n) {
  if (s.size() <= n) return std::string(s);
  return absl::StrCat(s.substr(0, n), "\n... (truncated)");
}

// The rephrased instruction: the first line with text, without an echoed "Output text:"
// label or wrapping quotes/backticks.
std::string CleanRephrased(absl::string_view reply) {
  for (absl::string_view line : absl::StrSplit(reply, '\n')) {
    line = absl::StripAsciiWhitespace(line);
    if (line.empty() || absl::StartsWith(line, "```")) continue;
    absl::ConsumePrefix(&line, "Output text:");
    line = absl::StripAsciiWhitespace(line);
    while (line.size() >= 2 &&
           (line.front() == '"' || line.front() == '`' || line.front() == '\'') &&
           line.back() == line.front()) {
      line = absl::StripAsciiWhitespace(line.substr(1, line.size() - 2));
    }
    if (!line.empty()) return std::string(line);
  }
  return std::string(absl::StripAsciiWhitespace(reply));
}

// The formula text of a direct-mode reply: the text after an "LTL:" label if there is one,
// else the first line with text outside code fences; backticks and a final period removed.
std::string ExtractFormulaText(absl::string_view reply) {
  absl::string_view first;
  for (absl::string_view line : absl::StrSplit(reply, '\n')) {
    line = absl::StripAsciiWhitespace(line);
    if (line.empty() || absl::StartsWith(line, "```")) continue;
    if (absl::ConsumePrefix(&line, "LTL:") || absl::ConsumePrefix(&line, "Formula:")) {
      first = line;
      break;
    }
    if (first.empty()) first = line;
  }
  first = absl::StripAsciiWhitespace(first);
  while (!first.empty() && (first.front() == '`' || first.front() == '$')) first.remove_prefix(1);
  while (!first.empty() && (first.back() == '`' || first.back() == '.' || first.back() == '$')) {
    first.remove_suffix(1);
  }
  return std::string(absl::StripAsciiWhitespace(first));
}

struct SampleOutcome {
  bool ok = false;
  TranslationStatus kind = TranslationStatus::kSyntaxFailure;
  std::string message;
  std::optional<ltl::Formula> formula;  // over names; the last formula that ran
  std::string code;
  std::optional<plan::PlanResult> plan;  // the feasibility check's, when it ran
};

// One Translate() call: the request, the accumulated result and the LLM failure, if any.
class Run {
 public:
  Run(llm::LlmBackend& backend, const PromptLibrary& prompts, const TranslatorOptions& options,
      const TranslateRequest& request, const PromptDomain& domain, const CancelToken& cancel)
      : backend_(backend),
        prompts_(prompts),
        options_(options),
        request_(request),
        domain_(domain),
        cancel_(cancel),
        object_ids_(FormatObjectIds(request.objects)) {}

  TranslationResult& result() { return result_; }
  // Set when an LLM call failed; the caller turns it into a status or kLlmUnavailable.
  const absl::Status& llm_failure() const { return llm_failure_; }

  // Step 1. Returns false when an LLM call failed (llm_failure set) or the ids stayed wrong
  // (result status kUnknownObject).
  bool IdentifyObjects() {
    RetryNote retry;
    for (int attempt = 1; attempt <= options_.max_object_attempts; ++attempt) {
      auto reply =
          Call(prompts_.ObjectIdentification(domain_, object_ids_, request_.instruction, retry),
               options_.temperature);
      if (!reply.ok()) return false;
      std::string rephrased = CleanRephrased(*reply);
      auto unknown = UnknownObjectIds(rephrased, request_.objects.size());
      result_.rephrased = rephrased;
      if (unknown.empty()) return true;
      retry.previous_answer = rephrased;
      retry.failure_reason =
          absl::StrCat(absl::StrJoin(unknown, ", "), unknown.size() == 1 ? " is" : " are",
                       " not in the object id correspondence; use only object_1 .. ",
                       ObjectId(request_.objects.size() - 1), " as listed");
    }
    result_.status = TranslationStatus::kUnknownObject;
    result_.message = retry.failure_reason;
    return false;
  }

  // Steps 2-3 for one sample. A non-OK status is a transport failure to return as is.
  absl::StatusOr<SampleOutcome> Sample(double temperature) {
    SampleOutcome out;
    RetryNote retry;
    for (int attempt = 1; attempt <= options_.max_attempts; ++attempt) {
      const bool direct = request_.mode == TranslateMode::kDirect;
      auto reply =
          Call(direct ? prompts_.Direct(domain_, object_ids_, result_.rephrased, retry)
                      : prompts_.Codegen(domain_, request_.variant, result_.rephrased, retry),
               temperature);
      if (!reply.ok()) return reply.status();
      std::string code;
      absl::StatusOr<ltl::Formula> ids_formula = ParseAnswer(*reply, direct, &code);
      TranslationResult::Attempt record{code, ""};
      if (!ids_formula.ok()) {
        out.kind = TranslationStatus::kSyntaxFailure;
        out.message = std::string(ids_formula.status().message());
      } else {
        absl::Status checked = Check(*ids_formula, &out);
        if (!checked.ok()) return checked;
        out.code = code;
        if (out.ok) {
          result_.attempts.push_back(record);
          return out;
        }
      }
      record.error = out.message;
      result_.attempts.push_back(record);
      retry.previous_answer = Truncate(code, kMaxAnswerEcho);
      retry.failure_reason = out.message;
    }
    return out;
  }

 private:
  absl::StatusOr<std::string> Call(const std::string& prompt, double temperature) {
    if (absl::Status s = cancel_.Check(); !s.ok()) {
      llm_failure_ = s;
      return s;
    }
    llm::ChatRequest req;
    req.messages.push_back({"user", prompt});
    req.temperature = temperature;
    req.max_tokens = options_.max_tokens;
    auto completion = backend_.Complete(req, cancel_);
    ++result_.llm_calls;
    if (!completion.ok()) {
      llm_failure_ = completion.status();
      return completion.status();
    }
    result_.llm_ms += completion->latency_ms;
    result_.prompt_tokens += completion->prompt_tokens;
    result_.completion_tokens += completion->completion_tokens;
    return std::move(completion->text);
  }

  // The formula over object ids, or the failure reason; *code gets what is shown back.
  absl::StatusOr<ltl::Formula> ParseAnswer(absl::string_view reply, bool direct,
                                           std::string* code) {
    if (direct) {
      *code = ExtractFormulaText(reply);
      if (code->empty()) return absl::InvalidArgumentError("the answer contains no formula");
      ltl::ParseOptions opts;
      opts.syntax = ltl::Syntax::kSpot;
      auto f = ltl::ParseFormula(*code, opts);
      if (!f.ok()) {
        return absl::InvalidArgumentError(
            absl::StrCat("the formula does not parse: ", f.status().message()));
      }
      return f;
    }
    auto run = codegen::RunGeneratedCode(StdView(reply), options_.sandbox);
    if (run.ok()) {
      *code = run->code;
      return run->formula;
    }
    auto extracted = codegen::ExtractCode(StdView(reply));
    *code = extracted.ok() ? *extracted : std::string(absl::StripAsciiWhitespace(reply));
    return run.status();
  }

  // Step 3 on a formula that ran. Fills *out; a non-OK status is a transport failure.
  absl::Status Check(const ltl::Formula& ids_formula, SampleOutcome* out) {
    out->ok = false;
    auto named = MapIdsToNames(ids_formula, request_.objects);
    if (!named.ok()) {
      out->kind = TranslationStatus::kUnknownObject;
      out->message = std::string(named.status().message());
      return absl::OkStatus();
    }
    out->formula = *named;
    auto sat = automaton::IsSatisfiable(*named, options_.buchi);
    // A formula too large to decide is not reported as a translation failure: the planner
    // will bound its own work.
    if (sat.ok() && !*sat) {
      out->kind = TranslationStatus::kUnsatisfiable;
      out->message = absl::StrCat("the formula ", ltl::ToSpot(ids_formula),
                                  " is unsatisfiable: no robot behaviour can satisfy it, so its "
                                  "constraints contradict each other; re-read the instruction");
      return absl::OkStatus();
    }
    if (request_.map != nullptr && request_.start) {
      plan::PlanRequest preq;
      preq.formula = *named;
      preq.start = *request_.start;
      preq.connectivity = request_.connectivity;
      if (request_.automata != nullptr) {
        auto dfa = request_.automata->Get(preq.formula, request_.map->labels, cancel_);
        if (!dfa.ok()) return dfa.status();
        preq.dfa = *std::move(dfa);
      }
      auto plan = plan::PlanTask(*request_.map, preq, cancel_);
      if (!plan.ok()) return plan.status();
      if (plan->status == plan::PlanStatus::kInfeasible) {
        out->kind = TranslationStatus::kInfeasible;
        out->message = absl::StrCat("on this map the task is impossible: ", plan->diagnosis);
        return absl::OkStatus();
      }
      out->plan = *std::move(plan);
    }
    out->ok = true;
    out->message.clear();
    return absl::OkStatus();
  }

  llm::LlmBackend& backend_;
  const PromptLibrary& prompts_;
  const TranslatorOptions& options_;
  const TranslateRequest& request_;
  const PromptDomain& domain_;
  const CancelToken& cancel_;
  const std::string object_ids_;
  TranslationResult result_;
  absl::Status llm_failure_;
};

// Self-consistency: index of the first member of the largest group of equivalent formulas,
// and the group's size. Formulas the equivalence check cannot decide are only grouped with
// structurally equal ones.
std::pair<std::size_t, int> Vote(const std::vector<ltl::Formula>& formulas,
                                 const automaton::BuchiLimits& limits) {
  std::vector<std::size_t> representative;  // index of each group's first member
  std::vector<int> size;
  for (std::size_t i = 0; i < formulas.size(); ++i) {
    bool placed = false;
    for (std::size_t g = 0; g < representative.size() && !placed; ++g) {
      const ltl::Formula& rep = formulas[representative[g]];
      bool same = rep == formulas[i];
      if (!same) {
        auto eq = automaton::CheckEquivalence(rep, formulas[i], limits);
        same = eq.ok() && eq->equivalent;
      }
      if (same) {
        ++size[g];
        placed = true;
      }
    }
    if (!placed) {
      representative.push_back(i);
      size.push_back(1);
    }
  }
  std::size_t best = 0;
  for (std::size_t g = 1; g < size.size(); ++g) {
    if (size[g] > size[best]) best = g;
  }
  return {representative[best], size[best]};
}

std::string CacheKey(const std::string& model, const std::string& version,
                     const std::string& domain, const TranslateRequest& r) {
  std::string key =
      absl::StrCat(model, "\x1f", version, "\x1f", domain, "\x1f", AbslView(ModeName(r.mode)),
                   "\x1f", AbslView(VariantName(r.variant)), "\x1f", r.samples, "\x1f");
  for (const auto& o : r.objects) absl::StrAppend(&key, o.size(), ":", o, "\x1e");
  absl::StrAppend(&key, "\x1f", r.instruction);
  return key;
}

absl::Status ValidateRequest(const TranslateRequest& r, const TranslatorOptions& o) {
  if (absl::StripAsciiWhitespace(r.instruction).empty()) {
    return absl::InvalidArgumentError("the instruction is empty");
  }
  if (r.instruction.size() > o.max_instruction_bytes) {
    return absl::InvalidArgumentError(
        absl::StrCat("the instruction is longer than ", o.max_instruction_bytes, " bytes"));
  }
  if (r.objects.empty()) return absl::InvalidArgumentError("no objects given");
  if (r.objects.size() > o.max_objects) {
    return absl::InvalidArgumentError(absl::StrCat("more than ", o.max_objects, " objects"));
  }
  std::set<absl::string_view> seen;
  for (const auto& name : r.objects) {
    if (name.empty()) return absl::InvalidArgumentError("an object name is empty");
    if (!seen.insert(name).second) {
      return absl::InvalidArgumentError(absl::StrCat("object '", name, "' is listed twice"));
    }
  }
  if (r.samples < 1 || r.samples > o.max_samples) {
    return absl::InvalidArgumentError(
        absl::StrCat("samples must be between 1 and ", o.max_samples, ", got ", r.samples));
  }
  if (r.start && r.map == nullptr) {
    return absl::InvalidArgumentError("a start cell needs a map");
  }
  return absl::OkStatus();
}

void SetFormula(TranslationResult& result, const ltl::Formula& f) {
  result.formula = f;
  result.formula_spot = ltl::ToSpot(f);
  result.formula_lbt = ltl::ToLbt(f);
}

}  // namespace

Translator::Translator(std::shared_ptr<llm::LlmBackend> backend,
                       std::shared_ptr<const PromptLibrary> prompts, TranslatorOptions options)
    : backend_(std::move(backend)),
      prompts_(std::move(prompts)),
      options_(std::move(options)),
      cache_(options_.cache_capacity) {}

absl::StatusOr<TranslationResult> Translator::Translate(const TranslateRequest& request,
                                                        const CancelToken& cancel) {
  if (absl::Status s = ValidateRequest(request, options_); !s.ok()) return s;
  const std::string& domain_name =
      request.domain.empty() ? options_.default_domain : request.domain;
  auto domain = prompts_->Domain(domain_name);
  if (!domain.ok()) return absl::InvalidArgumentError(domain.status().message());

  const bool cacheable = request.map == nullptr;
  const std::string key =
      cacheable ? CacheKey(backend_->model(), prompts_->version(), domain_name, request)
                : std::string();
  if (cacheable) {
    if (auto hit = cache_.Get(key)) {
      hit->cached = true;
      hit->llm_ms = 0;
      hit->prompt_tokens = hit->completion_tokens = hit->llm_calls = 0;
      return *std::move(hit);
    }
  }

  Run run(*backend_, *prompts_, options_, request, **domain, cancel);
  TranslationResult& result = run.result();
  result.prompt_version = prompts_->version();
  for (std::size_t i = 0; i < request.objects.size(); ++i) {
    result.object_ids[ObjectId(i)] = request.objects[i];
  }
  auto llm_failed = [&]() -> absl::StatusOr<TranslationResult> {
    const absl::Status& s = run.llm_failure();
    if (IsTransportError(s)) return s;
    result.status = TranslationStatus::kLlmUnavailable;
    result.message = absl::StrCat("LLM call failed: ", s.ToString());
    return std::move(result);
  };

  if (!run.IdentifyObjects()) {
    if (!run.llm_failure().ok()) return llm_failed();
    return std::move(result);  // kUnknownObject
  }

  std::vector<SampleOutcome> outcomes;
  const double temperature =
      request.samples > 1 ? options_.sample_temperature : options_.temperature;
  for (int s = 0; s < request.samples; ++s) {
    auto outcome = run.Sample(temperature);
    if (!outcome.ok()) {
      if (!run.llm_failure().ok()) return llm_failed();
      return outcome.status();
    }
    outcomes.push_back(*std::move(outcome));
  }

  std::vector<ltl::Formula> good;
  std::vector<std::size_t> good_index;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (outcomes[i].ok) {
      good.push_back(*outcomes[i].formula);
      good_index.push_back(i);
    }
  }
  if (good.empty()) {
    // Every sample failed: report the first sample's last failure.
    const SampleOutcome& o = outcomes.front();
    result.status = o.kind;
    result.message = o.message;
    result.code = o.code;
    if (o.formula) SetFormula(result, *o.formula);
    return std::move(result);
  }
  auto [winner, votes] =
      good.size() == 1 ? std::pair<std::size_t, int>{0, 1} : Vote(good, options_.buchi);
  SampleOutcome& o = outcomes[good_index[winner]];
  result.status = TranslationStatus::kOk;
  result.code = o.code;
  result.votes = votes;
  result.plan = std::move(o.plan);
  SetFormula(result, *o.formula);
  if (cacheable) cache_.Put(key, result);
  return std::move(result);
}

}  // namespace ltlcg::translate
