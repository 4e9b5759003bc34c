#include "server/grpc/execute_monitor.h"

#include "core/automaton/build_planning_dfa.h"
#include "core/ltl/parser.h"
#include "gtest/gtest.h"
#include "test_maps.h"

namespace ltlcg::server {
namespace {

using testing::Prepare;
using testing::RoomJson;

ltl::Formula F(const char* text) {
  auto f = ltl::ParseFormula(text);
  EXPECT_TRUE(f.ok()) << f.status();
  return *f;
}

plan::PlanResult PlanFrom(const plan::PreparedMap& map, const ltl::Formula& f, map::Cell start,
                          std::optional<automaton::StateId> state = std::nullopt) {
  plan::PlanRequest r;
  r.formula = f;
  r.start = start;
  r.start_state = state;
  auto p = plan::PlanTask(map, r);
  EXPECT_TRUE(p.ok()) << p.status();
  EXPECT_EQ(p->status, plan::PlanStatus::kOk) << p->diagnosis;
  return *p;
}

double Cx(const plan::PreparedMap& m, map::Cell c) { return m.grid->CenterX(c); }
double Cy(const plan::PreparedMap& m, map::Cell c) { return m.grid->CenterY(c); }

TEST(ExecutionMonitor, FollowingThePlanEndsDoneAndReportsProgress) {
  auto map = Prepare(RoomJson(12, 3, 10, 1, 5, 0));
  const ltl::Formula f = F("F goal & G !hazard");
  ExecutionMonitor m(map, f, 0);
  auto plan = PlanFrom(*map, f, {0, 1});
  const auto cells = plan.cells;
  MonitorStep s = m.Start({0, 1}, plan);
  EXPECT_EQ(s.kind, MonitorStep::Kind::kProgress);
  EXPECT_FALSE(s.accepting);
  for (std::size_t i = 1; i < cells.size(); ++i) {
    // Two poses per cell: the second one must not advance the automaton again.
    for (int k = 0; k < 2; ++k) {
      auto step = m.Observe(Cx(*map, cells[i]) + 0.1 * k, Cy(*map, cells[i]));
      ASSERT_TRUE(step.ok());
      // The automaton advances once per cell: the second pose is the same cell.
      EXPECT_EQ(step->kind, k == 1                  ? MonitorStep::Kind::kSameCell
                            : i + 1 == cells.size() ? MonitorStep::Kind::kDone
                                                    : MonitorStep::Kind::kProgress);
      if (k == 1) continue;
      s = *step;
    }
    EXPECT_FALSE(s.replan_reason.has_value()) << "cell " << i;
    EXPECT_LT(s.deviation, 0.2) << "on the path";
  }
  EXPECT_EQ(s.kind, MonitorStep::Kind::kDone);
  EXPECT_TRUE(s.accepting);
  EXPECT_EQ(m.visited(), std::vector<std::string>{"goal"});
  EXPECT_EQ(m.label(), std::vector<std::string>{"goal"});
}

TEST(ExecutionMonitor, StrayingAsksForAReplanThatThenLeadsToTheGoal) {
  auto map = Prepare(RoomJson(12, 6, 10, 1));
  const ltl::Formula f = F("F goal");
  ExecutionMonitor m(map, f, 1.5);
  m.Start({0, 1}, PlanFrom(*map, f, {0, 1}));
  auto step = m.Observe(1.5, 1.5);  // (1, 1): on the straight path
  ASSERT_TRUE(step.ok());
  EXPECT_FALSE(step->replan_reason);
  step = m.Observe(3.5, 5.5);  // (3, 5): 4 m off
  ASSERT_TRUE(step.ok());
  ASSERT_TRUE(step->replan_reason.has_value());
  EXPECT_NE(step->replan_reason->find("deviation"), std::string::npos);
  EXPECT_GT(step->deviation, 1.5);
  m.SetPlan(PlanFrom(*map, m.formula(), m.cell(), m.state()));
  EXPECT_EQ(m.plan().cells.front(), (map::Cell{3, 5}));
  MonitorStep last;
  for (std::size_t i = 1; i < m.plan().cells.size(); ++i) {
    const auto c = m.plan().cells[i];
    auto s = m.Observe(Cx(*map, c), Cy(*map, c));
    ASSERT_TRUE(s.ok());
    EXPECT_FALSE(s->replan_reason) << *s->replan_reason;
    last = *s;
  }
  EXPECT_EQ(last.kind, MonitorStep::Kind::kDone);
}

TEST(ExecutionMonitor, EnteringAForbiddenCellIsAViolation) {
  auto map = Prepare(RoomJson(12, 3, 10, 1, 2, 1));
  const ltl::Formula f = F("F goal & G !hazard");
  ExecutionMonitor m(map, f, 0);
  m.Start({0, 1}, PlanFrom(*map, f, {0, 1}));
  ASSERT_TRUE(m.Observe(1.5, 1.5).ok());
  auto s = m.Observe(2.5, 1.5);  // the hazard cell
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->kind, MonitorStep::Kind::kViolated);
  EXPECT_NE(s->violation.find("hazard"), std::string::npos) << s->violation;
}

// Reaching `hazard` in F(hazard & F goal) leaves F goal: progression alone leaves
// F goal | F(hazard & F goal), which still names the hazard; the residual is simplified by
// syntactic implication. After the map change the task continues as F goal.
TEST(ExecutionMonitor, MapChangeReanchorsTheTaskOnItsObligation) {
  auto map = Prepare(RoomJson(12, 3, 10, 1));
  const ltl::Formula f = F("F (hazard & F goal)");
  auto with_hazard = Prepare(RoomJson(12, 3, 10, 1, 6, 2));
  ExecutionMonitor m(with_hazard, f, 0);
  m.Start({0, 1}, PlanFrom(*with_hazard, f, {0, 1}));
  // Drive to the hazard cell (6, 2): the first part is done.
  for (int col = 1; col <= 6; ++col) ASSERT_TRUE(m.Observe(col + 0.5, col == 6 ? 2.5 : 1.5).ok());
  EXPECT_EQ(m.remaining().Propositions(), std::vector<std::string>{"goal"})
      << m.remaining().ToString();
  // The new map has no hazard class cell any more; the task left is F goal.
  m.ChangeMap(map);
  EXPECT_EQ(m.formula().Propositions(), std::vector<std::string>{"goal"});
  auto dfa = automaton::BuildPlanningDfa(m.formula(), map->labels.LetterNames());
  ASSERT_TRUE(dfa.ok());
  m.SetPlan(PlanFrom(*map, m.formula(), m.cell(), dfa->initial));
  MonitorStep last;
  for (std::size_t i = 1; i < m.plan().cells.size(); ++i) {
    const auto c = m.plan().cells[i];
    last = *m.Observe(Cx(*map, c), Cy(*map, c));
  }
  EXPECT_EQ(last.kind, MonitorStep::Kind::kDone);
}

// A robot that lost its stream (the server restarted) resumes with the remaining obligation
// the last stream reported, at the cell it reported it at, in a new monitor.
TEST(ExecutionMonitor, ResumeContinuesFromTheReportedObligationWithoutRereadingTheCell) {
  auto map = Prepare(RoomJson(12, 3, 10, 1, 6, 2));
  const ltl::Formula f = F("F (hazard & F goal)");
  ExecutionMonitor before(map, f, 0);
  before.Start({0, 1}, PlanFrom(*map, f, {0, 1}));
  for (int col = 1; col <= 6; ++col) {
    ASSERT_TRUE(before.Observe(col + 0.5, col == 6 ? 2.5 : 1.5).ok());
  }
  // What the client got over the wire: TaskProgress.remaining, as text.
  const ltl::Formula remaining = F(before.remaining().ToString().c_str());
  ASSERT_EQ(remaining.Propositions(), std::vector<std::string>{"goal"}) << remaining.ToString();

  ExecutionMonitor after(map, remaining, 0);
  auto dfa = automaton::BuildPlanningDfa(remaining, map->labels.LetterNames());
  ASSERT_TRUE(dfa.ok());
  MonitorStep s =
      after.Resume(before.cell(), PlanFrom(*map, remaining, before.cell(), dfa->initial));
  EXPECT_EQ(s.kind, MonitorStep::Kind::kProgress);
  EXPECT_EQ(after.state(), dfa->initial);
  EXPECT_TRUE(after.visited().empty()) << "the resumed cell is not read again";
  for (std::size_t i = 1; i < after.plan().cells.size(); ++i) {
    const auto c = after.plan().cells[i];
    s = *after.Observe(Cx(*map, c), Cy(*map, c));
  }
  EXPECT_EQ(s.kind, MonitorStep::Kind::kDone);
  EXPECT_EQ(after.cell(), (map::Cell{10, 1}));
}

// Why the resumed cell must not be read again: with X the obligation is about the next cell.
// "!goal" left at the goal cell (as after reading it for F (goal & X !goal)) means: leave it.
// Read again, the goal cell itself would break the obligation.
TEST(ExecutionMonitor, ResumeAtACellTheObligationForbidsLeavesIt) {
  auto map = Prepare(RoomJson(12, 3, 10, 1));
  const ltl::Formula leave = F("!goal");
  const map::Cell goal{10, 1};
  plan::PlanRequest reread;
  reread.formula = leave;
  reread.start = goal;
  auto infeasible = plan::PlanTask(*map, reread);
  ASSERT_TRUE(infeasible.ok());
  EXPECT_EQ(infeasible->status, plan::PlanStatus::kInfeasible);

  ExecutionMonitor m(map, leave, 0);
  auto dfa = automaton::BuildPlanningDfa(leave, map->labels.LetterNames());
  ASSERT_TRUE(dfa.ok());
  MonitorStep s = m.Resume(goal, PlanFrom(*map, leave, goal, dfa->initial));
  EXPECT_EQ(s.kind, MonitorStep::Kind::kProgress) << "staying on the goal does not satisfy it";
  ASSERT_EQ(m.plan().cells.size(), 2u) << "one step off the goal";
  const auto next = m.plan().cells[1];
  EXPECT_NE(next, goal);
  EXPECT_EQ(m.Observe(Cx(*map, next), Cy(*map, next))->kind, MonitorStep::Kind::kDone);
}

TEST(ExecutionMonitor, RejectsPosesOutsideTheMap) {
  auto map = Prepare(RoomJson(4, 4, 3, 3));
  ExecutionMonitor m(map, F("F goal"), 0);
  m.Start({0, 0}, PlanFrom(*map, F("F goal"), {0, 0}));
  EXPECT_EQ(m.Observe(-1, 0.5).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(m.Observe(0.5, std::nan("")).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ltlcg::server
