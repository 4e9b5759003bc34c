// `ltlcg plan`: optimal LTL path planning on a map file (issue 3 section 3).
//
//   ltlcg plan --map MAP.json --formula F --start COL,ROW [--connectivity 8|4]
//              [--safety-margin M] [--json]
//
// --json prints exactly
//   {"status":"OK","cost":..,"cells":[[col,row],..],"waypoints":[[x,y],..],"expanded":..,
//    "automaton_states":..,"timings":{"load_ms":..,"prepare_ms":..,"search_ms":..}}
// or {"status":"INFEASIBLE","diagnosis":"..."}; without it a readable summary. Exit codes:
// 0 for a plan or a diagnosed infeasibility, 2 for bad input (map, formula, start, flags),
// 1 for other failures (automaton limits, cancellation).
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "client/ltlcg/args.h"
#include "client/ltlcg/command_registry.h"
#include "core/ltl/parser.h"
#include "core/map/load.h"
#include "core/plan/task_planner.h"
#include "nlohmann/json.hpp"

namespace ltlcg::cli {
namespace {

constexpr char kUsage[] =
    "ltlcg plan --map MAP.json --formula F --start COL,ROW [--connectivity 8|4] "
    "[--safety-margin M] [--json]";

int Fail(const absl::Status& s) {
  std::cerr << "ltlcg plan: " << s.message() << "\n";
  return s.code() == absl::StatusCode::kInvalidArgument || s.code() == absl::StatusCode::kNotFound
             ? kExitBadInput
             : kExitFailure;
}

int BadInput(const std::string& problem) {
  std::cerr << "ltlcg plan: " << problem << "\nusage: " << kUsage << "\n";
  return kExitBadInput;
}

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int RunPlan(const std::vector<std::string>& argv) {
  auto args =
      Args::Parse(argv, {"map", "formula", "start", "connectivity", "safety-margin"}, {"json"});
  if (!args.ok()) return BadInput(std::string(args.status().message()));
  if (!args->positional().empty()) return BadInput("unexpected argument " + args->positional()[0]);
  const auto map_path = args->Get("map");
  const auto formula_text = args->Get("formula");
  const auto start_text = args->Get("start");
  if (!map_path || !formula_text || !start_text) {
    return BadInput("--map, --formula and --start are required");
  }
  std::vector<std::string> parts = absl::StrSplit(*start_text, ',');
  plan::PlanRequest request;
  if (parts.size() != 2 || !absl::SimpleAtoi(parts[0], &request.start.col) ||
      !absl::SimpleAtoi(parts[1], &request.start.row)) {
    return BadInput("--start must be COL,ROW (two integers), got '" + *start_text + "'");
  }
  const std::string conn = args->GetOr("connectivity", "8");
  if (conn != "8" && conn != "4") return BadInput("--connectivity must be 8 or 4");
  request.connectivity = conn == "8" ? plan::Connectivity::k8 : plan::Connectivity::k4;
  auto margin = args->GetDouble("safety-margin", 0.0);
  if (!margin.ok()) return BadInput(std::string(margin.status().message()));
  auto formula = ltl::ParseFormula(*formula_text);
  if (!formula.ok()) {
    return BadInput(absl::StrCat("cannot parse formula: ", formula.status().message()));
  }
  request.formula = *formula;

  const auto t_load = std::chrono::steady_clock::now();
  auto grid = map::LoadMapFile(*map_path);
  if (!grid.ok()) {
    // The loader's message already names the file.
    std::cerr << "ltlcg plan: " << grid.status().message() << "\n";
    return kExitBadInput;
  }
  const double load_ms = MsSince(t_load);
  auto prepared =
      plan::PrepareMap(std::make_shared<const map::SemanticGrid>(*std::move(grid)), *margin);
  if (!prepared.ok()) return Fail(prepared.status());
  auto result = plan::PlanTask(**prepared, request);
  if (!result.ok()) return Fail(result.status());
  const double prepare_ms = (*prepared)->prepare_ms + result->timings.prepare_ms;

  if (args->Has("json")) {
    nlohmann::ordered_json out;
    if (result->status == plan::PlanStatus::kInfeasible) {
      out["status"] = "INFEASIBLE";
      out["diagnosis"] = result->diagnosis;
    } else {
      out["status"] = "OK";
      out["cost"] = result->cost;
      out["cells"] = nlohmann::ordered_json::array();
      for (const map::Cell& c : result->cells) out["cells"].push_back({c.col, c.row});
      out["waypoints"] = nlohmann::ordered_json::array();
      for (const auto& w : result->waypoints) out["waypoints"].push_back({w[0], w[1]});
      out["expanded"] = result->expanded;
      out["automaton_states"] = result->dfa->num_states;
      out["timings"] = {{"load_ms", load_ms},
                        {"prepare_ms", prepare_ms},
                        {"search_ms", result->timings.search_ms}};
    }
    std::cout << out.dump() << "\n";
    return kExitOk;
  }
  if (result->status == plan::PlanStatus::kInfeasible) {
    std::cout << "INFEASIBLE: " << result->diagnosis << "\n";
    return kExitOk;
  }
  std::cout << "OK: cost " << result->cost << " m, " << result->cells.size() << " cells, "
            << result->waypoints.size() << " waypoints\n";
  std::cout << "waypoints:";
  for (const auto& w : result->waypoints) std::cout << " (" << w[0] << ", " << w[1] << ")";
  std::cout << "\nexpanded " << result->expanded << " nodes, automaton " << result->dfa->num_states
            << " states, " << result->states_per_cell << " states per expanded cell\n";
  std::cout << "timings: load " << load_ms << " ms, prepare " << prepare_ms << " ms, search "
            << result->timings.search_ms << " ms\n";
  return kExitOk;
}

Registration reg("plan",
                 "optimal LTL path on a map: --map MAP.json --formula F --start COL,ROW "
                 "[--connectivity 8|4] [--safety-margin M] [--json]",
                 RunPlan);

}  // namespace
}  // namespace ltlcg::cli
