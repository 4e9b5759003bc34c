// `ltlcg eval gtb`: GameTraversalBenchmark as the paper ran it (core/eval/gtb.h).
//
//   ltlcg eval gtb --data ../shared/data/gtb/traversal_benchmark.json [--connectivity 4|8]
//       [--translator reference|llm] [--sequencing strict|loose] [--json] [--report FILE]
//
// Prints accuracy (objectives reached at their exact coordinates, in order, over all
// objectives), mean path length and a line per map that is not fully solved, with its
// explanation; --json prints the report itself. The JSON report is written to --report
// (default eval-gtb.json). --sequencing picks the reference formula: strict (default, the
// paper's "then" idiom: later objectives forbidden before earlier ones) or loose (plain
// F(o1 & F(o2 & ...))). Exit 0 when the evaluation ran, 2 on bad input, 1 otherwise.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "client/ltlcg/args.h"
#include "client/ltlcg/command_registry.h"
#include "client/ltlcg/translator_flags.h"
#include "core/eval/gtb.h"

namespace ltlcg::cli {
namespace {

int BadInput(const std::string& problem) {
  std::cerr << "ltlcg eval gtb: " << problem
            << "\nusage: ltlcg eval gtb --data FILE [--connectivity 4|8] "
               "[--translator reference|llm] [--sequencing strict|loose] [--json] "
               "[--report FILE]\n";
  return kExitBadInput;
}

int RunEvalGtb(const std::vector<std::string>& argv) {
  auto args = Args::Parse(
      argv, WithTranslatorFlags({"data", "connectivity", "translator", "sequencing", "report"}),
      {"json"});
  if (!args.ok()) return BadInput(std::string(args.status().message()));
  const auto data = args->Get("data");
  if (!data) return BadInput("--data is required");
  eval::GtbOptions options;
  const std::string conn = args->GetOr("connectivity", "4");
  if (conn != "4" && conn != "8") return BadInput("--connectivity must be 4 or 8");
  options.connectivity = conn == "8" ? plan::Connectivity::k8 : plan::Connectivity::k4;
  const std::string translator_name = args->GetOr("translator", "reference");
  const std::string sequencing_name = args->GetOr("sequencing", "strict");
  if (sequencing_name != "strict" && sequencing_name != "loose") {
    return BadInput("--sequencing must be strict or loose");
  }
  eval::GtbTranslator translator;
  if (translator_name == "reference") {
    translator = eval::ReferenceTranslator(sequencing_name == "strict" ? eval::Sequencing::kStrict
                                                                       : eval::Sequencing::kLoose);
  } else if (translator_name == "llm") {
    if (args->Has("sequencing")) {
      return BadInput(
          "--sequencing applies to --translator reference only: the LLM writes its own "
          "formula");
    }
    // The translation pipeline with the GameTraversalBenchmark prompt examples; the LLM flags
    // are those of `ltlcg translate` (translator_flags.h). A failed translation is that map's
    // failure; the run goes on.
    auto flags = TranslatorFromArgs(*args);
    if (!flags.ok()) return BadInput(std::string(flags.status().message()));
    auto shared = std::make_shared<TranslatorFlags>(*std::move(flags));
    translator = [shared](const std::string& instruction,
                          const std::vector<std::string>& objects) -> absl::StatusOr<ltl::Formula> {
      translate::TranslateRequest req;
      req.instruction = instruction;
      req.objects = objects;
      req.mode = shared->mode;
      req.variant = shared->variant;
      req.samples = shared->samples;
      req.domain = "gtb";
      auto r = shared->translator->Translate(
          req, CancelToken::WithDeadline(CancelToken::Clock::now() + shared->timeout));
      if (!r.ok()) return r.status();
      if (r->status != translate::TranslationStatus::kOk) {
        return absl::FailedPreconditionError(absl::StrCat(
            "translation ", std::string(translate::StatusName(r->status)), ": ", r->message));
      }
      return r->formula;
    };
  } else {
    return BadInput("--translator must be reference or llm");
  }

  std::ifstream in(*data, std::ios::binary);
  if (!in) return BadInput("cannot read " + *data);
  std::stringstream buffer;
  buffer << in.rdbuf();
  auto maps = eval::ParseGtb(buffer.str());
  if (!maps.ok()) return BadInput(std::string(maps.status().message()));
  auto report = eval::RunGtb(*maps, translator, options);
  if (!report.ok()) {
    std::cerr << "ltlcg eval gtb: " << report.status().message() << "\n";
    return kExitFailure;
  }
  nlohmann::ordered_json json = eval::GtbReportToJson(*report);
  json["connectivity"] = conn == "8" ? 8 : 4;
  json["translator"] = translator_name;
  if (translator_name == "reference") json["sequencing"] = sequencing_name;
  const std::string report_path = args->GetOr("report", "eval-gtb.json");
  std::ofstream out(report_path);
  if (!out) {
    std::cerr << "ltlcg eval gtb: cannot write " << report_path << "\n";
    return kExitFailure;
  }
  out << json.dump(2) << "\n";

  if (args->Has("json")) {
    std::cout << json.dump() << "\n";
    return kExitOk;
  }
  std::cout << std::fixed << std::setprecision(2);
  std::cout << "GameTraversalBenchmark, maps " << options.first_map << ".." << options.last_map
            << ", " << conn << "-connected, translator " << translator_name
            << (translator_name == "reference" ? " (" + sequencing_name + ")" : "") << "\n";
  std::cout << "accuracy " << report->accuracy << " % (" << report->reached << " / "
            << report->objectives << " objectives), mean path length " << report->mean_path_length
            << " over " << report->solved_maps << " of " << report->maps.size()
            << " fully solved maps\n";
  for (const eval::GtbMapResult& m : report->maps) {
    if (m.status == "OK") continue;
    std::cout << "  map " << m.index << " " << m.status << " (" << m.reached << "/" << m.objectives
              << "): " << m.explanation;
    for (const std::string& q : m.quirks) std::cout << " [" << q << "]";
    std::cout << "\n";
  }
  std::cout << "report written to " << report_path << "\n";
  return kExitOk;
}

Registration reg("eval gtb",
                 "GameTraversalBenchmark accuracy and mean path length (--data FILE "
                 "[--connectivity 4|8] [--translator reference|llm] [--json] [--report FILE])",
                 RunEvalGtb);

}  // namespace
}  // namespace ltlcg::cli
