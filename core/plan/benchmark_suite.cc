#include "core/plan/benchmark_suite.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "core/ltl/parser.h"
#include "core/map/map_json.h"
#include "core/plan/grid_search.h"

namespace ltlcg::plan {
namespace {

ltl::Formula Ap(int i) { return ltl::Formula::Ap(absl::StrCat("p", i)); }

ltl::Formula Sequence(int from, int count) {
  ltl::Formula f = ltl::Formula::Finally(Ap(from + count - 1));
  for (int i = from + count - 2; i >= from; --i) {
    f = ltl::Formula::Finally(ltl::Formula::And(Ap(i), f));
  }
  return f;
}

// A random traversable cell of the largest 8-connected traversable component (long random
// walls can close off pockets; a start inside one would make every task infeasible).
map::Cell SafeStart(const map::SemanticGrid& g, std::mt19937_64& rng) {
  const std::int32_t w = g.width(), h = g.height();
  const std::vector<std::uint8_t> traversable = g.TraversableMask();
  std::vector<std::int32_t> component(static_cast<std::size_t>(w) * h, -1);
  std::vector<std::int64_t> sizes;
  std::vector<map::Cell> stack;
  for (std::int32_t r = 0; r < h; ++r) {
    for (std::int32_t c = 0; c < w; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * w + c;
      if (component[i] >= 0 || !traversable[i]) continue;
      const auto id = static_cast<std::int32_t>(sizes.size());
      sizes.push_back(0);
      component[i] = id;
      stack.assign(1, {c, r});
      while (!stack.empty()) {
        const map::Cell x = stack.back();
        stack.pop_back();
        ++sizes[id];
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const map::Cell n{x.col + dc, x.row + dr};
            if (!g.InBounds(n) || !traversable[g.Index(n)]) continue;
            std::int32_t& k = component[g.Index(n)];
            if (k < 0) {
              k = id;
              stack.push_back(n);
            }
          }
        }
      }
    }
  }
  if (sizes.empty()) return {0, 0};
  const auto largest =
      static_cast<std::int32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (int tries = 0; tries < 1000000; ++tries) {
    const map::Cell c{static_cast<int>(rng() % w), static_cast<int>(rng() % h)};
    if (component[g.Index(c)] == largest) return c;
  }
  return {0, 0};
}

}  // namespace

absl::StatusOr<std::shared_ptr<const map::SemanticGrid>> GenerateBenchMap(int n, int propositions,
                                                                          std::uint64_t seed) {
  std::mt19937_64 rng(seed * 1000003 + n * 31 + propositions);
  std::vector<map::SemanticClass> classes = {{0, "free", true, 0, map::Reserved::kFree},
                                             {1, "wall", false, 0.0}};
  for (int p = 0; p < propositions; ++p)
    classes.push_back({2 + p, absl::StrCat("p", p), false, 1.0});
  std::vector<std::int32_t> cells(static_cast<std::size_t>(n) * n, 0);
  // Sparse wall segments (about 5 % of the cells), leaving the map open.
  const int segments = std::max(1, n / 4);
  for (int s = 0; s < segments; ++s) {
    const int len = 5 + static_cast<int>(rng() % std::max(6, n / 5));
    int c = static_cast<int>(rng() % n), r = static_cast<int>(rng() % n);
    const bool horizontal = rng() % 2;
    for (int i = 0; i < len && c < n && r < n; ++i) {
      cells[static_cast<std::size_t>(r) * n + c] = 1;
      (horizontal ? c : r) += 1;
    }
  }
  for (int p = 0; p < propositions; ++p) {
    for (int blob = 0; blob < 3; ++blob) {
      const int c0 = 2 + static_cast<int>(rng() % (n - 6)),
                r0 = 2 + static_cast<int>(rng() % (n - 6));
      for (int dr = 0; dr < 3; ++dr) {
        for (int dc = 0; dc < 3; ++dc)
          cells[static_cast<std::size_t>(r0 + dr) * n + c0 + dc] = 2 + p;
      }
    }
  }
  auto grid = map::SemanticGrid::Create(n, n, 0.5, 0, 0, classes, std::move(cells), {});
  if (!grid.ok()) return grid.status();
  return std::make_shared<const map::SemanticGrid>(*std::move(grid));
}

absl::StatusOr<std::vector<BenchCase>> GeneratedCases(int n, std::uint64_t seed) {
  if (n < 16) return absl::InvalidArgumentError("generated maps need n >= 16");
  std::vector<BenchCase> out;
  struct Spec {
    int props;
    std::string label;
    ltl::Formula formula;
  };
  using ltl::Formula;
  const std::vector<Spec> specs = {
      {4, "seq2", Sequence(0, 2)},
      {4, "avoid", Formula::And(Sequence(0, 3), Formula::Globally(Formula::Not(Ap(3))))},
      {4, "until",
       Formula::And(Formula::Until(Formula::Not(Ap(1)), Ap(0)), Formula::Finally(Ap(1)))},
      {4, "disj",
       Formula::And({Formula::Finally(Formula::Or(Ap(0), Ap(1))),
                     Formula::Finally(Formula::Or(Ap(2), Ap(3)))})},
      {16, "seq4", Sequence(0, 4)},
      {64, "seq8", Sequence(0, 8)},
  };
  std::map<int, std::shared_ptr<const map::SemanticGrid>> maps;
  for (const Spec& s : specs) {
    if (!maps.count(s.props)) {
      auto g = GenerateBenchMap(n, s.props, seed);
      if (!g.ok()) return g.status();
      maps[s.props] = *g;
    }
    std::mt19937_64 rng(seed + n);
    BenchCase c;
    c.name = absl::StrCat("gen", n, "/P", s.props, "/", s.label);
    c.grid = maps[s.props];
    c.formula = s.formula;
    c.start = SafeStart(*c.grid, rng);
    out.push_back(std::move(c));
  }
  return out;
}

absl::StatusOr<std::vector<BenchCase>> SharedBenchCases(const std::string& bench_dir) {
  struct Spec {
    std::string file, formula;
    map::Cell start;
  };
  const std::vector<Spec> specs = {
      {"office.json", "F(a & F(b & F c))", {209, 61}},
      {"office.json", "F(a & F b) & G !c", {209, 61}},
      {"big.json", "F(a & F(b & F(c & F d))) & G !e", {492, 346}},
      {"big_dense.json", "F(a & F(b & F(c & F d))) & G !e", {288, 258}},
      {"huge.json", "F(a & F(b & F(c & F d))) & G !e", {355, 692}},
  };
  std::map<std::string, std::shared_ptr<const map::SemanticGrid>> grids;
  std::vector<BenchCase> out;
  for (const Spec& s : specs) {
    if (!grids.count(s.file)) {
      std::ifstream in(bench_dir + "/" + s.file, std::ios::binary);
      if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", bench_dir, "/", s.file));
      std::stringstream buf;
      buf << in.rdbuf();
      auto g = map::ParseMapJson(buf.str());
      if (!g.ok()) return g.status();
      grids[s.file] = std::make_shared<const map::SemanticGrid>(*std::move(g));
    }
    auto f = ltl::ParseFormula(s.formula);
    if (!f.ok()) return f.status();
    BenchCase c;
    c.name = absl::StrCat(s.file.substr(0, s.file.find('.')), "/", s.formula);
    c.grid = grids[s.file];
    c.formula = *f;
    c.start = s.start;
    out.push_back(std::move(c));
  }
  return out;
}

namespace {

// The row's status words, as `ltlcg plan --json` prints them.
const char* StatusName(PlanStatus status) {
  return status == PlanStatus::kOk ? "OK" : "INFEASIBLE";
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

absl::StatusOr<BenchRow> RunBenchCase(const BenchCase& c, const BenchOptions& options) {
  BenchRow row;
  row.name = c.name;
  row.cells = c.grid->num_cells();
  row.propositions = static_cast<std::int32_t>(c.grid->Propositions().size());
  row.formula = c.formula.ToString();
  row.rounds = std::max(1, options.rounds);
  std::vector<double> map_ms, task_ms, search_ms, dijkstra_ms, chained_ms, chained_from_goals_ms,
      flood_ms;
  for (int round = 0; round < row.rounds; ++round) {
    // Every round redoes all of it in the same order, so each variant is measured as often,
    // cold in round 0 and then with the allocator's pages already mapped.
    auto prepared = PrepareMap(c.grid, 0.0);
    if (!prepared.ok()) return prepared.status();
    map_ms.push_back((*prepared)->prepare_ms);
    PlanRequest req;
    req.formula = c.formula;
    req.start = c.start;
    req.connectivity = c.connectivity;
    auto astar = PlanTask(**prepared, req);
    if (!astar.ok()) return astar.status();
    task_ms.push_back(astar->timings.prepare_ms);
    // An infeasible task's answer includes its diagnosis.
    search_ms.push_back(astar->timings.search_ms + astar->timings.diagnose_ms);
    if (round == 0) {
      row.status = StatusName(astar->status);
      row.automaton_states = astar->dfa->num_states;
      row.expanded = astar->expanded;
      row.heuristic_expanded = astar->heuristic_expanded;
      row.heuristic_at_start = astar->heuristic_at_start;
      row.cost = astar->cost;
      row.first_total_ms = map_ms.back() + task_ms.back() + search_ms.back();
    } else if (astar->expanded != row.expanded || astar->cost != row.cost) {
      return absl::InternalError(absl::StrCat(c.name, ": product A* is not deterministic"));
    }

    if (row.cells * row.automaton_states <= options.max_dijkstra_nodes) {
      req.algorithm = PlanRequest::Algorithm::kProductDijkstra;
      auto dijkstra = PlanTask(**prepared, req);
      if (!dijkstra.ok()) return dijkstra.status();
      row.dijkstra_run = true;
      row.dijkstra_status = StatusName(dijkstra->status);
      dijkstra_ms.push_back(dijkstra->timings.prepare_ms + dijkstra->timings.search_ms);
      row.dijkstra_cost = dijkstra->cost;
      row.dijkstra_expanded = dijkstra->expanded;
    }

    const GridGraph& graph = *(*prepared)->graph;
    if (astar->status == PlanStatus::kOk) {
      ProductPath path;
      for (const map::Cell& cell : astar->cells) path.cells.push_back(graph.Pad(cell));
      path.states = astar->states;
      const std::vector<PaddedIndex> targets = VisitTargets(path);
      auto chained = ChainedLowerBound(graph, c.connectivity, graph.Pad(c.start), targets);
      if (!chained.ok()) return chained.status();
      row.chained_run = true;
      chained_ms.push_back(chained->ms);
      row.chained_cost = c.grid->resolution() * chained->cost_cells;
      row.chained_expanded = chained->expanded;
      auto from_goals = ChainedLowerBound(graph, c.connectivity, graph.Pad(c.start), targets,
                                          ChainDirection::kFromGoal);
      if (!from_goals.ok()) return from_goals.status();
      chained_from_goals_ms.push_back(from_goals->ms);
      row.chained_from_goals_expanded = from_goals->expanded;
      row.chained_from_goals_cost = c.grid->resolution() * from_goals->cost_cells;
    }
    auto flood = DijkstraFlood(graph, Connectivity::k8, graph.Pad(c.start));
    if (!flood.ok()) return flood.status();
    flood_ms.push_back(flood->ms);
    row.flood_settled = flood->settled;
    if (round == 0) row.first_flood_ms = flood->ms;
  }
  row.map_prepare_ms = Median(map_ms);
  row.task_prepare_ms = Median(task_ms);
  row.search_ms = Median(search_ms);
  row.dijkstra_ms = Median(dijkstra_ms);
  row.chained_ms = Median(chained_ms);
  row.chained_from_goals_ms = Median(chained_from_goals_ms);
  row.flood_ms = Median(flood_ms);
  return row;
}

bool SameBenchCost(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

bool DijkstraAgrees(const BenchRow& r) {
  return r.dijkstra_run && r.dijkstra_status == r.status && SameBenchCost(r.dijkstra_cost, r.cost);
}

std::vector<std::string> BenchRowFailures(const BenchRow& r) {
  std::vector<std::string> failures;
  if (r.dijkstra_run && !DijkstraAgrees(r)) {
    if (r.dijkstra_status != r.status) {
      failures.push_back(absl::StrCat("product A* says ", r.status, ", product Dijkstra says ",
                                      r.dijkstra_status));
    } else {
      failures.push_back(absl::StrCat("product A* cost ", r.cost,
                                      " differs from product Dijkstra's ", r.dijkstra_cost));
    }
  }
  if (r.chained_run) {
    if (r.chained_cost > r.cost && !SameBenchCost(r.chained_cost, r.cost)) {
      failures.push_back(absl::StrCat("the chained 2D searches cost ", r.chained_cost,
                                      ", more than the A* path's ", r.cost,
                                      " that they are a lower bound of"));
    }
    if (!SameBenchCost(r.chained_from_goals_cost, r.chained_cost)) {
      failures.push_back(absl::StrCat("the chained 2D searches cost ", r.chained_cost,
                                      " from the robot's side and ", r.chained_from_goals_cost,
                                      " from the goals' side"));
    }
  }
  if (r.status == "OK" && r.heuristic_at_start > r.cost &&
      !SameBenchCost(r.heuristic_at_start, r.cost)) {
    failures.push_back(absl::StrCat("h at the start ", r.heuristic_at_start,
                                    " exceeds the optimal cost ", r.cost));
  }
  return failures;
}

namespace {

// Each target once: its JSON key, how the summary states it, its verdict, and the ratio a
// miss is printed with.
struct Target {
  const char* json_key;
  const char* statement;
  std::optional<bool> (*verdict)(const BenchTargetVerdicts&);
  double (BenchRow::*ratio)() const;  // null: no ratio to print
};
constexpr Target kTargets[] = {
    {"within_flood", "prepare + search <= one Dijkstra flood",
     [](const BenchTargetVerdicts& v) { return std::optional<bool>(v.within_flood); },
     &BenchRow::total_over_flood},
    {"same_cost_as_dijkstra", "the same cost as product Dijkstra",
     [](const BenchTargetVerdicts& v) { return v.same_cost_as_dijkstra; }, nullptr},
    {"expanded_within_fifth_of_dijkstra", "A* expansions <= 1/5 of product Dijkstra's",
     [](const BenchTargetVerdicts& v) { return v.expanded_within_fifth_of_dijkstra; },
     &BenchRow::expanded_over_dijkstra},
    {"plan_within_3x_chained", "task prepare + search <= 3x the chained 2D searches",
     [](const BenchTargetVerdicts& v) { return v.plan_within_3x_chained; },
     &BenchRow::plan_over_chained},
};

}  // namespace

BenchTargetVerdicts JudgeBenchTargets(const BenchRow& r) {
  BenchTargetVerdicts v;
  v.within_flood = r.total_ms() <= r.flood_ms;
  if (r.dijkstra_run) v.same_cost_as_dijkstra = DijkstraAgrees(r);
  if (r.dijkstra_run && r.status == "OK" && r.dijkstra_status == "OK") {
    v.expanded_within_fifth_of_dijkstra = 5 * r.expanded <= r.dijkstra_expanded;
  }
  if (r.chained_run && r.chained_ms > 0) v.plan_within_3x_chained = r.plan_ms() <= 3 * r.chained_ms;
  return v;
}

std::vector<std::string> BenchTargetSummary(const std::vector<BenchRow>& rows) {
  std::vector<BenchTargetVerdicts> verdicts;
  for (const BenchRow& r : rows) verdicts.push_back(JudgeBenchTargets(r));
  std::vector<std::string> lines;
  for (const Target& t : kTargets) {
    int judged = 0, met = 0;
    std::vector<std::string> misses;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::optional<bool> verdict = t.verdict(verdicts[i]);
      if (!verdict.has_value()) continue;
      ++judged;
      if (*verdict) {
        ++met;
      } else {
        misses.push_back(t.ratio != nullptr
                             ? absl::StrFormat("%s %.2f", rows[i].name, (rows[i].*t.ratio)())
                             : rows[i].name);
      }
    }
    std::string line = absl::StrCat("target ", t.statement, ": ", met, " of ", judged);
    if (!misses.empty()) absl::StrAppend(&line, " (misses: ", absl::StrJoin(misses, ", "), ")");
    lines.push_back(std::move(line));
  }
  return lines;
}

nlohmann::ordered_json BenchRowToJson(const BenchRow& r) {
  nlohmann::ordered_json j;
  j["name"] = r.name;
  j["cells"] = r.cells;
  j["propositions"] = r.propositions;
  j["formula"] = r.formula;
  j["status"] = r.status;
  j["automaton_states"] = r.automaton_states;
  j["astar"] = {{"map_prepare_ms", r.map_prepare_ms},
                {"task_prepare_ms", r.task_prepare_ms},
                {"search_ms", r.search_ms},
                {"total_ms", r.total_ms()},
                {"expanded", r.expanded},
                {"heuristic_expanded", r.heuristic_expanded},
                {"heuristic_at_start", r.heuristic_at_start},
                {"cost", r.cost}};
  if (r.dijkstra_run) {
    j["product_dijkstra"] = {{"ms", r.dijkstra_ms},
                             {"expanded", r.dijkstra_expanded},
                             {"cost", r.dijkstra_cost},
                             {"status", r.dijkstra_status},
                             {"same_cost", SameBenchCost(r.dijkstra_cost, r.cost)}};
  }
  if (r.chained_run) {
    j["chained_2d"] = {
        {"ms", r.chained_ms}, {"expanded", r.chained_expanded}, {"cost", r.chained_cost}};
    j["chained_2d_from_goals"] = {{"ms", r.chained_from_goals_ms},
                                  {"expanded", r.chained_from_goals_expanded},
                                  {"cost", r.chained_from_goals_cost}};
  }
  j["flood"] = {{"ms", r.flood_ms}, {"settled", r.flood_settled}};
  j["total_over_flood"] = r.total_over_flood();
  j["start_h_over_cost"] = r.start_h_over_cost();
  j["rounds"] = r.rounds;
  j["first_round"] = {{"astar_total_ms", r.first_total_ms},
                      {"flood_ms", r.first_flood_ms},
                      {"total_over_flood", r.first_total_over_flood()}};
  if (r.dijkstra_run && r.dijkstra_expanded > 0) {
    j["expanded_over_dijkstra"] = r.expanded_over_dijkstra();
    j["expanded_with_heuristic_over_dijkstra"] =
        static_cast<double>(r.expanded + r.heuristic_expanded) / r.dijkstra_expanded;
  }
  j["failures"] = BenchRowFailures(r);
  if (r.chained_run && r.chained_ms > 0) {
    j["search_over_chained"] = r.search_over_chained();
    j["plan_over_chained"] = r.plan_over_chained();
  }
  if (r.chained_run && r.chained_from_goals_ms > 0) {
    j["plan_over_chained_from_goals"] = r.plan_ms() / r.chained_from_goals_ms;
  }
  const BenchTargetVerdicts v = JudgeBenchTargets(r);
  nlohmann::ordered_json& targets = j["targets"] = nlohmann::ordered_json::object();
  for (const Target& t : kTargets) {
    if (const std::optional<bool> verdict = t.verdict(v)) targets[t.json_key] = *verdict;
  }
  return j;
}

}  // namespace ltlcg::plan
