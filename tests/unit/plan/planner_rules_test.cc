// One test per planning rule of issue 3 section 2, through the PlanTask facade.
#include <cmath>

#include "core/ltl/parser.h"
#include "core/plan/grid_search.h"
#include "core/plan/path_check.h"
#include "core/plan/task_planner.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/unit/plan/plan_test_util.h"

namespace ltlcg::plan {
namespace {

using ::testing::ElementsAre;
using testing::Prepare;

ltl::Formula F(const std::string& text) {
  auto f = ltl::ParseFormula(text);
  EXPECT_TRUE(f.ok()) << f.status();
  return *f;
}

PlanResult Plan(const PreparedMap& map, const std::string& formula, map::Cell start,
                Connectivity conn = Connectivity::k8) {
  PlanRequest req;
  req.formula = F(formula);
  req.start = start;
  req.connectivity = conn;
  auto r = PlanTask(map, req);
  EXPECT_TRUE(r.ok()) << r.status();
  return r.ok() ? *r : PlanResult{};
}

void ExpectValid(const PreparedMap& map, const std::string& formula, const PlanResult& r,
                 Connectivity conn = Connectivity::k8) {
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.diagnosis;
  const auto letters = map.labels.LetterNames();
  PathCheckInput in{map.grid->width(),
                    map.grid->height(),
                    map.grid->resolution(),
                    map.safe,
                    map.labels.cell_label,
                    &letters,
                    conn};
  EXPECT_TRUE(CheckPlan(in, F(formula), r.cells, r.cost).ok())
      << CheckPlan(in, F(formula), r.cells, r.cost);
}

TEST(PlannerRules, NoCornerCutting) {
  auto blocked = Prepare({".#", ".a"});
  PlanResult r = Plan(*blocked, "F a", {0, 0});
  ExpectValid(*blocked, "F a", r);
  EXPECT_DOUBLE_EQ(r.cost, 2.0);
  EXPECT_THAT(r.cells, ElementsAre(map::Cell{0, 0}, map::Cell{0, 1}, map::Cell{1, 1}));
  auto open = Prepare({"..", ".a"});
  EXPECT_DOUBLE_EQ(Plan(*open, "F a", {0, 0}).cost, std::sqrt(2.0));
}

TEST(PlannerRules, FourVersusEightConnectivityAndResolution) {
  auto m = Prepare({".....", ".....", ".....", ".....", "....a"}, 0.5);
  PlanResult r8 = Plan(*m, "F a", {0, 0}, Connectivity::k8);
  ExpectValid(*m, "F a", r8, Connectivity::k8);
  EXPECT_NEAR(r8.cost, 0.5 * 4 * std::sqrt(2.0), 1e-12);
  PlanResult r4 = Plan(*m, "F a", {0, 0}, Connectivity::k4);
  ExpectValid(*m, "F a", r4, Connectivity::k4);
  EXPECT_DOUBLE_EQ(r4.cost, 0.5 * 8);
  // Waypoints: world centres; an 8-connected straight diagonal is one segment.
  ASSERT_EQ(r8.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(r8.waypoints[0][0], 0.25);
  EXPECT_DOUBLE_EQ(r8.waypoints[1][1], 2.25);
}

TEST(PlannerRules, StartCellLabelIsRead) {
  auto m = Prepare({"a..b"});
  PlanResult r = Plan(*m, "F a", {0, 0});
  ExpectValid(*m, "F a", r);
  EXPECT_EQ(r.cost, 0.0);
  EXPECT_EQ(r.cells.size(), 1u);
  // X a on the one-letter word a: the robot stays, so the next letter is a again.
  EXPECT_EQ(Plan(*m, "X a", {0, 0}).cost, 0.0);
  // !a U b is violated by the start cell itself.
  EXPECT_EQ(Plan(*m, "!a U b", {0, 0}).status, PlanStatus::kInfeasible);
  PlanResult from_free = Plan(*m, "!a U b", {1, 0});
  ExpectValid(*m, "!a U b", from_free);
  EXPECT_DOUBLE_EQ(from_free.cost, 2.0);
}

TEST(PlannerRules, StartStateContinuesAPartlyDoneTask) {
  auto m = Prepare({"a...b"});
  PlanResult full = Plan(*m, "F(a & F b)", {2, 0});
  ExpectValid(*m, "F(a & F b)", full);
  EXPECT_DOUBLE_EQ(full.cost, 6.0);  // back to a, then to b
  // The state after reading a (the first cell of the path that is a): a is done.
  automaton::StateId after_a = -1;
  for (std::size_t i = 0; i < full.cells.size(); ++i) {
    if (full.cells[i] == map::Cell{0, 0}) after_a = full.states[i];
  }
  ASSERT_GE(after_a, 0);
  PlanRequest req;
  req.formula = F("F(a & F b)");
  req.start = {2, 0};
  req.start_state = after_a;
  auto r = PlanTask(*m, req);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->status, PlanStatus::kOk);
  EXPECT_DOUBLE_EQ(r->cost, 2.0);  // only b is left
  EXPECT_EQ(r->states.front(), after_a);
  req.start_state = r->dfa->num_states;
  EXPECT_EQ(PlanTask(*m, req).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(PlannerRules, SinkStatesAreNeverEntered) {
  // The short way to b crosses a; G !a forces the detour through the lower row.
  auto m = Prepare({"..a..b", ".####.", "......"});
  PlanResult r = Plan(*m, "F b & G !a", {0, 0});
  ExpectValid(*m, "F b & G !a", r);
  for (automaton::StateId q : r.states) EXPECT_FALSE(r.dfa->IsSink(q));
  for (const map::Cell& c : r.cells) EXPECT_NE(c, (map::Cell{2, 0}));
  EXPECT_DOUBLE_EQ(r.cost, 9.0);
  EXPECT_DOUBLE_EQ(Plan(*m, "F b", {0, 0}).cost, 5.0);
}

TEST(PlannerRules, OptimalNotMerelyValid) {
  // Two a's: the nearer one is the worse choice because b is on the other side.
  auto m = Prepare({"...a.s..a.b"});
  PlanResult r = Plan(*m, "F(a & F b)", {5, 0});
  ExpectValid(*m, "F(a & F b)", r);
  EXPECT_DOUBLE_EQ(r.cost, 3.0 + 2.0);
  PlanRequest req;
  req.formula = F("F(a & F b)");
  req.start = {5, 0};
  req.algorithm = PlanRequest::Algorithm::kProductDijkstra;
  auto d = PlanTask(*m, req);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->cost, r.cost);
  EXPECT_GE(d->expanded, r.expanded);
}

// Every cell of the parallelogram between two cells lies on an optimal 8-connected path, with
// the same exact f. Ties broken by rounding noise in f expanded much of it (the product search
// 23,705 nodes here); with rounded keys (search_key.h) the searches walk along one path.
TEST(PlannerRules, OnAnOpenMapTheSearchesFollowOneOptimalPath) {
  std::vector<std::string> rows(200, std::string(200, '.'));
  rows[60][190] = 'a';
  rows[190][10] = 'b';
  auto m = Prepare(rows);
  PlanResult r = Plan(*m, "F(a & F b)", {5, 5});
  ExpectValid(*m, "F(a & F b)", r);
  const auto path_cells = static_cast<std::int64_t>(r.cells.size());
  EXPECT_EQ(path_cells, 185 + 180 + 1);
  EXPECT_LE(r.expanded, 2 * path_cells);

  const GridGraph& graph = *m->graph;
  auto chained = ChainedLowerBound(graph, Connectivity::k8, graph.Pad({5, 5}),
                                   {graph.Pad({190, 60}), graph.Pad({10, 190})});
  ASSERT_TRUE(chained.ok()) << chained.status();
  EXPECT_NEAR(chained->cost_cells, r.cost, 1e-9);
  EXPECT_LE(chained->expanded, 2 * path_cells);
  auto from_goals =
      ChainedLowerBound(graph, Connectivity::k8, graph.Pad({5, 5}),
                        {graph.Pad({190, 60}), graph.Pad({10, 190})}, ChainDirection::kFromGoal);
  ASSERT_TRUE(from_goals.ok()) << from_goals.status();
  EXPECT_EQ(from_goals->cost_cells, chained->cost_cells);
  EXPECT_EQ(from_goals->segments, 2);
  EXPECT_LE(from_goals->expanded, 2 * path_cells);
}

// A wall across the way two cells in front of the goal, the map's edge 17 cells behind it: the
// search from the start floods the wide area in front of the wall, where every cell looks
// nearer the goal than the way round; the one from the goal floods only the strip between the
// wall and the edge. Same cost either way; the expansions are what differ.
TEST(PlannerRules, ChainedSearchesFromEitherEndCostTheSameButNotTheSameWork) {
  std::vector<std::string> rows(120, std::string(120, '.'));
  for (int r = 20; r < 100; ++r) rows[r][100] = '#';  // a wall two cells in front of the goal
  const auto m = Prepare(rows);
  const GridGraph& graph = *m->graph;
  const PaddedIndex start = graph.Pad({5, 60}), goal = graph.Pad({102, 60});
  auto forward = ChainedLowerBound(graph, Connectivity::k8, start, {goal});
  auto backward =
      ChainedLowerBound(graph, Connectivity::k8, start, {goal}, ChainDirection::kFromGoal);
  ASSERT_TRUE(forward.ok()) << forward.status();
  ASSERT_TRUE(backward.ok()) << backward.status();
  EXPECT_EQ(forward->cost_cells, backward->cost_cells);
  EXPECT_GT(forward->cost_cells, 97);  // round the wall, not through it
  // 9,897 against 1,292 expansions when this was written.
  EXPECT_GT(forward->expanded, 4 * backward->expanded);
}

TEST(PlannerRules, BadInputIsAnError) {
  auto m = Prepare({"..a"});
  PlanRequest req;
  req.formula = F("F a");
  req.start = {3, 0};
  EXPECT_EQ(PlanTask(*m, req).status().code(), absl::StatusCode::kInvalidArgument);
  req.start = {0, -1};
  EXPECT_EQ(PlanTask(*m, req).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_FALSE(PrepareMap(nullptr, 0).ok());
  EXPECT_FALSE(PrepareMap(testing::AsciiGrid({".."}), -1).ok());
}

TEST(PlannerRules, CancelledSearchReportsCancellation) {
  auto m = Prepare(std::vector<std::string>(60, std::string(60, '.')));
  CancelToken token;
  token.Cancel();
  PlanRequest req;
  req.formula = F("F a");
  req.start = {0, 0};
  auto r = PlanTask(*m, req, token);
  // Either the automaton or the search notices; never a result.
  EXPECT_FALSE(r.ok());
}

}  // namespace
}  // namespace ltlcg::plan
