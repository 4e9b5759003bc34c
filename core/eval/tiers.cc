#include "core/eval/tiers.h"

#include <algorithm>
#include <fstream>
#include <map>

#include "absl/strings/str_cat.h"
#include "core/ltl/parser.h"

namespace ltlcg::eval {

absl::StatusOr<std::vector<TierCase>> LoadTierCases(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", path));
  std::vector<TierCase> cases;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto bad = [&](absl::string_view why) {
      return absl::InvalidArgumentError(absl::StrCat(path, ":", n, ": ", why));
    };
    auto j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object()) return bad("not a JSON object");
    if (!j.contains("tier") || !j["tier"].is_number_integer())
      return bad("tier must be an integer");
    if (!j.contains("instruction") || !j["instruction"].is_string()) {
      return bad("instruction must be a string");
    }
    if (!j.contains("reference") || !j["reference"].is_string()) {
      return bad("reference must be a string");
    }
    if (!j.contains("objects") || !j["objects"].is_array() || j["objects"].empty()) {
      return bad("objects must be a non-empty array of strings");
    }
    TierCase c;
    c.line = n;
    c.tier = j["tier"].get<int>();
    if (c.tier < 1) return bad("tier must be at least 1");
    c.instruction = j["instruction"].get<std::string>();
    c.reference = j["reference"].get<std::string>();
    for (const auto& o : j["objects"]) {
      if (!o.is_string()) return bad("objects must be a non-empty array of strings");
      c.objects.push_back(o.get<std::string>());
    }
    if (j.contains("domain")) {
      if (!j["domain"].is_string()) return bad("domain must be a string");
      c.domain = j["domain"].get<std::string>();
    }
    auto ref = ltl::ParseFormula(c.reference);
    if (!ref.ok()) return bad(absl::StrCat("reference does not parse: ", ref.status().message()));
    for (const auto& p : ref->Propositions()) {
      if (std::find(c.objects.begin(), c.objects.end(), p) == c.objects.end()) {
        return bad(absl::StrCat("reference uses '", p, "', which is not among the objects"));
      }
    }
    cases.push_back(std::move(c));
  }
  if (cases.empty()) return absl::InvalidArgumentError(absl::StrCat(path, ": no cases"));
  return cases;
}

absl::StatusOr<TiersReport> RunTiers(translate::Translator& translator, const TiersOptions& options,
                                     const CancelToken& cancel) {
  auto cases = LoadTierCases(options.cases_path);
  if (!cases.ok()) return cases.status();
  TiersReport report;
  report.options = options;
  report.model = translator.model();
  report.prompt_version = translator.prompts().version();
  report.cases = *std::move(cases);
  const int total = static_cast<int>(report.cases.size());
  ParallelFor(
      total, options.concurrency,
      [&](int i) {
        TierCase& c = report.cases[i];
        const ltl::Formula reference = *ltl::ParseFormula(c.reference);  // checked on load
        c.scored = TranslateAndScore(translator, options.translation, c.instruction, c.objects,
                                     c.domain, reference, cancel);
      },
      [&](int done) {
        if (options.progress) options.progress(done, total);
      });
  return report;
}

nlohmann::json TiersReport::ToJson() const {
  std::map<int, std::vector<const ScoredCase*>> by_tier;
  std::vector<const ScoredCase*> all;
  for (const auto& c : cases) {
    by_tier[c.tier].push_back(&c.scored);
    all.push_back(&c.scored);
  }
  auto summarize = [](const std::vector<const ScoredCase*>& group) {
    nlohmann::json s = VerdictSummary(group);
    std::vector<double> secs;
    for (const ScoredCase* c : group) secs.push_back(c->wall_ms / 1000.0);
    const MeanStd rt = ComputeMeanStd(secs);
    s["runtime_s"] = {{"mean", rt.mean}, {"std", rt.std}};
    return s;
  };
  nlohmann::json j = {{"evaluation", "tiers"},
                      {"cases_file", options.cases_path},
                      {"model", model},
                      {"prompt_version", prompt_version}};
  j.update(options.translation.ToJson());
  auto& tiers = j["tiers"] = nlohmann::json::array();
  for (const auto& [tier, group] : by_tier) {
    nlohmann::json s = summarize(group);
    s["tier"] = tier;
    tiers.push_back(std::move(s));
  }
  j["total"] = summarize(all);
  auto& arr = j["cases"] = nlohmann::json::array();
  for (const auto& c : cases) {
    nlohmann::json cj = ScoredCaseJson(c.scored);
    cj["line"] = c.line;
    cj["tier"] = c.tier;
    cj["instruction"] = c.instruction;
    cj["reference"] = c.reference;
    arr.push_back(std::move(cj));
  }
  return j;
}

}  // namespace ltlcg::eval
