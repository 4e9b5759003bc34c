#include "core/eval/eng2ltl.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <numeric>
#include <random>

#include "absl/strings/str_cat.h"
#include "core/ltl/dialects.h"
#include "core/ltl/parser.h"
#include "core/ltl/printer.h"
#include "core/translate/object_ids.h"

namespace ltlcg::eval {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

absl::StatusOr<std::vector<std::pair<std::string, std::string>>> DatasetObjectNames(
    std::string_view domain) {
  // The data sets' README (../shared/data/README.md) says what each letter stands for.
  const absl::string_view d(domain.data(), domain.size());
  if (d == "cleanup") {
    return std::vector<std::pair<std::string, std::string>>{{"B", "blue_room"},
                                                            {"R", "red_room"},
                                                            {"Y", "yellow_room"},
                                                            {"C", "green_room"},
                                                            {"X", "blue_room_with_chair"},
                                                            {"Z", "green_room_with_chair"}};
  }
  if (d == "pick") {
    return std::vector<std::pair<std::string, std::string>>{
        {"S", "scan"},           {"A", "any_cubes"},        {"R", "non_red_cubes"},
        {"B", "non_blue_cubes"}, {"Y", "non_yellow_cubes"}, {"C", "non_green_cubes"}};
  }
  auto props = ltl::DatasetPropositions(domain);
  if (!props.ok()) return props.status();
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& p : *props) out.emplace_back(p, p);
  return out;
}

absl::StatusOr<Eng2LtlReport> RunEng2Ltl(translate::Translator& translator,
                                         const Eng2LtlOptions& options, const CancelToken& cancel) {
  auto dialect = ltl::DatasetDialect(options.domain);
  if (!dialect.ok()) return dialect.status();
  auto names = DatasetObjectNames(options.domain);
  if (!names.ok()) return names.status();
  auto domain = translator.prompts().Domain(options.domain);
  if (!domain.ok()) return domain.status();

  Eng2LtlReport report;
  report.options = options;
  report.model = translator.model();
  report.prompt_version = translator.prompts().version();
  report.objects = (*domain)->objects;
  std::map<std::string, std::string> rename(names->begin(), names->end());
  {
    std::vector<std::string> mapped;
    for (const auto& [letter, name] : *names) mapped.push_back(name);
    auto sorted_objects = report.objects;
    std::sort(mapped.begin(), mapped.end());
    std::sort(sorted_objects.begin(), sorted_objects.end());
    if (mapped != sorted_objects) {
      return absl::FailedPreconditionError(absl::StrCat(
          "prompts examples/", options.domain,
          "/objects.txt must list exactly the data set's propositions as object names"));
    }
  }

  const std::string path = absl::StrCat(options.data_dir, "/", options.domain, "/golden.jsonl");
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", path));
  std::vector<Eng2LtlCase> all;
  std::vector<ltl::Formula> references;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object() || !j.contains("natural") || !j.contains("raw_ltl") ||
        !j["natural"].is_string() || !j["raw_ltl"].is_string()) {
      return absl::InvalidArgumentError(
          absl::StrCat(path, ":", n, ": expected an object with string natural and raw_ltl"));
    }
    Eng2LtlCase c;
    c.line = n;
    c.natural = j["natural"].get<std::string>();
    c.raw_ltl = j["raw_ltl"].get<std::string>();
    auto f = ltl::ParseFormula(c.raw_ltl, *dialect);
    if (!f.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat(path, ":", n, ": raw_ltl does not parse: ", f.status().message()));
    }
    references.push_back(translate::RenamePropositions(*f, rename));
    c.reference = ltl::ToSpot(references.back());
    all.push_back(std::move(c));
  }

  std::vector<std::size_t> pick(all.size());
  std::iota(pick.begin(), pick.end(), 0);
  if (options.limit > 0 && static_cast<std::size_t>(options.limit) < all.size()) {
    std::mt19937_64 rng(options.seed);
    std::shuffle(pick.begin(), pick.end(), rng);
    pick.resize(options.limit);
    std::sort(pick.begin(), pick.end());
  }
  report.cases.reserve(pick.size());
  std::vector<ltl::Formula> chosen_refs;
  for (std::size_t i : pick) {
    report.cases.push_back(all[i]);
    chosen_refs.push_back(references[i]);
  }

  const auto t0 = std::chrono::steady_clock::now();
  const int total = static_cast<int>(report.cases.size());
  ParallelFor(
      total, options.concurrency,
      [&](int i) {
        Eng2LtlCase& c = report.cases[i];
        c.scored = TranslateAndScore(translator, options.translation, c.natural, report.objects,
                                     options.domain, chosen_refs[i], cancel);
      },
      [&](int done) {
        if (options.progress) options.progress(done, total);
      });
  report.wall_s = MsSince(t0) / 1000.0;
  return report;
}

nlohmann::json Eng2LtlReport::ToJson() const {
  std::vector<const ScoredCase*> scored;
  std::vector<double> llm_s;
  for (const auto& c : cases) {
    scored.push_back(&c.scored);
    llm_s.push_back(c.scored.llm_ms / 1000.0);
  }
  const MeanStd llm = ComputeMeanStd(llm_s);
  nlohmann::json j = {
      {"evaluation", "eng2ltl"},
      {"domain", options.domain},
      {"model", model},
      {"prompt_version", prompt_version},
      {"limit", options.limit},
      {"seed", options.seed},
      {"objects", objects},
      {"summary", VerdictSummary(scored)},
      {"llm_time_s", {{"mean", llm.mean}, {"std", llm.std}, {"total", llm.mean * llm_s.size()}}},
      {"wall_s", wall_s},
  };
  j.update(options.translation.ToJson());
  auto& arr = j["cases"] = nlohmann::json::array();
  for (const auto& c : cases) {
    nlohmann::json cj = ScoredCaseJson(c.scored);
    cj["line"] = c.line;
    cj["natural"] = c.natural;
    cj["raw_ltl"] = c.raw_ltl;
    cj["reference"] = c.reference;
    arr.push_back(std::move(cj));
  }
  return j;
}

}  // namespace ltlcg::eval
