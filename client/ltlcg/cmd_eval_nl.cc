// `ltlcg eval eng2ltl` and `ltlcg eval tiers`: the natural-language evaluations of the paper
// (Table II and Table IV) against any OpenAI-compatible endpoint or ltlcg-mock-llm.
//
//   ltlcg eval eng2ltl --domain drone|cleanup|pick --data ../shared/data/eng2ltl
//       --llm-url URL --model M [--limit N] [--seed S] [--mode ...] [--variant ...]
//       [--samples K] [--json] [--report FILE] [--concurrency C] [--prompt-dir DIR]
//   ltlcg eval tiers --cases FILE.jsonl --llm-url URL --model M [--mode ...] [--variant ...]
//       [--samples K] [--json] [--report FILE] [--concurrency C] [--prompt-dir DIR]
//
// Both print a summary table (or, with --json, the report itself) and write the JSON report
// to --report (default eval-eng2ltl-<domain>.json / eval-tiers.json). A progress bar goes to
// stderr when it is a terminal. Exit 0 when the evaluation ran (whatever the accuracy), 1 when
// it could not run, 2 on bad input.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>

#include "absl/strings/str_format.h"
#include "client/ltlcg/command_registry.h"
#include "client/ltlcg/translator_flags.h"
#include "core/eval/eng2ltl.h"
#include "core/eval/tiers.h"

namespace ltlcg::cli {
namespace {

int Fail(std::string_view cmd, const absl::Status& s) {
  std::cerr << "ltlcg eval " << cmd << ": " << s.message() << "\n";
  return absl::IsInvalidArgument(s) || absl::IsNotFound(s) ? kExitBadInput : kExitFailure;
}

// "[=========>          ]  45/100" on stderr, redrawn in place; nothing unless a terminal.
std::function<void(int, int)> ProgressBar() {
  if (!isatty(fileno(stderr))) return {};
  return [](int done, int total) {
    constexpr int kWidth = 30;
    const int filled = total > 0 ? done * kWidth / total : kWidth;
    std::string bar(filled, '=');
    if (filled < kWidth) bar += '>';
    bar.resize(kWidth, ' ');
    std::cerr << "\r[" << bar << "] " << done << "/" << total << (done == total ? "\n" : "")
              << std::flush;
  };
}

absl::Status WriteReport(const std::string& path, const nlohmann::json& report) {
  std::ofstream out(path, std::ios::trunc);
  out << report.dump(2) << "\n";
  out.close();
  if (!out) return absl::InternalError("cannot write report " + path);
  return absl::OkStatus();
}

std::string Pct(const nlohmann::json& s, const char* key) {
  return absl::StrFormat("%6.2f", s[key].get<double>());
}

int Finish(std::string_view cmd, const Args& args, const nlohmann::json& report,
           const std::string& default_report, const std::function<void()>& print_summary) {
  const std::string path = args.GetOr("report", default_report);
  if (absl::Status s = WriteReport(path, report); !s.ok()) return Fail(cmd, s);
  if (args.Has("json")) {
    std::cout << report.dump(2) << "\n";
  } else {
    print_summary();
    std::cout << "report: " << path << "\n";
  }
  return kExitOk;
}

int RunEng2Ltl(const std::vector<std::string>& argv) {
  auto args = Args::Parse(
      argv, WithTranslatorFlags({"domain", "data", "limit", "seed", "report", "concurrency"}),
      {"json"});
  if (!args.ok()) return Fail("eng2ltl", args.status());
  eval::Eng2LtlOptions opts;
  opts.domain = args->GetOr("domain", "");
  opts.data_dir = args->GetOr("data", "../shared/data/eng2ltl");
  if (opts.domain.empty())
    return Fail("eng2ltl", absl::InvalidArgumentError("--domain is required"));
  auto limit = args->GetInt("limit", 0);
  auto seed = args->GetInt("seed", 1);
  auto conc = args->GetInt("concurrency", 1);
  for (const auto* v : {&limit, &seed, &conc}) {
    if (!v->ok()) return Fail("eng2ltl", v->status());
  }
  if (*limit < 0 || *conc < 1 || *conc > 256) {
    return Fail("eng2ltl", absl::InvalidArgumentError(
                               "--limit must be >= 0 and --concurrency between 1 and 256"));
  }
  opts.limit = *limit;
  opts.seed = static_cast<std::uint64_t>(*seed);
  opts.concurrency = *conc;
  auto flags = TranslatorFromArgs(*args);
  if (!flags.ok()) return Fail("eng2ltl", flags.status());
  opts.translation = {flags->mode, flags->variant, flags->samples};
  opts.progress = ProgressBar();
  auto report = eval::RunEng2Ltl(*flags->translator, opts);
  if (!report.ok()) return Fail("eng2ltl", report.status());
  const nlohmann::json j = report->ToJson();
  return Finish("eng2ltl", *args, j, "eval-eng2ltl-" + opts.domain + ".json", [&] {
    const auto& s = j["summary"];
    std::cout << "eng2ltl " << opts.domain << " (" << j["mode"].get<std::string>() << ", "
              << j["variant"].get<std::string>() << ", model " << j["model"].get<std::string>()
              << ", prompts " << j["prompt_version"].get<std::string>() << ")\n"
              << "  cases              " << s["cases"].get<int>() << "\n"
              << "  accuracy           " << Pct(s, "accuracy_pct") << " %  ("
              << s["correct"].get<int>() << ")\n"
              << "  semantic failure   " << Pct(s, "semantic_failure_pct") << " %  ("
              << s["semantic_failure"].get<int>() << ")\n"
              << "  syntactic failure  " << Pct(s, "syntactic_failure_pct") << " %  ("
              << s["syntactic_failure"].get<int>() << ")\n"
              << "  LLM errors         " << Pct(s, "error_pct") << " %  (" << s["errors"].get<int>()
              << ")\n"
              << absl::StrFormat("  LLM time           %.3f s mean, %.3f s std, %.1f s total\n",
                                 j["llm_time_s"]["mean"].get<double>(),
                                 j["llm_time_s"]["std"].get<double>(),
                                 j["llm_time_s"]["total"].get<double>());
  });
}

int RunTiersCmd(const std::vector<std::string>& argv) {
  auto args = Args::Parse(argv, WithTranslatorFlags({"cases", "report", "concurrency"}), {"json"});
  if (!args.ok()) return Fail("tiers", args.status());
  eval::TiersOptions opts;
  opts.cases_path = args->GetOr("cases", "");
  if (opts.cases_path.empty())
    return Fail("tiers", absl::InvalidArgumentError("--cases is required"));
  auto conc = args->GetInt("concurrency", 1);
  if (!conc.ok()) return Fail("tiers", conc.status());
  if (*conc < 1 || *conc > 256) {
    return Fail("tiers", absl::InvalidArgumentError("--concurrency must be between 1 and 256"));
  }
  opts.concurrency = *conc;
  // Validate the cases before paying for prompts and a backend.
  if (auto cases = eval::LoadTierCases(opts.cases_path); !cases.ok()) {
    return Fail("tiers", cases.status());
  }
  auto flags = TranslatorFromArgs(*args);
  if (!flags.ok()) return Fail("tiers", flags.status());
  opts.translation = {flags->mode, flags->variant, flags->samples};
  opts.progress = ProgressBar();
  auto report = eval::RunTiers(*flags->translator, opts);
  if (!report.ok()) return Fail("tiers", report.status());
  const nlohmann::json j = report->ToJson();
  return Finish("tiers", *args, j, "eval-tiers.json", [&] {
    std::cout << "tiers (" << j["mode"].get<std::string>() << ", "
              << j["variant"].get<std::string>() << ", model " << j["model"].get<std::string>()
              << ")\n"
              << "  tier  cases  success%  semantic%  syntactic%  errors%  runtime_s\n";
    auto row = [&](const std::string& label, const nlohmann::json& s) {
      std::cout << absl::StrFormat("  %-5s %5d   %s    %s     %s   %s  %.2f +- %.2f\n", label,
                                   s["cases"].get<int>(), Pct(s, "accuracy_pct"),
                                   Pct(s, "semantic_failure_pct"), Pct(s, "syntactic_failure_pct"),
                                   Pct(s, "error_pct"), s["runtime_s"]["mean"].get<double>(),
                                   s["runtime_s"]["std"].get<double>());
    };
    for (const auto& t : j["tiers"]) row(std::to_string(t["tier"].get<int>()), t);
    row("total", j["total"]);
  });
}

Registration reg_eng2ltl("eval eng2ltl",
                         "LTL translation accuracy on the Drone/Cleanup/Pick data sets (Table II)",
                         RunEng2Ltl);
Registration reg_tiers("eval tiers",
                       "tiered instruction evaluation: success / semantic / syntactic (Table IV)",
                       RunTiersCmd);

}  // namespace
}  // namespace ltlcg::cli
