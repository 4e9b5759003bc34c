// The planning benchmark's own rules (core/plan/benchmark_suite.h): generated cases are
// reproducible, every variant runs on the same map, and a row whose answers disagree is
// reported as failed rather than timed.
#include "core/plan/benchmark_suite.h"

#include <cmath>
#include <set>

#include "core/ltl/parser.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ltlcg::plan {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;

TEST(BenchmarkSuite, GeneratedCasesAreReproducibleAndNamedBySizeAndFormula) {
  auto a = GeneratedCases(32);
  auto b = GeneratedCases(32);
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(b.ok()) << b.status();
  std::vector<std::string> names;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const BenchCase& x = (*a)[i];
    const BenchCase& y = (*b)[i];
    names.push_back(x.name);
    EXPECT_EQ(x.start, y.start) << x.name;
    EXPECT_EQ(x.formula.ToString(), y.formula.ToString()) << x.name;
    EXPECT_EQ(x.grid->cells(), y.grid->cells()) << x.name;
    EXPECT_TRUE(x.grid->Traversable(x.start)) << x.name << ": the start must be free";
  }
  EXPECT_THAT(names, ElementsAre("gen32/P4/seq2", "gen32/P4/avoid", "gen32/P4/until",
                                 "gen32/P4/disj", "gen32/P16/seq4", "gen32/P64/seq8"));
  // Another seed is another map.
  auto other = GeneratedCases(32, 2);
  ASSERT_TRUE(other.ok()) << other.status();
  EXPECT_NE((*other)[0].grid->cells(), (*a)[0].grid->cells());

  EXPECT_EQ(GeneratedCases(15).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(BenchmarkSuite, GeneratedMapsHoldThreeBlobsOfEveryProposition) {
  auto grid = GenerateBenchMap(40, 4, 1);
  ASSERT_TRUE(grid.ok()) << grid.status();
  EXPECT_EQ((*grid)->width(), 40);
  EXPECT_EQ((*grid)->height(), 40);
  // The walls are a class of their own, so a formula can name them too.
  EXPECT_THAT((*grid)->Propositions(), ElementsAre("wall", "p0", "p1", "p2", "p3"));
  for (std::int32_t id = 2; id < 6; ++id) {
    std::int64_t cells = 0;
    for (std::int32_t c : (*grid)->cells()) cells += c == id ? 1 : 0;
    // Three 3 x 3 blobs; a later blob may cover part of an earlier one.
    EXPECT_GT(cells, 0) << "class " << id;
    EXPECT_LE(cells, 27) << "class " << id;
  }
}

TEST(BenchmarkSuite, EveryFeasibleCasePassesItsCrossChecks) {
  auto cases = GeneratedCases(48);
  ASSERT_TRUE(cases.ok()) << cases.status();
  BenchOptions options;
  options.rounds = 2;
  int feasible = 0;
  for (const BenchCase& c : *cases) {
    auto row = RunBenchCase(c, options);
    ASSERT_TRUE(row.ok()) << c.name << ": " << row.status();
    EXPECT_THAT(BenchRowFailures(*row), IsEmpty()) << c.name;
    EXPECT_EQ(row->rounds, 2);
    ASSERT_TRUE(row->dijkstra_run) << c.name;
    EXPECT_EQ(row->dijkstra_status, row->status) << c.name;
    EXPECT_GT(row->flood_settled, 0) << c.name;
    if (row->status != "OK") continue;
    ++feasible;
    EXPECT_GT(row->cost, 0) << c.name;
    EXPECT_EQ(row->dijkstra_cost, row->cost) << c.name;
    EXPECT_LE(row->expanded, row->dijkstra_expanded) << c.name;
    ASSERT_TRUE(row->chained_run) << c.name;
    EXPECT_GT(row->chained_expanded, 0) << c.name;
    EXPECT_LE(row->chained_cost, row->cost + 1e-9) << c.name;
    EXPECT_GT(row->chained_from_goals_expanded, 0) << c.name;
    // Summed step by step in other orders: equal up to rounding.
    EXPECT_TRUE(SameBenchCost(row->chained_from_goals_cost, row->chained_cost))
        << c.name << ": " << row->chained_from_goals_cost << " vs " << row->chained_cost;
    const nlohmann::ordered_json j = BenchRowToJson(*row);
    EXPECT_TRUE(j.contains("chained_2d")) << c.name;
    EXPECT_TRUE(j.contains("plan_over_chained")) << c.name;
    EXPECT_TRUE(j["product_dijkstra"]["same_cost"].get<bool>()) << c.name;
    EXPECT_THAT(j["failures"], IsEmpty()) << c.name;
  }
  // On this map all but the sequence of 8 objects have paths (gen48/P64/seq8 is infeasible),
  // so both kinds of row are checked.
  EXPECT_EQ(feasible, 5);
}

TEST(BenchmarkSuite, AnInfeasibleCaseRunsNoChainAndReportsNoRatioAgainstIt) {
  auto cases = GeneratedCases(32);
  ASSERT_TRUE(cases.ok()) << cases.status();
  BenchCase c = (*cases)[0];
  auto f = ltl::ParseFormula("F p0 & G !p0");
  ASSERT_TRUE(f.ok()) << f.status();
  c.formula = *f;
  BenchOptions options;
  options.rounds = 1;
  auto row = RunBenchCase(c, options);
  ASSERT_TRUE(row.ok()) << row.status();
  EXPECT_EQ(row->status, "INFEASIBLE");
  EXPECT_EQ(row->dijkstra_status, "INFEASIBLE");
  EXPECT_FALSE(row->chained_run);
  EXPECT_THAT(BenchRowFailures(*row), IsEmpty());
  const nlohmann::ordered_json j = BenchRowToJson(*row);
  EXPECT_FALSE(j.contains("chained_2d"));
  EXPECT_FALSE(j.contains("chained_2d_from_goals"));
  EXPECT_FALSE(j.contains("plan_over_chained"));
  EXPECT_FALSE(j.contains("search_over_chained"));
  EXPECT_TRUE(j.contains("flood"));
}

TEST(BenchmarkSuite, RowsWhoseAnswersDisagreeFail) {
  BenchRow ok;
  ok.status = "OK";
  ok.cost = 10;
  ok.heuristic_at_start = 9.5;
  ok.dijkstra_run = true;
  ok.dijkstra_status = "OK";
  ok.dijkstra_cost = 10;
  ok.chained_run = true;
  ok.chained_cost = 9;
  ok.chained_from_goals_cost = 9;
  EXPECT_THAT(BenchRowFailures(ok), IsEmpty());

  BenchRow costlier = ok;
  costlier.dijkstra_cost = 9.75;  // Dijkstra found a cheaper path: A* was not optimal
  EXPECT_THAT(BenchRowFailures(costlier), ElementsAre(HasSubstr("differs from product Dijkstra")));

  BenchRow missed = ok;
  missed.dijkstra_status = "INFEASIBLE";
  EXPECT_THAT(BenchRowFailures(missed), ElementsAre(HasSubstr("product Dijkstra says INFEASIBLE")));

  BenchRow chain_above = ok;
  chain_above.chained_cost = 10.5;
  chain_above.chained_from_goals_cost = 10.5;
  EXPECT_THAT(BenchRowFailures(chain_above), ElementsAre(HasSubstr("lower bound")));

  BenchRow one_sided = ok;
  one_sided.chained_from_goals_cost = 9.25;
  EXPECT_THAT(BenchRowFailures(one_sided), ElementsAre(HasSubstr("from the goals' side")));

  BenchRow inadmissible = ok;
  inadmissible.heuristic_at_start = 10.25;
  EXPECT_THAT(BenchRowFailures(inadmissible), ElementsAre(HasSubstr("exceeds the optimal cost")));

  BenchRow all = ok;
  all.dijkstra_cost = 12;
  all.chained_cost = 11;
  all.chained_from_goals_cost = 11;
  all.heuristic_at_start = 11;
  EXPECT_THAT(BenchRowFailures(all), SizeIs(3));
  EXPECT_THAT(BenchRowToJson(all)["failures"], SizeIs(3));

  // Product Dijkstra skipped (too large): nothing to compare with, nothing fails for it.
  BenchRow skipped = ok;
  skipped.dijkstra_run = false;
  skipped.dijkstra_cost = 0;
  EXPECT_THAT(BenchRowFailures(skipped), IsEmpty());

  EXPECT_TRUE(SameBenchCost(19.278174593052023, 19.278174593052027));
  EXPECT_FALSE(SameBenchCost(12 - 8.5 * std::sqrt(2.0), 0));  // different move counts
  EXPECT_FALSE(SameBenchCost(41, 29 * std::sqrt(2.0)));
}

// A row that meets every target: A* 1.5 ms of which 1.2 after map preparation, the flood 2 ms,
// the chain 0.5 ms, A* 20 of Dijkstra's 200 expansions.
BenchRow RowMeetingEveryTarget(const std::string& name) {
  BenchRow r;
  r.name = name;
  r.status = "OK";
  r.cost = 10;
  r.map_prepare_ms = 0.3;
  r.task_prepare_ms = 0.2;
  r.search_ms = 1.0;
  r.expanded = 20;
  r.dijkstra_run = true;
  r.dijkstra_status = "OK";
  r.dijkstra_cost = 10;
  r.dijkstra_expanded = 200;
  r.chained_run = true;
  r.chained_ms = 0.5;
  r.flood_ms = 2.0;
  return r;
}

TEST(BenchmarkSuite, TargetsAreJudgedPerRowAndCountedWithTheirMisses) {
  const BenchRow met = RowMeetingEveryTarget("met");
  const BenchTargetVerdicts v = JudgeBenchTargets(met);
  EXPECT_TRUE(v.within_flood);
  EXPECT_EQ(v.same_cost_as_dijkstra, true);
  EXPECT_EQ(v.expanded_within_fifth_of_dijkstra, true);
  EXPECT_EQ(v.plan_within_3x_chained, true);

  // Each target at its limit is met, and just past it is missed.
  BenchRow at_limits = met;
  at_limits.map_prepare_ms = 0;
  at_limits.task_prepare_ms = 0.5;  // total 1.5 ms, one flood; plan 1.5 ms, three chains
  at_limits.flood_ms = 1.5;
  at_limits.expanded = 40;  // a fifth of 200
  EXPECT_TRUE(JudgeBenchTargets(at_limits).within_flood);
  EXPECT_EQ(JudgeBenchTargets(at_limits).expanded_within_fifth_of_dijkstra, true);
  EXPECT_EQ(JudgeBenchTargets(at_limits).plan_within_3x_chained, true);
  BenchRow slow = met;
  slow.name = "slow";
  slow.search_ms = 3.5;  // total 4 ms: 2 floods; plan 3.7 ms: 7.4 chains
  BenchRow wide = met;
  wide.name = "wide";
  wide.expanded = 50;
  BenchRow wrong = met;
  wrong.name = "wrong";
  wrong.dijkstra_cost = 9.5;
  EXPECT_FALSE(JudgeBenchTargets(slow).within_flood);
  EXPECT_EQ(JudgeBenchTargets(slow).plan_within_3x_chained, false);
  EXPECT_EQ(JudgeBenchTargets(wide).expanded_within_fifth_of_dijkstra, false);
  EXPECT_EQ(JudgeBenchTargets(wrong).same_cost_as_dijkstra, false);

  // Where a target has nothing to compare with, it is not judged: no Dijkstra (too large), no
  // path (no chain, no expansion ratio).
  BenchRow no_dijkstra = met;
  no_dijkstra.name = "no_dijkstra";
  no_dijkstra.dijkstra_run = false;
  BenchRow infeasible = met;
  infeasible.name = "infeasible";
  infeasible.status = "INFEASIBLE";
  infeasible.dijkstra_status = "INFEASIBLE";
  infeasible.dijkstra_cost = infeasible.cost = 0;
  infeasible.chained_run = false;
  EXPECT_FALSE(JudgeBenchTargets(no_dijkstra).same_cost_as_dijkstra.has_value());
  EXPECT_FALSE(JudgeBenchTargets(no_dijkstra).expanded_within_fifth_of_dijkstra.has_value());
  EXPECT_EQ(JudgeBenchTargets(infeasible).same_cost_as_dijkstra, true);
  EXPECT_FALSE(JudgeBenchTargets(infeasible).expanded_within_fifth_of_dijkstra.has_value());
  EXPECT_FALSE(JudgeBenchTargets(infeasible).plan_within_3x_chained.has_value());

  EXPECT_THAT(
      BenchTargetSummary({met, slow, wide, wrong, no_dijkstra, infeasible}),
      ElementsAre("target prepare + search <= one Dijkstra flood: 5 of 6 (misses: slow 2.00)",
                  "target the same cost as product Dijkstra: 4 of 5 (misses: wrong)",
                  "target A* expansions <= 1/5 of product Dijkstra's: 3 of 4 (misses: wide 0.25)",
                  "target task prepare + search <= 3x the chained 2D searches: 4 of 5 (misses: "
                  "slow 7.40)"));

  const nlohmann::ordered_json j = BenchRowToJson(slow);
  EXPECT_EQ(j["targets"].dump(),
            R"({"within_flood":false,"same_cost_as_dijkstra":true,)"
            R"("expanded_within_fifth_of_dijkstra":true,"plan_within_3x_chained":false})");
  EXPECT_EQ(BenchRowToJson(infeasible)["targets"].dump(),
            R"({"within_flood":true,"same_cost_as_dijkstra":true})");
}

TEST(BenchmarkSuite, SharedCasesComeFromTheBenchFolder) {
  EXPECT_EQ(SharedBenchCases("/nonexistent/bench").status().code(), absl::StatusCode::kNotFound);
  auto shared = SharedBenchCases(LTLCG_SHARED_DIR "/bench");
  ASSERT_TRUE(shared.ok()) << shared.status();
  std::set<std::string> names;
  for (const BenchCase& c : *shared) {
    names.insert(c.name);
    EXPECT_TRUE(c.grid->Traversable(c.start)) << c.name;
  }
  EXPECT_EQ(names, (std::set<std::string>{"office/F(a & F(b & F c))", "office/F(a & F b) & G !c",
                                          "big/F(a & F(b & F(c & F d))) & G !e",
                                          "big_dense/F(a & F(b & F(c & F d))) & G !e",
                                          "huge/F(a & F(b & F(c & F d))) & G !e"}));
}

}  // namespace
}  // namespace ltlcg::plan
