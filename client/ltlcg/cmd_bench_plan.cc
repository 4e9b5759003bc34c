// `ltlcg bench plan`: the planning benchmark report of issue 3 section 4
// (core/plan/benchmark_suite.h).
//
//   ltlcg bench plan [--sizes 100,500,1000,2000] [--bench-dir ../shared/bench] [--no-shared]
//                    [--rounds 3] [--json]
//
// One line per case: product A* total (map prepare + task prepare + search), expansions (and
// those of the heuristic's lazy reverse searches, part of search time), the heuristic at the
// start over the optimal cost (how much of the task the bound foresaw),
// product Dijkstra (time, expansions, same cost?), the chained 2D bound (time, cost; and its
// segments searched from their ends, the direction of the heuristic's searches), the
// plain 8-connected Dijkstra flood, and the ratios the targets are stated in: total / flood
// (target <= 1 on the bench maps), A* / Dijkstra expansions (target <= 0.2 on open maps) and
// A* search / chained 2D time (target <= 3; also with the task preparation added).
// Each case runs --rounds times (every variant once per round); times are medians, and the
// first (cold) round's total / flood is printed too. The text report ends with how many cases
// meet each target and which miss it (plan::BenchTargetSummary). --json prints one JSON array
// instead, each row with its target verdicts (`targets`). A missed target does not change the
// exit code: targets are goals, the cross-checks below are correctness.
// Exit 1 when any case fails its cross-checks (plan::BenchRowFailures: A* and product Dijkstra
// disagree, the chained lower bound exceeds the A* cost or differs between its two directions,
// h at the start exceeds the cost), after the whole report, with each failure on stderr. An
// infeasible case has no path, so no chain to run.
#include <iomanip>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "client/ltlcg/args.h"
#include "client/ltlcg/command_registry.h"
#include "core/plan/benchmark_suite.h"

namespace ltlcg::cli {
namespace {

int BadInput(const std::string& problem) {
  std::cerr << "ltlcg bench plan: " << problem
            << "\nusage: ltlcg bench plan [--sizes 100,500,1000,2000] [--bench-dir DIR] "
               "[--no-shared] [--rounds N] [--json]\n";
  return kExitBadInput;
}

void PrintRow(const plan::BenchRow& r) {
  std::cout << std::fixed << std::setprecision(1);
  std::cout << std::left << std::setw(44) << r.name << std::right << " " << r.status
            << " Q=" << r.automaton_states << "  A* " << r.total_ms() << " ms (map "
            << r.map_prepare_ms << " + task " << r.task_prepare_ms << " + search " << r.search_ms
            << "), " << r.expanded << " exp + " << r.heuristic_expanded << " h-exp";
  if (r.cost > 0) {
    std::cout << std::setprecision(2) << ", h(start)/cost " << r.start_h_over_cost()
              << std::setprecision(1);
  }
  if (r.dijkstra_run) {
    std::cout << " | Dijkstra " << r.dijkstra_ms << " ms, " << r.dijkstra_expanded << " exp, "
              << (plan::DijkstraAgrees(r) ? "same cost" : "COST DIFFERS");
  } else {
    std::cout << " | Dijkstra skipped";
  }
  if (r.chained_run) {
    std::cout << " | chained2D " << r.chained_ms << " ms (from the goals "
              << r.chained_from_goals_ms << " ms)";
  } else {
    std::cout << " | chained2D not run (no path)";
  }
  std::cout << " | flood " << r.flood_ms << " ms";
  std::cout << std::setprecision(2) << " || total/flood " << r.total_over_flood()
            << " (first round " << r.first_total_over_flood() << ")";
  if (r.dijkstra_run && r.dijkstra_expanded > 0) {
    std::cout << ", exp A*/Dij " << r.expanded_over_dijkstra();
  }
  if (r.chained_run && r.chained_ms > 0) {
    std::cout << ", search/chained " << r.search_over_chained() << ", (task+search)/chained "
              << r.plan_over_chained();
  }
  std::cout << "\n" << std::flush;
}

int RunBenchPlan(const std::vector<std::string>& argv) {
  auto args = Args::Parse(argv, {"sizes", "bench-dir", "rounds"}, {"json", "no-shared"});
  if (!args.ok()) return BadInput(std::string(args.status().message()));
  std::vector<int> sizes;
  for (absl::string_view s : absl::StrSplit(args->GetOr("sizes", "100,500,1000,2000"), ',')) {
    int n = 0;
    if (!absl::SimpleAtoi(s, &n) || n < 16 || n > 4000) {
      return BadInput("--sizes must be integers in [16, 4000]");
    }
    sizes.push_back(n);
  }
  plan::BenchOptions options;
  if (!absl::SimpleAtoi(args->GetOr("rounds", "3"), &options.rounds) || options.rounds < 1 ||
      options.rounds > 20) {
    return BadInput("--rounds must be an integer in [1, 20]");
  }
  std::vector<plan::BenchCase> cases;
  if (!args->Has("no-shared")) {
    auto shared = plan::SharedBenchCases(args->GetOr("bench-dir", "../shared/bench"));
    if (!shared.ok()) {
      std::cerr << "ltlcg bench plan: " << shared.status().message()
                << " (use --bench-dir or --no-shared)\n";
      return kExitBadInput;
    }
    cases = *std::move(shared);
  }
  for (int n : sizes) {
    auto gen = plan::GeneratedCases(n);
    if (!gen.ok()) return BadInput(std::string(gen.status().message()));
    for (auto& c : *gen) cases.push_back(std::move(c));
  }
  const bool json = args->Has("json");
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  int failed = 0;
  std::vector<plan::BenchRow> rows;
  for (const plan::BenchCase& c : cases) {
    auto row = plan::RunBenchCase(c, options);
    if (!row.ok()) {
      std::cerr << "ltlcg bench plan: " << c.name << ": " << row.status().message() << "\n";
      return kExitFailure;
    }
    if (json) {
      out.push_back(plan::BenchRowToJson(*row));
    } else {
      PrintRow(*row);
    }
    // The whole report is still printed: the failing row's figures help find the cause.
    const std::vector<std::string> failures = plan::BenchRowFailures(*row);
    for (const std::string& f : failures) {
      std::cerr << "ltlcg bench plan: " << c.name << ": " << f << "\n";
    }
    failed += failures.empty() ? 0 : 1;
    rows.push_back(*std::move(row));
  }
  if (json) {
    std::cout << out.dump(2) << "\n";
  } else {
    for (const std::string& line : plan::BenchTargetSummary(rows)) std::cout << line << "\n";
  }
  if (failed > 0) {
    std::cerr << "ltlcg bench plan: " << failed << " of " << cases.size()
              << " cases failed their cross-checks\n";
    return kExitFailure;
  }
  return kExitOk;
}

Registration reg("bench plan",
                 "planning benchmark: product A* vs product Dijkstra, chained 2D and a plain "
                 "Dijkstra flood ([--sizes 100,500,1000,2000] [--rounds 3] [--json])",
                 RunBenchPlan);

}  // namespace
}  // namespace ltlcg::cli
