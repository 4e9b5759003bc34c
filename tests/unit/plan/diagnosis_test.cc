// Every infeasibility diagnosis of issue 3 section 2, end to end through PlanTask.
#include "core/ltl/parser.h"
#include "core/plan/task_planner.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/unit/plan/plan_test_util.h"

namespace ltlcg::plan {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::Prepare;

PlanResult PlanOrDie(const PreparedMap& map, const std::string& formula, map::Cell start) {
  PlanRequest req;
  auto f = ltl::ParseFormula(formula);
  EXPECT_TRUE(f.ok()) << f.status();
  req.formula = *f;
  req.start = start;
  auto r = PlanTask(map, req);
  EXPECT_TRUE(r.ok()) << r.status();
  return r.ok() ? *r : PlanResult{};
}

TEST(Diagnosis, PropositionMissingFromTheMap) {
  auto m = Prepare({"..a.."});
  PlanResult r = PlanOrDie(*m, "F chair & F a", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("'chair'"));
  EXPECT_THAT(r.diagnosis, HasSubstr("no cell"));
  EXPECT_THAT(r.diagnosis, HasSubstr("needs 'chair' but"));
  EXPECT_THAT(r.diagnosis, Not(HasSubstr("violates")));
}

TEST(Diagnosis, PropositionUnreachableFromTheStart) {
  auto m = Prepare({"...#.", "...#b", "...#."});
  PlanResult r = PlanOrDie(*m, "F b", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("'b' is on the map but on no safe cell reachable"));
}

TEST(Diagnosis, OnlyNeededUnreachablePropositionsAreNamed) {
  // Behind the wall: a, c and d. `G !c` avoids c, so c is never needed, however unreachable.
  auto m = Prepare({"b..#a", "...#c", "...#d"});
  PlanResult r = PlanOrDie(*m, "F a & G !c", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("'a' is on the map but on no safe cell reachable"));
  EXPECT_THAT(r.diagnosis, Not(HasSubstr("'c'")));
  // One side of a disjunction is enough: b is reachable, so a is not needed; d is.
  r = PlanOrDie(*m, "(F a | F b) & F d", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("'d' is on the map but on no safe cell reachable"));
  EXPECT_THAT(r.diagnosis, Not(HasSubstr("'a'")));
  // Both needed: both named.
  r = PlanOrDie(*m, "F a & F (d & X c)", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("'a', 'd', 'c' are on the map"));
  // Two alternatives, both unreachable: neither alone is needed, either would do; the avoided
  // c would not.
  r = PlanOrDie(*m, "(F a | F d) & G !c", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("the task needs one of 'a', 'd', on the map but on no safe"));
  EXPECT_THAT(r.diagnosis, Not(HasSubstr("'c'")));
  EXPECT_THAT(r.diagnosis, Not(HasSubstr("every safe path")));
}

TEST(Diagnosis, MissingPropositionThatIsOnlyAvoidedIsNotBlamed) {
  auto m = Prepare({"..#a"});
  PlanResult r = PlanOrDie(*m, "F a & G !chair", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("'a' is on the map"));
  EXPECT_THAT(r.diagnosis, Not(HasSubstr("chair")));
  // Missing and needed on one side, reachable on the other: only the needed one.
  auto m2 = Prepare({"..a.."});
  r = PlanOrDie(*m2, "F chair & (F a | F table)", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("needs 'chair' but"));
  EXPECT_THAT(r.diagnosis, Not(HasSubstr("'table'")));
}

TEST(Diagnosis, UnsatisfiableFormula) {
  auto m = Prepare({"..a.."});
  PlanResult r = PlanOrDie(*m, "F a & G !a", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("unsatisfiable"));
}

TEST(Diagnosis, PropositionsThatNeverCoOccur) {
  auto m = Prepare({"..a.b"});
  PlanResult r = PlanOrDie(*m, "F (a & b)", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("label sets this map has"));
}

TEST(Diagnosis, LabelSetNeededTogetherOnlyOutOfReach) {
  // a and b each on reachable cells, but together ({a, b}: object b on a cell of class a) only
  // behind the wall. Neither proposition alone is out of reach; the combination is.
  auto grid = testing::AsciiGrid({"a...#a"});
  auto together = map::SemanticGrid::Create(
      grid->width(), grid->height(), 1.0, 0, 0, grid->classes(),
      std::vector<std::int32_t>(grid->cells().begin(), grid->cells().end()),
      {{"b", {{2, 0}, {5, 0}}, 0.0}});
  ASSERT_TRUE(together.ok()) << together.status();
  auto m = PrepareMap(std::make_shared<const map::SemanticGrid>(*std::move(together)), 0.0);
  ASSERT_TRUE(m.ok()) << m.status();
  PlanResult r = PlanOrDie(**m, "F (a & b)", {1, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_EQ(r.expanded, 0);  // the reachability pre-check answered
  EXPECT_THAT(r.diagnosis,
              HasSubstr("no sequence of the label sets on safe cells reachable from the start "
                        "(1,0) satisfies"));
  EXPECT_THAT(r.diagnosis, Not(HasSubstr("every safe path")));
  EXPECT_THAT(r.diagnosis, Not(HasSubstr("is on the map but")));
}

TEST(Diagnosis, StartAlreadyViolatesTheConstraint) {
  auto m = Prepare({"chair", "....."});
  PlanResult r = PlanOrDie(*m, "G !c & F r", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("start cell (0,0) with label {c} already violates"));
}

TEST(Diagnosis, ConstraintBlocksEveryPath) {
  auto m = Prepare({"..c..", "..c..", "..c.b"});
  PlanResult r = PlanOrDie(*m, "F b & G !c", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("blocked by a constraint"));
  EXPECT_THAT(r.diagnosis, HasSubstr("obligations the search reached"));
}

TEST(Diagnosis, UnsafeStart) {
  auto m = Prepare({"#.a"});
  PlanResult r = PlanOrDie(*m, "F a", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kInfeasible);
  EXPECT_THAT(r.diagnosis, HasSubstr("start cell (0,0) is not safe"));
}

TEST(Diagnosis, FeasiblePlanHasNoDiagnosis) {
  auto m = Prepare({"..a.."});
  PlanResult r = PlanOrDie(*m, "F a", {0, 0});
  EXPECT_EQ(r.status, PlanStatus::kOk);
  EXPECT_TRUE(r.diagnosis.empty());
}

}  // namespace
}  // namespace ltlcg::plan
