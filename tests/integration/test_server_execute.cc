// Execute over real gRPC with a simulated robot in the test: a follower that drives along the
// latest plan's waypoints, streaming odometry, while a reader thread collects the server's
// updates. Covers a clean run to DONE, a forced deviation that triggers a replan, a map change
// mid-run, and a run that drives through a forbidden area (VIOLATED).
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "tests/integration/support/server_fixture.h"

namespace ltlcg::server_test {
namespace {

using Stream = grpc::ClientReaderWriter<pb::ExecuteRequest, pb::ExecuteUpdate>;

struct RunResult {
  std::vector<pb::ExecuteUpdate> updates;
  grpc::Status status;
};

// Drives the robot. `disturb(step, x, y)` may move it (returns true when it did).
class Follower {
 public:
  Follower(pb::PlannerService::Stub& stub, pb::ExecuteStart start, double x, double y)
      : x_(x), y_(y) {
    ctx_.set_deadline(std::chrono::system_clock::now() + 60s);
    stream_ = stub.Execute(&ctx_);
    pb::ExecuteRequest r;
    *r.mutable_start() = start;
    stream_->Write(r);
    reader_ = std::thread([this] {
      pb::ExecuteUpdate u;
      while (stream_->Read(&u)) {
        std::lock_guard<std::mutex> lock(mu_);
        updates_.push_back(u);
        if (u.has_plan() && u.plan().waypoints_size() > 0) {
          waypoints_.clear();
          for (const auto& w : u.plan().waypoints()) waypoints_.push_back({w.x(), w.y()});
          next_ = 1;
        }
        if (u.event() == pb::EXECUTE_EVENT_DONE || u.event() == pb::EXECUTE_EVENT_VIOLATED) {
          finished_ = true;
        }
        cv_.notify_all();
      }
      std::lock_guard<std::mutex> lock(mu_);
      closed_ = true;
      cv_.notify_all();
    });
  }

  // Pure pursuit at `speed` m per pose along the latest waypoints, or towards `override`
  // when given. Returns once the task ended or `max_poses` were sent.
  template <typename Disturb>
  RunResult Drive(int max_poses, Disturb disturb, double speed = 0.2) {
    SendPose();
    {
      // Wait for the first plan before moving.
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait_for(lock, 20s, [&] { return !waypoints_.empty() || finished_ || closed_; });
    }
    for (int i = 0; i < max_poses; ++i) {
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (finished_ || closed_) break;
        if (!disturb(i, x_, y_)) Step(speed);
      }
      SendPose();
      std::this_thread::sleep_for(2ms);
    }
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait_for(lock, 10s, [&] { return finished_ || closed_; });
    }
    stream_->WritesDone();
    reader_.join();
    RunResult run;
    run.status = stream_->Finish();
    run.updates = updates_;
    return run;
  }

 private:
  void Step(double speed) {  // under mu_
    if (next_ >= waypoints_.size()) return;
    const double dx = waypoints_[next_][0] - x_, dy = waypoints_[next_][1] - y_;
    const double d = std::hypot(dx, dy);
    if (d <= speed) {
      x_ = waypoints_[next_][0];
      y_ = waypoints_[next_][1];
      ++next_;
    } else {
      x_ += speed * dx / d;
      y_ += speed * dy / d;
    }
  }
  void SendPose() {
    pb::ExecuteRequest r;
    {
      std::lock_guard<std::mutex> lock(mu_);
      r.mutable_odometry()->set_x(x_);
      r.mutable_odometry()->set_y(y_);
      r.mutable_odometry()->set_t(t_ += 0.1);
    }
    stream_->Write(r);
  }

  grpc::ClientContext ctx_;
  std::unique_ptr<Stream> stream_;
  std::thread reader_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<pb::ExecuteUpdate> updates_;
  std::vector<std::array<double, 2>> waypoints_;
  std::size_t next_ = 1;
  bool finished_ = false, closed_ = false;
  double x_, y_, t_ = 0;
};

int Count(const RunResult& run, pb::ExecuteEvent e) {
  int n = 0;
  for (const auto& u : run.updates) n += u.event() == e;
  return n;
}

pb::ExecuteStart StartFor(const std::string& session, const std::string& formula) {
  pb::ExecuteStart s;
  s.set_session_id(session);
  s.set_formula(formula);
  s.set_deviation_threshold_m(1.5);
  return s;
}

class ServerExecute : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<Server>(dir_, ServerOptions{.with_llm = false});
    ASSERT_TRUE(server_->ok());
  }
  TempDir dir_;
  std::unique_ptr<Server> server_;
};

TEST_F(ServerExecute, FollowingThePlanCompletesTheTask) {
  const std::string id = NewRoomSession(server_->stub(), RoomMap());
  Follower robot(server_->stub(), StartFor(id, "F (dock & F goal) & G !hazard"), 2.5, 2.5);
  RunResult run = robot.Drive(2000, [](int, double&, double&) { return false; });
  ASSERT_TRUE(run.status.ok()) << run.status.error_message();
  ASSERT_FALSE(run.updates.empty());
  EXPECT_EQ(run.updates.front().event(), pb::EXECUTE_EVENT_PLAN);
  EXPECT_EQ(run.updates.back().event(), pb::EXECUTE_EVENT_DONE);
  EXPECT_EQ(Count(run, pb::EXECUTE_EVENT_REPLAN), 0);
  EXPECT_GT(Count(run, pb::EXECUTE_EVENT_PROGRESS), 10);
  const auto& last = run.updates.back().progress();
  EXPECT_EQ(last.cell().col(), 17);
  EXPECT_EQ(last.cell().row(), 5);
  EXPECT_TRUE(last.accepting());
  EXPECT_EQ(std::vector<std::string>(last.visited().begin(), last.visited().end()),
            (std::vector<std::string>{"dock", "goal"}));
  // Task progress: after the dock, only "F goal" (and the constraint) is left.
  bool saw_half_done = false;
  for (const auto& u : run.updates) {
    if (u.progress().visited_size() == 1) {
      saw_half_done = true;
      EXPECT_EQ(u.progress().remaining().find("dock"), std::string::npos)
          << u.progress().remaining();
      EXPECT_NE(u.progress().remaining().find("goal"), std::string::npos);
    }
  }
  EXPECT_TRUE(saw_half_done);
}

TEST_F(ServerExecute, ForcedDeviationTriggersAReplan) {
  const std::string id = NewRoomSession(server_->stub(), RoomMap());
  Follower robot(server_->stub(), StartFor(id, "F goal & G !hazard"), 2.5, 2.5);
  bool pushed = false;
  RunResult run = robot.Drive(3000, [&](int step, double& x, double& y) {
    if (step == 10 && !pushed) {  // a shove: 4 m sideways, onto a safe cell
      pushed = true;
      x = 4.5;
      y = 8.5;
      return true;
    }
    return false;
  });
  ASSERT_TRUE(run.status.ok()) << run.status.error_message();
  ASSERT_GE(Count(run, pb::EXECUTE_EVENT_REPLAN), 1);
  const pb::ExecuteUpdate* replan = nullptr;
  for (const auto& u : run.updates) {
    if (u.event() == pb::EXECUTE_EVENT_REPLAN && replan == nullptr) replan = &u;
  }
  EXPECT_NE(replan->reason().find("deviation"), std::string::npos) << replan->reason();
  EXPECT_EQ(replan->plan().cells(0).col(), 4);
  EXPECT_EQ(replan->plan().cells(0).row(), 8);
  EXPECT_EQ(replan->replans(), 1);
  EXPECT_EQ(run.updates.back().event(), pb::EXECUTE_EVENT_DONE);
}

TEST_F(ServerExecute, MapChangeMidRunReplansAroundTheNewObstacle) {
  const std::string id = NewRoomSession(server_->stub(), RoomMap({}));
  Follower robot(server_->stub(), StartFor(id, "F goal & G !hazard"), 2.5, 5.5);
  bool changed = false;
  RunResult run = robot.Drive(3000, [&](int step, double&, double&) {
    if (step == 5 && !changed) {
      changed = true;
      pb::UploadMapRequest up;
      up.set_session_id(id);
      up.set_grid_json(RoomMap({{12, 3}, {12, 4}, {12, 5}, {12, 6}}));
      pb::UploadMapResponse resp;
      EXPECT_TRUE(server_->stub().UploadMap(Ctx().get(), up, &resp).ok());
    }
    return false;
  });
  ASSERT_TRUE(run.status.ok()) << run.status.error_message();
  const pb::ExecuteUpdate* replan = nullptr;
  for (const auto& u : run.updates) {
    if (u.event() == pb::EXECUTE_EVENT_REPLAN && replan == nullptr) replan = &u;
  }
  ASSERT_NE(replan, nullptr);
  EXPECT_EQ(replan->reason(), "the map changed");
  for (const auto& c : replan->plan().cells()) {
    EXPECT_FALSE(c.col() == 12 && c.row() >= 3 && c.row() <= 6) << "plan crosses the new hazard";
  }
  EXPECT_EQ(run.updates.back().event(), pb::EXECUTE_EVENT_DONE);
}

TEST_F(ServerExecute, DrivingThroughTheForbiddenAreaIsAViolation) {
  const std::string id = NewRoomSession(server_->stub(), RoomMap());
  Follower robot(server_->stub(), StartFor(id, "F goal & G !hazard"), 2.5, 5.5);
  // Ignore the plan: straight east along y = 5.5, through the hazard cell (10, 5).
  RunResult run = robot.Drive(3000, [](int, double& x, double&) {
    x += 0.2;
    return true;
  });
  ASSERT_TRUE(run.status.ok()) << run.status.error_message();
  ASSERT_EQ(run.updates.back().event(), pb::EXECUTE_EVENT_VIOLATED);
  EXPECT_EQ(run.updates.back().progress().cell().col(), 10);
  EXPECT_NE(run.updates.back().reason().find("hazard"), std::string::npos)
      << run.updates.back().reason();
}

TEST_F(ServerExecute, ProtocolErrors) {
  const std::string id = NewRoomSession(server_->stub(), RoomMap());
  {
    grpc::ClientContext ctx;
    auto s = server_->stub().Execute(&ctx);
    pb::ExecuteRequest r;
    r.mutable_odometry()->set_x(1);
    s->Write(r);
    s->WritesDone();
    EXPECT_EQ(s->Finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  }
  {
    grpc::ClientContext ctx;
    auto s = server_->stub().Execute(&ctx);
    pb::ExecuteRequest r;
    *r.mutable_start() = StartFor(std::string(32, 'e'), "F goal");
    s->Write(r);
    s->WritesDone();
    EXPECT_EQ(s->Finish().error_code(), grpc::StatusCode::NOT_FOUND);
  }
  {
    grpc::ClientContext ctx;
    auto s = server_->stub().Execute(&ctx);
    pb::ExecuteRequest r;
    *r.mutable_start() = StartFor(id, "F goal");
    s->Write(r);
    r.mutable_odometry()->set_x(-5);
    s->Write(r);
    s->WritesDone();
    EXPECT_EQ(s->Finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  }
  {
    // Infeasible task: FAILED_PRECONDITION before any plan.
    grpc::ClientContext ctx;
    auto s = server_->stub().Execute(&ctx);
    pb::ExecuteRequest r;
    *r.mutable_start() = StartFor(id, "F tv");
    s->Write(r);
    r.mutable_odometry()->set_x(2.5);
    r.mutable_odometry()->set_y(2.5);
    s->Write(r);
    s->WritesDone();
    EXPECT_EQ(s->Finish().error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  }
  {
    // A resume continues a formula (an earlier stream's remaining obligation), never an
    // instruction, which could translate differently the second time.
    grpc::ClientContext ctx;
    auto s = server_->stub().Execute(&ctx);
    pb::ExecuteRequest r;
    *r.mutable_start() = StartFor(id, "F goal");
    r.mutable_start()->set_instruction("go to the goal");
    r.mutable_start()->set_resume(true);
    s->Write(r);
    s->WritesDone();
    const grpc::Status st = s->Finish();
    EXPECT_EQ(st.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_NE(st.error_message().find("resume needs the formula"), std::string::npos)
        << st.error_message();
  }
}

}  // namespace
}  // namespace ltlcg::server_test
