// The controller and the simulated robot together: convergence to waypoint paths, the velocity
// limits, stopping within the goal tolerance, replans, and the exact unicycle integration.
#include <cmath>
#include <random>

#include "client/robot/pure_pursuit.h"
#include "client/robot/unicycle.h"
#include "gtest/gtest.h"

namespace ltlcg::robot {
namespace {

struct RunResult {
  bool reached = false;
  int steps = 0;
  double max_v = 0, max_w = 0, max_deviation = 0;
  Pose2 final_pose;
};

RunResult Follow(PurePursuit& pp, Unicycle& robot, int max_steps, double dt = 0.05) {
  RunResult r;
  for (; r.steps < max_steps; ++r.steps) {
    const VelocityCommand cmd = pp.Step(robot.pose());
    r.max_v = std::max(r.max_v, std::fabs(cmd.v));
    r.max_w = std::max(r.max_w, std::fabs(cmd.w));
    r.max_deviation =
        std::max(r.max_deviation, pp.DistanceToPath({robot.pose().x, robot.pose().y}));
    if (pp.goal_reached()) {
      EXPECT_EQ(cmd.v, 0);
      EXPECT_EQ(cmd.w, 0);
      r.reached = true;
      break;
    }
    robot.Step(cmd, dt);
  }
  r.final_pose = robot.pose();
  return r;
}

TEST(PurePursuit, FollowsAnLShapedPathAndStopsWithinTolerance) {
  PursuitParams params;
  params.goal_tolerance_m = 0.1;
  PurePursuit pp(params);
  pp.SetPath({{0, 0}, {4, 0}, {4, 3}});
  Unicycle robot({0, 0, 0});
  RunResult r = Follow(pp, robot, 5000);
  ASSERT_TRUE(r.reached);
  EXPECT_LE(std::hypot(r.final_pose.x - 4, r.final_pose.y - 3), params.goal_tolerance_m);
  EXPECT_LE(r.max_v, params.max_v + 1e-12);
  EXPECT_LE(r.max_w, params.max_w + 1e-12);
  // The corner is taken by turning in place at the waypoint: no arc is cut off the corner.
  EXPECT_LT(r.max_deviation, 0.04);
  // The path is 7 m at <= 0.5 m/s: at least 14 s of simulated time.
  EXPECT_GE(r.steps * 0.05, 7 / params.max_v - 1e-9);
}

TEST(PurePursuit, TurnsAroundWhenStartingBackwards) {
  PurePursuit pp;
  pp.SetPath({{0, 0}, {3, 0}});
  Unicycle robot({0, 0, M_PI});  // facing away from the goal
  RunResult r = Follow(pp, robot, 5000);
  ASSERT_TRUE(r.reached);
  EXPECT_NEAR(r.final_pose.x, 3, 0.1);
  EXPECT_NEAR(r.final_pose.y, 0, 0.3);
}

// A round trip: the robot arrives heading east and the path doubles back west (the task's second
// half). It turns in place until aligned, so it stays within a few centimetres of the path; a
// robot that starts driving at the 1.2 rad turn-in-place threshold swings about half a metre
// off the path, out of the corridor the planner checked.
TEST(PurePursuit, TurnsInPlaceUntilAlignedAtAReversal) {
  PurePursuit pp;
  pp.SetPath({{3, 0}, {2, -0.25}, {0, -1.75}, {-1.5, -2}});
  Unicycle robot({3, 0, 0});  // facing east, away from the path
  RunResult r = Follow(pp, robot, 5000);
  ASSERT_TRUE(r.reached);
  EXPECT_LT(r.max_deviation, 0.04);
}

TEST(PurePursuit, RespectsLimitsOnRandomPaths) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> coord(-5, 5), lim(0.2, 2.0);
  for (int trial = 0; trial < 30; ++trial) {
    PursuitParams params;
    params.max_v = lim(rng);
    params.max_w = lim(rng);
    params.lookahead_m = 0.5;
    PurePursuit pp(params);
    std::vector<Point2> path = {{0, 0}};
    for (int i = 0; i < 4; ++i) path.push_back({coord(rng), coord(rng)});
    pp.SetPath(path);
    Unicycle robot({0, 0, 0});
    RunResult r = Follow(pp, robot, 40000);
    EXPECT_TRUE(r.reached) << "trial " << trial;
    EXPECT_LE(r.max_v, params.max_v + 1e-9) << "trial " << trial;
    EXPECT_LE(r.max_w, params.max_w + 1e-9) << "trial " << trial;
    EXPECT_LE(std::hypot(r.final_pose.x - path.back().x, r.final_pose.y - path.back().y),
              params.goal_tolerance_m + 1e-9);
  }
}

TEST(PurePursuit, PathThroughItsGoalIsFollowedToTheEnd) {
  // Out to (3,0) and back to (0,0): the goal is also the start; it must not count at step 0.
  PurePursuit pp;
  pp.SetPath({{0, 0}, {3, 0}, {3, 1}, {0, 1}, {0, 0}});
  Unicycle robot({0, 0, 0});
  double max_x = 0;
  int steps = 0;
  while (!pp.goal_reached() && steps++ < 20000) {
    robot.Step(pp.Step(robot.pose()), 0.05);
    max_x = std::max(max_x, robot.pose().x);
  }
  ASSERT_TRUE(pp.goal_reached());
  EXPECT_GT(max_x, 2.5);
}

TEST(PurePursuit, ReplanSwitchesTarget) {
  PurePursuit pp;
  pp.SetPath({{0, 0}, {5, 0}});
  Unicycle robot({0, 0, 0});
  for (int i = 0; i < 40; ++i) robot.Step(pp.Step(robot.pose()), 0.05);
  EXPECT_FALSE(pp.goal_reached());
  const Pose2 here = robot.pose();
  pp.SetPath({{here.x, here.y}, {here.x, 3}});
  RunResult r = Follow(pp, robot, 5000);
  ASSERT_TRUE(r.reached);
  EXPECT_NEAR(r.final_pose.y, 3, 0.1);
  EXPECT_LT(r.final_pose.x, 2.0);
}

TEST(PurePursuit, EmptyPathStops) {
  PurePursuit pp;
  pp.SetPath({});
  const VelocityCommand cmd = pp.Step({1, 2, 0});
  EXPECT_EQ(cmd.v, 0);
  EXPECT_EQ(cmd.w, 0);
  EXPECT_TRUE(pp.goal_reached());
}

TEST(PurePursuit, ConvergesUnderNoise) {
  PurePursuit pp;
  pp.SetPath({{0, 0}, {6, 0}, {6, 6}});
  Unicycle robot({0, 0, 0}, {0.01, 0.01}, 7);
  RunResult r = Follow(pp, robot, 20000);
  ASSERT_TRUE(r.reached);
  EXPECT_LE(std::hypot(r.final_pose.x - 6, r.final_pose.y - 6), 0.1 + 1e-9);
}

TEST(Unicycle, IntegratesStraightAndCircularMotionExactly) {
  Pose2 p = IntegrateUnicycle({1, 2, 0}, {2, 0}, 1.5);
  EXPECT_NEAR(p.x, 4, 1e-12);
  EXPECT_NEAR(p.y, 2, 1e-12);
  // A quarter circle of radius 1 (v = 1, w = 1, t = pi/2) from the origin facing +x.
  p = IntegrateUnicycle({0, 0, 0}, {1, 1}, M_PI / 2);
  EXPECT_NEAR(p.x, 1, 1e-12);
  EXPECT_NEAR(p.y, 1, 1e-12);
  EXPECT_NEAR(p.yaw, M_PI / 2, 1e-12);
  // Many small steps equal one big one (exact integration).
  Pose2 q{0, 0, 0};
  for (int i = 0; i < 100; ++i) q = IntegrateUnicycle(q, {1, 1}, M_PI / 200);
  EXPECT_NEAR(q.x, 1, 1e-9);
  EXPECT_NEAR(q.y, 1, 1e-9);
}

TEST(Unicycle, NoiseIsReproducibleWithASeed) {
  Unicycle a({0, 0, 0}, {0.05, 0.02}, 3), b({0, 0, 0}, {0.05, 0.02}, 3),
      c({0, 0, 0}, {0.05, 0.02}, 4);
  for (int i = 0; i < 50; ++i) {
    a.Step({0.5, 0.1}, 0.05);
    b.Step({0.5, 0.1}, 0.05);
    c.Step({0.5, 0.1}, 0.05);
  }
  EXPECT_EQ(a.pose().x, b.pose().x);
  EXPECT_EQ(a.pose().yaw, b.pose().yaw);
  EXPECT_NE(a.pose().x, c.pose().x);
}

}  // namespace
}  // namespace ltlcg::robot
