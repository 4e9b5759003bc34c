// The `ltlcg plan` command-line contract of issue 3 section 3, which other tools and scripts
// rely on: the exact JSON of a plan and of an infeasibility, the readable summary, and exit 2
// with a message (and nothing on stdout) for bad input. Runs the real LTLCG_BIN_DIR/ltlcg on a
// small map written here, and checks each returned path independently: legal moves on free
// cells, no corner cutting, the recomputed cost, the goal reached, and optimality against a
// Dijkstra over the same 80 cells written in this file. Also `ltlcg bench plan`'s exit codes.
#include <cmath>
#include <queue>
#include <string>
#include <vector>

#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/integration/support/server_fixture.h"

namespace ltlcg::server_test {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::StartsWith;
using Json = nlohmann::ordered_json;

// 10 x 8 cells of 0.5 m: a wall at col 4, rows 1-3; a chair at (8,2) (radius 1.5 x resolution,
// the default); a table at (1,7) (radius 0.5 m); an object instance objective_1 at (9,7).
constexpr int kW = 10, kH = 8;
constexpr double kRes = 0.5;
constexpr int kFree = 0, kWall = 1, kChair = 3, kTable = 4;

std::vector<int> Cells() {
  std::vector<int> c(kW * kH, kFree);
  for (int r = 1; r <= 3; ++r) c[r * kW + 4] = kWall;
  c[2 * kW + 8] = kChair;
  c[7 * kW + 1] = kTable;
  return c;
}

std::string MapJson(const std::vector<int>& cells) {
  Json m = {{"resolution", kRes},
            {"origin", {{"x", 0}, {"y", 0}}},
            {"width", kW},
            {"height", kH},
            {"classes",
             {{{"id", kFree}, {"name", "free"}, {"traversable", true}},
              {{"id", kWall}, {"name", "wall"}, {"traversable", false}, {"radius", 0}},
              {{"id", kChair}, {"name", "chair"}, {"traversable", false}},
              {{"id", kTable}, {"name", "table"}, {"traversable", false}, {"radius", 0.5}}}},
            {"cells", cells},
            {"objects",
             {{{"name", "objective_1"}, {"cells", {{{"col", 9}, {"row", 7}}}}, {"radius", 0}}}}};
  return m.dump();
}

bool Free(int col, int row) {
  return col >= 0 && row >= 0 && col < kW && row < kH && Cells()[row * kW + col] == kFree;
}
// Within the chair's default radius (0.75 m) of its cell, centre to centre.
bool NearChair(int col, int row) {
  return std::hypot((col - 8) * kRes, (row - 2) * kRes) <= 1.5 * kRes + 1e-9;
}
// Safe under margin m: every cell whose centre is within m is free (and inside the map).
bool Safe(int col, int row, double m) {
  const int reach = static_cast<int>(std::floor(m / kRes));
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      if (std::hypot(dc * kRes, dr * kRes) <= m + 1e-9 && !Free(col + dc, row + dr)) return false;
    }
  }
  return true;
}

// Cheapest path cost (m) from `start` to a cell near the chair over safe cells: Dijkstra with
// the rules of issue 3 section 2 (8- or 4-connected, no corner cutting).
double OptimalCostToChair(int col, int row, bool eight, double margin) {
  std::vector<double> dist(kW * kH, INFINITY);
  using E = std::pair<double, int>;
  std::priority_queue<E, std::vector<E>, std::greater<E>> open;
  dist[row * kW + col] = 0;
  open.push({0, row * kW + col});
  while (!open.empty()) {
    auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const int c = i % kW, r = i / kW;
    if (NearChair(c, r)) return d;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dc == 0 && dr == 0) || (!eight && dc != 0 && dr != 0)) continue;
        if (!Safe(c + dc, r + dr, margin)) continue;
        if (dc != 0 && dr != 0 && (!Safe(c + dc, r, margin) || !Safe(c, r + dr, margin))) continue;
        const double nd = d + kRes * std::hypot(dc, dr);
        const int j = (r + dr) * kW + c + dc;
        if (nd < dist[j]) {
          dist[j] = nd;
          open.push({nd, j});
        }
      }
    }
  }
  return INFINITY;
}

class PlanCli : public ::testing::Test {
 protected:
  ToolRun Plan(std::vector<std::string> args) {
    args.insert(args.begin(), {Bin("ltlcg"), "plan"});
    return RunTool(args);
  }
  TempDir dir_;  // before map_, which is written into it
  std::string map_ = dir_.File("map.json", MapJson(Cells()));
};

// Checks a returned plan against the map independently of the planner; returns its cells.
std::vector<std::pair<int, int>> CheckPath(const Json& j, int start_col, int start_row, bool eight,
                                           double margin) {
  std::vector<std::pair<int, int>> cells;
  for (const Json& c : j["cells"]) cells.push_back({c[0].get<int>(), c[1].get<int>()});
  EXPECT_FALSE(cells.empty());
  if (cells.empty()) return cells;
  EXPECT_EQ(cells.front(), std::make_pair(start_col, start_row));
  double cost = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto [c, r] = cells[i];
    EXPECT_TRUE(Safe(c, r, margin)) << "cell " << c << "," << r;
    // F chair is accepted on the first cell near the chair, so only the last one is.
    EXPECT_EQ(NearChair(c, r), i + 1 == cells.size()) << "cell " << c << "," << r;
    if (i == 0) continue;
    const int dc = c - cells[i - 1].first, dr = r - cells[i - 1].second;
    EXPECT_TRUE(std::abs(dc) <= 1 && std::abs(dr) <= 1 && (dc != 0 || dr != 0)) << "move " << i;
    if (dc != 0 && dr != 0) {
      EXPECT_TRUE(eight) << "diagonal move " << i << " with 4-connectivity";
      EXPECT_TRUE(Safe(c - dc, r, margin) && Safe(c, r - dr, margin)) << "corner cut at " << i;
    }
    cost += kRes * std::hypot(dc, dr);
  }
  EXPECT_NEAR(j["cost"].get<double>(), cost, 1e-9);
  EXPECT_NEAR(cost, OptimalCostToChair(start_col, start_row, eight, margin), 1e-9);
  // Waypoints run from the start cell's centre to the last cell's.
  const Json& w = j["waypoints"];
  EXPECT_GE(w.size(), 2u);
  EXPECT_DOUBLE_EQ(w.front()[0].get<double>(), (start_col + 0.5) * kRes);
  EXPECT_DOUBLE_EQ(w.front()[1].get<double>(), (start_row + 0.5) * kRes);
  EXPECT_DOUBLE_EQ(w.back()[0].get<double>(), (cells.back().first + 0.5) * kRes);
  EXPECT_DOUBLE_EQ(w.back()[1].get<double>(), (cells.back().second + 0.5) * kRes);
  return cells;
}

std::vector<std::string> Keys(const Json& j) {
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  return keys;
}

TEST_F(PlanCli, JsonPlanHasExactlyTheContractsFieldsAndAnOptimalLegalPath) {
  const ToolRun r = Plan({"--map", map_, "--formula", "F chair", "--start", "0,2", "--json"});
  ASSERT_EQ(r.status.exit_code, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_THAT(Keys(j), ElementsAre("status", "cost", "cells", "waypoints", "expanded",
                                   "automaton_states", "timings"));
  EXPECT_THAT(Keys(j["timings"]), ElementsAre("load_ms", "prepare_ms", "search_ms"));
  EXPECT_EQ(j["status"], "OK");
  EXPECT_GT(j["expanded"].get<std::int64_t>(), 0);
  EXPECT_GE(j["automaton_states"].get<int>(), 2);
  for (const char* t : {"load_ms", "prepare_ms", "search_ms"}) {
    EXPECT_GE(j["timings"][t].get<double>(), 0) << t;
  }
  const auto cells = CheckPath(j, 0, 2, /*eight=*/true, 0);
  // The wall is in the way: the path goes round it, below (row 4) or above (row 0).
  bool round = false;
  for (const auto& [c, r] : cells) round = round || (c == 4 && (r == 0 || r == 4));
  EXPECT_TRUE(round);
}

TEST_F(PlanCli, FourConnectivityMovesOnlyAlongTheAxes) {
  const ToolRun r = Plan(
      {"--map", map_, "--formula", "F chair", "--start", "0,2", "--connectivity", "4", "--json"});
  ASSERT_EQ(r.status.exit_code, 0) << r.err;
  const Json j = Json::parse(r.out);
  ASSERT_EQ(j["status"], "OK");
  const auto cells = CheckPath(j, 0, 2, /*eight=*/false, 0);
  EXPECT_NEAR(j["cost"].get<double>(), kRes * (cells.size() - 1), 1e-9);
  EXPECT_GT(j["cost"].get<double>(), OptimalCostToChair(0, 2, /*eight=*/true, 0));
}

TEST_F(PlanCli, ASafetyMarginKeepsThePathAwayFromObstacles) {
  const ToolRun r = Plan({"--map", map_, "--formula", "F chair", "--start", "1,2",
                          "--safety-margin", "0.5", "--json"});
  ASSERT_EQ(r.status.exit_code, 0) << r.err;
  const Json j = Json::parse(r.out);
  ASSERT_EQ(j["status"], "OK") << r.out;
  CheckPath(j, 1, 2, /*eight=*/true, 0.5);
  EXPECT_GT(j["cost"].get<double>(), OptimalCostToChair(1, 2, /*eight=*/true, 0));
}

TEST_F(PlanCli, ObjectInstancesAndAvoidanceArePropositions) {
  const ToolRun r =
      Plan({"--map", map_, "--formula", "F objective_1 & G !table", "--start", "0,2", "--json"});
  ASSERT_EQ(r.status.exit_code, 0) << r.err;
  const Json j = Json::parse(r.out);
  ASSERT_EQ(j["status"], "OK");
  const Json& last = j["cells"].back();
  EXPECT_EQ(last[0], 9);
  EXPECT_EQ(last[1], 7);
  for (const Json& c : j["cells"]) {
    // Within 0.5 m of the table's cell is labelled table.
    EXPECT_GT(std::hypot((c[0].get<int>() - 1) * kRes, (c[1].get<int>() - 7) * kRes), 0.5 + 1e-9)
        << c.dump();
  }
}

TEST_F(PlanCli, InfeasibleTasksGetExactlyStatusAndADiagnosisAPersonCanActOn) {
  struct Case {
    std::string formula, start, says;
  };
  for (const Case& c : std::vector<Case>{
           {"F sofa", "0,2", "'sofa'"},
           {"F chair & G !chair", "0,2", "unsatisfiable"},
           {"F chair", "4,2", "start cell (4,2) is not safe"},
       }) {
    const ToolRun r = Plan({"--map", map_, "--formula", c.formula, "--start", c.start, "--json"});
    EXPECT_EQ(r.status.exit_code, 0) << c.formula << ": " << r.err;
    const Json j = Json::parse(r.out);
    EXPECT_THAT(Keys(j), ElementsAre("status", "diagnosis")) << c.formula;
    EXPECT_EQ(j["status"], "INFEASIBLE") << c.formula;
    EXPECT_THAT(j["diagnosis"].get<std::string>(), HasSubstr(c.says)) << c.formula;
  }
}

TEST_F(PlanCli, WithoutJsonASummaryIsPrinted) {
  const ToolRun r = Plan({"--map", map_, "--formula", "F chair", "--start", "0,2"});
  ASSERT_EQ(r.status.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("OK: cost "));
  EXPECT_THAT(r.out, HasSubstr("waypoints: (0.25, 1.25)"));
  const ToolRun inf = Plan({"--map", map_, "--formula", "F sofa", "--start", "0,2"});
  EXPECT_EQ(inf.status.exit_code, 0) << inf.err;
  EXPECT_THAT(inf.out, HasSubstr("INFEASIBLE: "));
}

TEST_F(PlanCli, BadInputExitsTwoWithAMessageAndPrintsNothing) {
  std::vector<int> short_cells = Cells();
  short_cells.pop_back();
  const std::string short_map = dir_.File("short.json", MapJson(short_cells));
  std::vector<int> unknown = Cells();
  unknown[0] = 7;
  const std::string unknown_map = dir_.File("unknown.json", MapJson(unknown));
  const std::string garbage = dir_.File("garbage.json", "{\"width\": 3,");
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"--formula", "F chair", "--start", "0,2"}, "required"},
      {{"--map", map_, "--formula", "F chair", "--start", "0"}, "COL,ROW"},
      {{"--map", map_, "--formula", "F chair", "--start", "a,b"}, "COL,ROW"},
      {{"--map", map_, "--formula", "F chair", "--start", "40,2"}, "outside"},
      {{"--map", map_, "--formula", "F chair", "--start", "0,2", "--connectivity", "6"}, "8 or 4"},
      {{"--map", map_, "--formula", "F chair", "--start", "0,2", "--safety-margin", "nan"},
       "safety margin"},
      {{"--map", map_, "--formula", "F chair", "--start", "0,2", "--safety-margin", "-1"},
       "safety margin"},
      {{"--map", map_, "--formula", "F (", "--start", "0,2"}, "cannot parse formula"},
      {{"--map", dir_.path() + "/none.json", "--formula", "F chair", "--start", "0,2"},
       "no such file"},
      {{"--map", short_map, "--formula", "F chair", "--start", "0,2"}, "expected width x height"},
      {{"--map", unknown_map, "--formula", "F chair", "--start", "0,2"}, "unknown class id 7"},
      {{"--map", garbage, "--formula", "F chair", "--start", "0,2"}, "garbage.json"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    args.push_back("--json");
    const ToolRun r = Plan(args);
    const std::string what = absl::StrJoin(c.args, " ");
    EXPECT_EQ(r.status.exit_code, 2) << what;
    EXPECT_THAT(r.err, HasSubstr(c.says)) << what;
    EXPECT_EQ(r.out, "") << what;
  }
}

TEST(BenchPlanCli, ReportsEveryCaseAndRefusesBadFlags) {
  const ToolRun ok = RunTool(
      {Bin("ltlcg"), "bench", "plan", "--sizes", "16", "--no-shared", "--rounds", "1", "--json"},
      std::chrono::minutes(5));
  ASSERT_EQ(ok.status.exit_code, 0) << ok.err;
  const Json rows = Json::parse(ok.out);
  ASSERT_EQ(rows.size(), 6u);
  for (const Json& row : rows) {
    EXPECT_TRUE(row["failures"].empty()) << row["name"];
    EXPECT_THAT(row["name"].get<std::string>(), HasSubstr("gen16/"));
    // Every generated case is feasible or not, and has product Dijkstra, so the flood and cost
    // targets are judged on each; whether they are met depends on the machine's timing.
    EXPECT_TRUE(row["targets"]["within_flood"].is_boolean()) << row["name"];
    EXPECT_EQ(row["targets"]["same_cost_as_dijkstra"], true) << row["name"];
  }
  // The text report: a line per case, then a line per target with its count over the cases.
  const ToolRun text =
      RunTool({Bin("ltlcg"), "bench", "plan", "--sizes", "16", "--no-shared", "--rounds", "1"},
              std::chrono::minutes(5));
  ASSERT_EQ(text.status.exit_code, 0) << text.err;
  const std::vector<std::string> lines = absl::StrSplit(text.out, '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 6u + 4u) << text.out;
  EXPECT_THAT(lines[6],
              MatchesRegex("target prepare \\+ search <= one Dijkstra flood: [0-6] of 6.*"));
  EXPECT_EQ(lines[7], "target the same cost as product Dijkstra: 6 of 6");
  EXPECT_THAT(lines[8], StartsWith("target A* expansions <= 1/5 of product Dijkstra's: "));
  EXPECT_THAT(lines[9], StartsWith("target task prepare + search <= 3x the chained 2D searches: "));
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {"--sizes", "15", "--no-shared"},
           {"--sizes", "16", "--no-shared", "--rounds", "0"},
           {"--sizes", "16", "--bench-dir", "/nonexistent"},
       }) {
    std::vector<std::string> args = {Bin("ltlcg"), "bench", "plan"};
    args.insert(args.end(), bad.begin(), bad.end());
    const ToolRun r = RunTool(args);
    EXPECT_EQ(r.status.exit_code, 2) << absl::StrJoin(bad, " ") << ": " << r.err;
    EXPECT_EQ(r.out, "") << absl::StrJoin(bad, " ");
  }
}

}  // namespace
}  // namespace ltlcg::server_test
