// End to end through the client executables: ltlcg-server on a loopback port, the operator
// commands (`ltlcg health`, `session create|get|list|delete`, `map upload`, `rpc plan`,
// `render`) as child processes, and ltlcg-robot --sim following the plan to an accepted task,
// after a shove off the path (a replan), and a shove into the avoided area (a violation); and
// the robot across a server that crashes, is stopped, is not up yet or never comes back.
#include <csignal>
#include <cstdio>
#include <fstream>
#include <thread>

#include "nlohmann/json.hpp"
#include "tests/integration/support/server_fixture.h"

namespace ltlcg::server_test {
namespace {

const char kFormula[] = "F (kitchen & F tv) & G !chair";

std::string ApartmentMap() { return std::string(LTLCG_SOURCE_DIR) + "/deploy/demo/apartment.json"; }

class RobotSim : public ::testing::Test {
 protected:
  void SetUp() override {
    // With a session directory, so that a restarted server still knows the robot's session.
    server_ = std::make_unique<Server>(
        dir_, ServerOptions{.with_llm = false, .session_subdir = "sessions"});
    ASSERT_TRUE(server_->ok());
    target_ = server_->target();
  }
  ToolRun Ltlcg(std::vector<std::string> args) {
    args.insert(args.begin(), Bin("ltlcg"));
    args.push_back("--target");
    args.push_back(target_);
    return RunTool(args);
  }
  // A session holding the demo apartment, through the CLI.
  std::string ApartmentSession() {
    ToolRun created = Ltlcg({"session", "create", "--name", "robot-it", "--json"});
    EXPECT_TRUE(created.status.success()) << created.err;
    auto j = nlohmann::json::parse(created.out, nullptr, false);
    EXPECT_TRUE(j.is_object() && j.contains("session_id")) << created.out;
    if (!j.is_object() || !j.contains("session_id")) return "";
    const std::string id = j["session_id"];
    ToolRun up = Ltlcg({"map", "upload", "--session", id, ApartmentMap()});
    EXPECT_TRUE(up.status.success()) << up.err;
    EXPECT_NE(up.out.find("48x32"), std::string::npos) << up.out;
    return id;
  }
  // 4-connected plans: an 8-connected plan of this task takes a diagonal move through the exact
  // corner of a cell in the chairs' area ((22, 10) -> (21, 9) passes the corner of (21, 10)),
  // so a robot on that segment is on the area's boundary and the least drift reads `chair`.
  // The planner's model allows it (a diagonal move checks its side cells for safety, not for
  // their labels); with 4-connectivity no step passes a corner.
  std::vector<std::string> RobotArgs(const std::string& session, std::vector<std::string> extra) {
    std::vector<std::string> args = {
        Bin("ltlcg-robot"), "--target", target_,   "--session",      session, "--formula",
        kFormula,           "--start",  "2.0,2.0", "--connectivity", "4",     "--sim"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  ToolRun Robot(const std::string& session, std::vector<std::string> extra) {
    return RunTool(RobotArgs(session, std::move(extra)), 120s);
  }

  // ltlcg-robot behind support/stdin_robot.py (odometry on stdin), paced to take a few seconds
  // of real time to the goal, so that a test can act on the server while the robot is on its
  // way.
  std::unique_ptr<testing::Process> StartPacedRobot(const std::string& session,
                                                    std::vector<std::string> extra = {}) {
    testing::ProcessOptions po;
    po.args = {"/usr/bin/python3",
               std::string(LTLCG_SOURCE_DIR) + "/tests/integration/support/stdin_robot.py",
               "2.0",
               "2.0",
               Bin("ltlcg-robot"),
               "--target",
               target_,
               "--session",
               session,
               "--formula",
               kFormula,
               "--connectivity",
               "4"};
    po.args.insert(po.args.end(), extra.begin(), extra.end());
    po.env = {{"STDIN_ROBOT_STEP_S", "0.005"}};
    auto robot = testing::Process::Start(po);
    EXPECT_TRUE(robot.ok()) << robot.status();
    return robot.ok() ? *std::move(robot) : nullptr;
  }
  // Waits (up to 60 s) until the robot's stderr holds `text`.
  static ::testing::AssertionResult RobotSays(testing::Process& robot, const std::string& text) {
    const auto give_up = std::chrono::steady_clock::now() + 60s;
    while (robot.ReadStderr().find(text) == std::string::npos) {
      if (!robot.running() || std::chrono::steady_clock::now() > give_up) {
        return ::testing::AssertionFailure()
               << "no '" << text << "' from the robot: " << robot.ReadStderr();
      }
      std::this_thread::sleep_for(5ms);
    }
    return ::testing::AssertionSuccess();
  }

  TempDir dir_;
  std::unique_ptr<Server> server_;
  std::string target_;
};

TEST_F(RobotSim, HealthSessionsPlanAndRender) {
  ToolRun health = Ltlcg({"health"});
  EXPECT_TRUE(health.status.success()) << health.err;
  EXPECT_EQ(health.out, "SERVING\n");
  const std::string id = ApartmentSession();
  ASSERT_FALSE(id.empty());

  ToolRun got = Ltlcg({"session", "get", id, "--json"});
  ASSERT_TRUE(got.status.success()) << got.err;
  auto session = nlohmann::json::parse(got.out);
  EXPECT_EQ(session["session_id"], id);
  EXPECT_EQ(session["map"]["width"], 48);
  ToolRun listed = Ltlcg({"session", "list", "--json"});
  ASSERT_TRUE(listed.status.success()) << listed.err;
  EXPECT_EQ(nlohmann::json::parse(listed.out)["sessions"].size(), 1u);

  ToolRun plan = Ltlcg(
      {"rpc", "plan", "--session", id, "--formula", kFormula, "--start", "2.0,2.0", "--json"});
  ASSERT_TRUE(plan.status.success()) << plan.err;
  auto p = nlohmann::json::parse(plan.out);
  EXPECT_EQ(p["status"], "OK");
  EXPECT_GT(p["cost"].get<double>(), 0);
  EXPECT_GE(p["waypoints"].size(), 2u);
  EXPECT_EQ(p["cells"].size(), p["states"].size());
  // Same start cell as asked: (2.0, 2.0) at 0.25 m is cell (8, 8).
  EXPECT_EQ(p["cells"][0], nlohmann::json::array({8, 8}));

  const std::string plan_path = dir_.File("plan.json", plan.out);
  const std::string svg_path = dir_.path() + "/plan.svg";
  ToolRun render = RunTool({Bin("ltlcg"), "render", "--map", ApartmentMap(), "--plan", plan_path,
                            "--formula", kFormula, "-o", svg_path});
  ASSERT_TRUE(render.status.success()) << render.err;
  std::ifstream svg(svg_path);
  std::string text((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_NE(text.find("id=\"waypoints\""), std::string::npos);
  EXPECT_NE(text.find("id=\"prop-kitchen\""), std::string::npos);

  // Errors: bad formula and unknown session are bad input (2), with a message.
  ToolRun bad = Ltlcg({"rpc", "plan", "--session", id, "--formula", "F (", "--start", "2,2"});
  EXPECT_EQ(bad.status.exit_code, 2) << bad.err;
  EXPECT_FALSE(bad.err.empty());
  ToolRun missing = Ltlcg({"session", "get", "no-such-session"});
  EXPECT_EQ(missing.status.exit_code, 2) << missing.err;
  // An unreachable server is a runtime failure (1).
  ToolRun down = RunTool({Bin("ltlcg"), "health", "--target", "127.0.0.1:1", "--timeout", "1"});
  EXPECT_EQ(down.status.exit_code, 1) << down.err;

  ToolRun deleted = Ltlcg({"session", "delete", id});
  EXPECT_TRUE(deleted.status.success()) << deleted.err;
  EXPECT_EQ(Ltlcg({"session", "get", id}).status.exit_code, 2);
}

TEST_F(RobotSim, RobotCompletesTheTask) {
  const std::string id = ApartmentSession();
  ASSERT_FALSE(id.empty());
  ToolRun robot = Robot(id, {});
  EXPECT_TRUE(robot.status.success()) << robot.status.ToString() << "\n" << robot.err;
  EXPECT_NE(robot.err.find("DONE: task accepted"), std::string::npos) << robot.err;
  EXPECT_NE(robot.err.find("remaining: F tv & G !chair"), std::string::npos) << robot.err;
  EXPECT_NE(robot.err.find("after 0 replan(s)"), std::string::npos) << robot.err;
}

TEST_F(RobotSim, AShoveOffThePathForcesAReplanAndTheTaskStillCompletes) {
  const std::string id = ApartmentSession();
  ASSERT_FALSE(id.empty());
  // Step 20: shoved from near the start (2, 2) to (1, 5), free floor 3 m off the path.
  ToolRun robot = Robot(id, {"--push", "20:1.0,5.0"});
  EXPECT_TRUE(robot.status.success()) << robot.status.ToString() << "\n" << robot.err;
  EXPECT_NE(robot.err.find("pushed to (1, 5)"), std::string::npos) << robot.err;
  EXPECT_NE(robot.err.find("replan #1 (deviation"), std::string::npos) << robot.err;
  EXPECT_NE(robot.err.find("DONE: task accepted"), std::string::npos) << robot.err;
  // The kitchen part was done before the end (the start cell is already near the tv).
  const auto kitchen = robot.err.find("remaining: F tv & G !chair");
  EXPECT_NE(kitchen, std::string::npos) << robot.err;
  EXPECT_LT(kitchen, robot.err.find("DONE"));
}

TEST_F(RobotSim, AShoveNextToAChairViolatesTheAvoidanceConstraint) {
  const std::string id = ApartmentSession();
  ASSERT_FALSE(id.empty());
  // (3.6, 3.1) is cell (14, 12), free floor 0.25 m from the chair at (14, 11) (and next to the
  // table): labelled chair.
  ToolRun robot = Robot(id, {"--push", "5:3.6,3.1"});
  EXPECT_EQ(robot.status.exit_code, 1) << robot.status.ToString() << "\n" << robot.err;
  EXPECT_NE(robot.err.find("VIOLATED at (14,12)"), std::string::npos) << robot.err;
  EXPECT_NE(robot.err.find("chair"), std::string::npos) << robot.err;
  EXPECT_EQ(robot.err.find("DONE"), std::string::npos) << robot.err;
}

// Without --sim, ltlcg-robot is driven through pipes as a real robot stack would drive it:
// odometry lines "t x y yaw" in, one "v w" command per line out (support/stdin_robot.py closes
// the loop with its own unicycle). The task completes over that protocol too.
TEST_F(RobotSim, RobotStackOnStdinStdoutCompletesTheTask) {
  const std::string id = ApartmentSession();
  ASSERT_FALSE(id.empty());
  ToolRun robot =
      RunTool({"/usr/bin/python3",
               std::string(LTLCG_SOURCE_DIR) + "/tests/integration/support/stdin_robot.py", "2.0",
               "2.0", Bin("ltlcg-robot"), "--target", target_, "--session", id, "--formula",
               kFormula, "--connectivity", "4"},
              120s);
  EXPECT_TRUE(robot.status.success()) << robot.status.ToString() << "\n" << robot.err;
  EXPECT_NE(robot.err.find("DONE: task accepted"), std::string::npos) << robot.err;
  // stdin_robot.py ends with "stdin_robot: N commands".
  const size_t at = robot.err.find("stdin_robot: ");
  ASSERT_NE(at, std::string::npos) << robot.err;
  int commands = 0;
  ASSERT_EQ(std::sscanf(robot.err.c_str() + at, "stdin_robot: %d commands", &commands), 1)
      << robot.err;
  EXPECT_GT(commands, 20);  // it drove there on the commands, not in one jump
}

// The server crashes while the robot is on its way and comes back on the same address with the
// same --session_dir: the robot waits for it and resumes the task with what was left (the
// kitchen already done), from where it is, and the task completes.
TEST_F(RobotSim, RobotResumesTheTaskAfterTheServerIsKilledAndRestarted) {
  const std::string id = ApartmentSession();
  ASSERT_FALSE(id.empty());
  auto robot = StartPacedRobot(id);
  ASSERT_NE(robot, nullptr);
  // Kill the server once the robot reports the kitchen done.
  ASSERT_TRUE(RobotSays(*robot, "kitchen], remaining"));
  server_->KillAndRestartOnSamePort();
  ASSERT_TRUE(server_->ok());

  const auto st = robot->Wait(120s);
  ASSERT_TRUE(st.has_value()) << robot->ReadStderr();
  const std::string err = robot->ReadStderr();
  EXPECT_TRUE(st->success()) << st->ToString() << "\n" << err;
  EXPECT_NE(err.find("lost the server (UNAVAILABLE"), std::string::npos) << err;
  // It resumed with what was left: the TV, still avoiding the chairs; not the kitchen again.
  const std::size_t resumed = err.find("resuming with ");
  ASSERT_NE(resumed, std::string::npos) << err;
  const std::string with = err.substr(resumed, err.find('\n', resumed) - resumed);
  EXPECT_NE(with.find("tv"), std::string::npos) << with;
  EXPECT_NE(with.find("chair"), std::string::npos) << with;
  EXPECT_EQ(with.find("kitchen"), std::string::npos) << with;
  EXPECT_NE(err.find("DONE: task accepted", resumed), std::string::npos) << err;
  // The restarted server ran the resumed Execute to its verdict.
  EXPECT_NE(server_->process().ReadStderr().find(R"("outcome":"done")"), std::string::npos);
}

// A server stopped on purpose (SIGTERM, as a rolling restart does) does not keep the robot's
// stream for its whole grace period (10 s here, the default): it hands the task back at the
// next odometry, exits, and the robot resumes on the server that comes back.
TEST_F(RobotSim, AServerStoppingHandsTheTaskBackAtOnceAndTheRobotResumes) {
  const std::string id = ApartmentSession();
  ASSERT_FALSE(id.empty());
  auto robot = StartPacedRobot(id);
  ASSERT_NE(robot, nullptr);
  ASSERT_TRUE(RobotSays(*robot, "kitchen], remaining"));
  const int port = server_->port();
  const auto stopping = std::chrono::steady_clock::now();
  server_->process().Signal(SIGTERM);
  const auto stopped = server_->process().Wait(20s);
  ASSERT_TRUE(stopped.has_value()) << server_->process().ReadStderr();
  EXPECT_EQ(stopped->exit_code, 0) << server_->process().ReadStderr();
  EXPECT_LT(std::chrono::steady_clock::now() - stopping, 5s) << "held for the grace period";
  EXPECT_NE(server_->process().ReadStderr().find(R"("outcome":"handed_over")"), std::string::npos)
      << server_->process().ReadStderr();
  server_->Start(port);  // same address, same --session_dir
  ASSERT_TRUE(server_->ok());

  const auto st = robot->Wait(120s);
  ASSERT_TRUE(st.has_value()) << robot->ReadStderr();
  const std::string err = robot->ReadStderr();
  EXPECT_TRUE(st->success()) << st->ToString() << "\n" << err;
  EXPECT_NE(err.find("lost the server (UNAVAILABLE: the server is shutting down"),
            std::string::npos)
      << err;
  const std::size_t resumed = err.find("resuming with ");
  ASSERT_NE(resumed, std::string::npos) << err;
  const std::string with = err.substr(resumed, err.find('\n', resumed) - resumed);
  EXPECT_EQ(with.find("kitchen"), std::string::npos) << with;
  EXPECT_NE(err.find("DONE: task accepted", resumed), std::string::npos) << err;
}

// A server that dies for good: the robot waits --reconnect seconds for it, not its whole
// --timeout (which bounds the task), and says so.
TEST_F(RobotSim, RobotGivesUpOnAServerThatDoesNotComeBack) {
  const std::string id = ApartmentSession();
  ASSERT_FALSE(id.empty());
  auto robot = StartPacedRobot(id, {"--reconnect", "1"});
  ASSERT_NE(robot, nullptr);
  ASSERT_TRUE(RobotSays(*robot, "plan for "));
  server_->Kill();
  const auto killed = std::chrono::steady_clock::now();
  // Well under the default --timeout of 120 s that the stream's deadline also covers.
  const auto st = robot->Wait(60s);
  ASSERT_TRUE(st.has_value()) << "still waiting after 60 s: " << robot->ReadStderr();
  EXPECT_LT(std::chrono::steady_clock::now() - killed, 30s);
  const std::string err = robot->ReadStderr();
  EXPECT_EQ(st->exit_code, 1) << st->ToString() << "\n" << err;
  EXPECT_NE(err.find("lost the server (UNAVAILABLE"), std::string::npos) << err;
  EXPECT_NE(err.find(target_ + " did not come back within 1 s"), std::string::npos) << err;
}

// A robot that boots before its server waits for it (up to --reconnect) and then does its
// task; with no server at all it gives up after that window, saying so.
TEST_F(RobotSim, RobotStartedBeforeItsServerWaitsForIt) {
  const std::string id = ApartmentSession();
  ASSERT_FALSE(id.empty());
  const int port = server_->port();
  server_->Kill();

  ToolRun alone = Robot(id, {"--reconnect", "1"});
  EXPECT_EQ(alone.status.exit_code, 1) << alone.err;
  EXPECT_NE(alone.err.find("no server at " + target_ + " within 1 s"), std::string::npos)
      << alone.err;

  auto started = testing::Process::Start({RobotArgs(id, {})});
  ASSERT_TRUE(started.ok()) << started.status();
  std::unique_ptr<testing::Process> robot = *std::move(started);
  std::this_thread::sleep_for(1s);
  EXPECT_TRUE(robot->running()) << "it did not wait: " << robot->ReadStderr();
  server_->Start(port);  // same address, same --session_dir
  ASSERT_TRUE(server_->ok());
  const auto st = robot->Wait(120s);
  ASSERT_TRUE(st.has_value()) << robot->ReadStderr();
  EXPECT_TRUE(st->success()) << st->ToString() << "\n" << robot->ReadStderr();
  EXPECT_NE(robot->ReadStderr().find("DONE: task accepted"), std::string::npos)
      << robot->ReadStderr();
}

TEST_F(RobotSim, BadPushIsBadInput) {
  ToolRun robot = Robot(std::string(32, 'a'), {"--push", "x:1,2"});
  EXPECT_EQ(robot.status.exit_code, 2) << robot.err;
  EXPECT_NE(robot.err.find("--push"), std::string::npos) << robot.err;
}

TEST_F(RobotSim, UnknownSessionIsBadInput) {
  ToolRun robot = Robot("no-such-session", {});
  EXPECT_EQ(robot.status.exit_code, 2) << robot.err;
  EXPECT_NE(robot.err.find("NOT_FOUND"), std::string::npos) << robot.err;
}

}  // namespace
}  // namespace ltlcg::server_test
