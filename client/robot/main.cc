// ltlcg-robot: the thin robot-side client of PlannerService.Execute.
//
//   ltlcg-robot --target ADDR [--token_file F] [--tls_ca F] --session ID
//               (--instruction TEXT | --formula F)
//               [--sim --start X,Y [--yaw RAD] [--noise SIGMA] [--seed S] [--rate HZ]
//                [--max_steps N] [--push STEP:X,Y]]
//               [--lookahead M] [--max_v V] [--max_w W] [--goal_tolerance M]
//               [--deviation M] [--connectivity 8|4] [--timeout S] [--reconnect S]
//
// It opens Execute, streams odometry and follows the plan's waypoints with pure pursuit,
// switching to every REPLAN as it arrives. Progress (task parts done, replans, violations) goes
// to stderr. --sim drives a built-in unicycle (Gaussian position noise SIGMA metres per step,
// fixed seed) in simulated time: a step every 1/HZ simulated seconds, as fast as the server
// answers; after each step that enters a new cell it waits for the server's answer to that
// cell, so replans take effect where they were computed. --push STEP:X,Y displaces the simulated
// robot to (X, Y) after step STEP (a shove: it forces a deviation, or drives the robot into a
// forbidden cell). Without --sim it reads odometry lines
// "t x y yaw" on stdin (the first one is the start of the plan) and writes one velocity command
// "v w" per line on stdout.
// A robot may start before its server: the first call waits up to --reconnect seconds for it,
// trying to connect at least once a second.
// When the stream is lost (UNAVAILABLE: the server crashed, restarted or is shutting down and
// handed the task back; or CANCELLED: the server reset it), it backs off briefly, waits up to
// --reconnect seconds (default 30; 0: give up at once) for the server and opens a new Execute
// that continues the task with what the last update said was left of it, from where the robot
// is then (ExecuteStart.resume when still in that update's cell, whose label the obligation has
// read; otherwise the new cell is read first); the server must still know the session
// (--session_dir). At most 10 resumes per run. --timeout bounds each stream (default 120 s).
// Exit: 0 when the server reports the task accepted (DONE), 1 on a violation, a server error,
// a closed stream, a server that did not come back, or the step bound; 2 on bad input.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "client/ltlcg/args.h"
#include "client/robot/pure_pursuit.h"
#include "client/robot/unicycle.h"
#include "client/rpc/channel.h"
#include "ltlcodegen/v1/planner.grpc.pb.h"

namespace ltlcg::robot {
namespace {

namespace pb = ::ltlcodegen::v1;
using Stream = grpc::ClientReaderWriter<pb::ExecuteRequest, pb::ExecuteUpdate>;

constexpr int kOk = 0, kFail = 1, kBadInput = 2;
// Streams a task may be resumed on after losing the server, so a server that keeps dying
// cannot keep a robot waiting forever.
constexpr int kMaxResumes = 10;

int BadInput(const std::string& msg) {
  std::cerr << "ltlcg-robot: " << msg << "\n";
  return kBadInput;
}

// Reads the server's updates on its own thread, so the control loop never blocks on a server
// that has nothing to say (it only answers when the robot enters a new cell).
class UpdateQueue {
 public:
  explicit UpdateQueue(Stream* stream)
      : thread_([this, stream] {
          pb::ExecuteUpdate u;
          while (stream->Read(&u)) {
            std::lock_guard<std::mutex> lock(mu_);
            queue_.push_back(u);
            ++received_;
            cv_.notify_all();
          }
          std::lock_guard<std::mutex> lock(mu_);
          ended_ = true;
          cv_.notify_all();
        }) {}
  ~UpdateQueue() { thread_.join(); }

  // Waits until more than `seen` updates arrived in total or the stream ended.
  void WaitBeyond(long seen, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, timeout, [&] { return received_ > seen || ended_; });
  }
  std::deque<pb::ExecuteUpdate> Drain() {
    std::lock_guard<std::mutex> lock(mu_);
    return std::exchange(queue_, {});
  }
  long received() {
    std::lock_guard<std::mutex> lock(mu_);
    return received_;
  }
  bool ended() {
    std::lock_guard<std::mutex> lock(mu_);
    return ended_ && queue_.empty();
  }
  // The stream has ended (updates may still wait in the queue).
  bool reader_done() {
    std::lock_guard<std::mutex> lock(mu_);
    return ended_;
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<pb::ExecuteUpdate> queue_;
  long received_ = 0;
  bool ended_ = false;
  std::thread thread_;  // last: starts after the members it uses exist
};

// Map geometry, to tell when the robot enters a new cell (the server answers only then).
struct Geometry {
  double origin_x = 0, origin_y = 0, resolution = 1;
  std::pair<long, long> CellOf(double x, double y) const {
    return {static_cast<long>(std::floor((x - origin_x) / resolution)),
            static_cast<long>(std::floor((y - origin_y) / resolution))};
  }
};

enum class Outcome { kRunning, kDone, kViolated };

// Applies one server update to the controller and reports it on stderr.
class Follower {
 public:
  explicit Follower(PursuitParams params) : pursuit_(params) {}

  Outcome Handle(const pb::ExecuteUpdate& u) {
    if (u.has_plan() &&
        (u.event() == pb::EXECUTE_EVENT_PLAN || u.event() == pb::EXECUTE_EVENT_REPLAN)) {
      std::vector<Point2> path;
      for (const auto& w : u.plan().waypoints()) path.push_back({w.x(), w.y()});
      pursuit_.SetPath(std::move(path));
      if (u.event() == pb::EXECUTE_EVENT_PLAN) {
        std::cerr << "ltlcg-robot: plan for " << u.plan().formula() << ": cost " << u.plan().cost()
                  << " m, " << u.plan().waypoints_size() << " waypoints\n";
      } else {
        std::cerr << "ltlcg-robot: replan #" << u.replans() << " (" << u.reason() << "): cost "
                  << u.plan().cost() << " m, " << u.plan().waypoints_size() << " waypoints\n";
      }
    }
    replans_ = std::max(replans_, u.replans());
    const auto& p = u.progress();
    if (u.has_progress()) {
      remaining_ = p.remaining();
      remaining_at_ = {p.cell().col(), p.cell().row()};
    }
    std::vector<std::string> visited = done_before_;
    visited.insert(visited.end(), p.visited().begin(), p.visited().end());
    if (visited != visited_) {
      visited_ = std::move(visited);
      std::cerr << "ltlcg-robot: at (" << p.cell().col() << "," << p.cell().row()
                << ") done so far: [" << absl::StrJoin(visited_, ",")
                << "], remaining: " << p.remaining() << "\n";
    }
    if (u.event() == pb::EXECUTE_EVENT_PROGRESS && !u.reason().empty()) {
      std::cerr << "ltlcg-robot: " << u.reason() << "\n";
    }
    if (u.event() == pb::EXECUTE_EVENT_DONE) {
      std::cerr << "ltlcg-robot: DONE: task accepted at (" << p.cell().col() << ","
                << p.cell().row() << ") after " << replans_ << " replan(s)\n";
      return Outcome::kDone;
    }
    if (u.event() == pb::EXECUTE_EVENT_VIOLATED) {
      std::cerr << "ltlcg-robot: VIOLATED at (" << p.cell().col() << "," << p.cell().row()
                << "): " << u.reason() << "\n";
      return Outcome::kViolated;
    }
    return Outcome::kRunning;
  }

  PurePursuit& pursuit() { return pursuit_; }
  // What the last update said is left of the task (empty before the first update): the formula
  // a resumed Execute continues with.
  const std::string& remaining() const { return remaining_; }
  // The cell that update was about: the obligation counts its label as read.
  std::pair<long, long> remaining_at() const { return remaining_at_; }
  // A new stream resumes the task: what the server reports as visited starts over, after what
  // the lost stream had reported.
  void Resumed() { done_before_ = visited_; }

 private:
  PurePursuit pursuit_;
  std::vector<std::string> visited_;      // done so far, over every stream of the task
  std::vector<std::string> done_before_;  // what the streams before this one reported
  std::string remaining_;
  std::pair<long, long> remaining_at_{0, 0};
  int replans_ = 0;
};

struct Push {
  int step = 0;
  Point2 to;
};

std::optional<Point2> ParsePoint(const std::string& text);

// "STEP:X,Y".
std::optional<Push> ParsePush(const std::string& text) {
  std::vector<std::string> parts = absl::StrSplit(text, absl::MaxSplits(':', 1));
  Push p;
  if (parts.size() != 2 || !absl::SimpleAtoi(parts[0], &p.step) || p.step < 0) return std::nullopt;
  auto to = ParsePoint(parts[1]);
  if (!to) return std::nullopt;
  p.to = *to;
  return p;
}

std::optional<Point2> ParsePoint(const std::string& text) {
  std::vector<std::string> parts = absl::StrSplit(text, ',');
  Point2 p;
  if (parts.size() != 2 || !absl::SimpleAtod(parts[0], &p.x) || !absl::SimpleAtod(parts[1], &p.y)) {
    return std::nullopt;
  }
  return p;
}

pb::ExecuteRequest Odometry(double t, const Pose2& pose) {
  pb::ExecuteRequest r;
  r.mutable_odometry()->set_t(t);
  r.mutable_odometry()->set_x(pose.x);
  r.mutable_odometry()->set_y(pose.y);
  r.mutable_odometry()->set_yaw(pose.yaw);
  return r;
}

// One odometry round: send it, wait for the server's answer if the pose entered a new cell,
// apply all updates. The answer wait is bounded: a cell boundary computed slightly differently
// by the server (floating point) must not stall the robot.
Outcome SendAndCollect(Stream* stream, UpdateQueue* updates, Follower* follower,
                       const Geometry& geometry, std::pair<long, long>* last_cell, double t,
                       const Pose2& pose) {
  const long seen = updates->received();
  stream->Write(Odometry(t, pose));
  const auto cell = geometry.CellOf(pose.x, pose.y);
  if (cell != *last_cell) {
    *last_cell = cell;
    updates->WaitBeyond(seen, std::chrono::milliseconds(2000));
  }
  for (const auto& u : updates->Drain()) {
    if (Outcome o = follower->Handle(u); o != Outcome::kRunning) return o;
  }
  return Outcome::kRunning;
}

// How the robot drives (--sim and its flags) and how long a stream may take.
struct Settings {
  bool sim = false;
  Point2 start;
  double yaw = 0, noise = 0, rate = 20;
  int seed = 1, max_steps = 20000;
  std::optional<Push> push;
  std::chrono::milliseconds timeout{120'000};
};

// The robot across Execute streams: a resumed stream picks up the simulated robot, its clock,
// its step count and the controller where the lost stream left them.
struct Drive {
  explicit Drive(const Settings& s, PursuitParams params) : follower(params) {
    if (s.sim)
      sim.emplace(Pose2{s.start.x, s.start.y, s.yaw}, UnicycleNoise{s.noise, 0},
                  static_cast<std::uint64_t>(s.seed));
  }
  Follower follower;
  std::optional<Unicycle> sim;
  double t = 0;
  int step = 0, idle = 0;
  std::optional<Pose2> pose;  // stdin mode: the last odometry line read

  // Where the robot is now, i.e. the first odometry of a resumed stream; none before any.
  std::optional<Pose2> Current() const { return sim ? std::optional<Pose2>(sim->pose()) : pose; }
};

struct StreamEnd {
  Outcome outcome = Outcome::kRunning;
  std::string failure;  // the robot's own reason to stop, if any
  grpc::Status status;
  bool server_missing = false;  // no server within `wait_for_server`: the stream was cancelled
};

// Bounds the wait of a wait-for-ready stream for its server. The call's deadline must cover
// the whole task (--timeout), so it cannot also bound the wait: opening the stream blocks
// until the call's initial metadata is sent, i.e. until the channel connects, and this cancels
// the call when that has not happened within `window`.
class ServerWait {
 public:
  ServerWait(grpc::ClientContext* ctx, std::chrono::milliseconds window)
      : thread_([this, ctx, window] {
          std::unique_lock<std::mutex> lock(mu_);
          if (cv_.wait_for(lock, window, [this] { return reached_; })) return;
          expired_ = true;
          ctx->TryCancel();
        }) {}
  ~ServerWait() { Reached(); }
  // The stream is open (or failed): stop the clock.
  void Reached() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      reached_ = true;
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  // Call after Reached().
  bool expired() const { return expired_; }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  bool reached_ = false, expired_ = false;
  std::thread thread_;  // last: starts after the members it uses exist
};

// One Execute stream from `first` to its end: the simulated robot or the odometry on stdin
// drives it until a verdict, the robot's own failure, or the stream ends. With
// `wait_for_server` > 0 the stream waits up to that long for a server that is not reachable
// yet (wait-for-ready) instead of failing at once.
StreamEnd RunStream(pb::PlannerService::Stub& stub, const client::RpcClient& client,
                    const pb::ExecuteRequest& first, const Settings& s, const Geometry& geometry,
                    std::chrono::milliseconds wait_for_server, Drive* d) {
  StreamEnd end;
  auto ctx = client.NewContext(s.timeout + wait_for_server);
  std::unique_ptr<Stream> stream;
  if (wait_for_server.count() > 0) {
    ctx->set_wait_for_ready(true);
    ServerWait wait(ctx.get(), wait_for_server);
    stream = stub.Execute(ctx.get());
    wait.Reached();
    end.server_missing = wait.expired();
  } else {
    stream = stub.Execute(ctx.get());
  }
  stream->Write(first);
  {
    UpdateQueue updates(stream.get());
    std::pair<long, long> last_cell{std::numeric_limits<long>::min(), 0};
    Outcome& outcome = end.outcome;
    if (d->sim) {
      Unicycle& robot = *d->sim;
      const double dt = 1.0 / s.rate;
      outcome = SendAndCollect(stream.get(), &updates, &d->follower, geometry, &last_cell, d->t,
                               robot.pose());
      for (; outcome == Outcome::kRunning && d->step < s.max_steps; ++d->step) {
        if (updates.ended()) break;
        const VelocityCommand cmd = d->follower.pursuit().Step(robot.pose());
        robot.Step(cmd, dt);
        if (s.push && s.push->step == d->step) {
          robot.Displace(s.push->to.x, s.push->to.y);
          std::cerr << "ltlcg-robot: pushed to (" << s.push->to.x << ", " << s.push->to.y << ")\n";
        }
        d->t += dt;
        outcome = SendAndCollect(stream.get(), &updates, &d->follower, geometry, &last_cell, d->t,
                                 robot.pose());
        // At the end of the path with no verdict: give the server a moment, then give up.
        if (outcome == Outcome::kRunning && d->follower.pursuit().goal_reached() &&
            ++d->idle > 100) {
          end.failure = "reached the end of the plan but the server did not accept the task";
          break;
        }
        std::this_thread::yield();
      }
      if (outcome == Outcome::kRunning && end.failure.empty() && !updates.ended()) {
        end.failure = absl::StrCat("no verdict after --max_steps=", s.max_steps, " steps (",
                                   s.max_steps / s.rate, " s simulated)");
      }
    } else {
      // A resumed stream starts where the robot is now.
      if (d->pose) {
        outcome = SendAndCollect(stream.get(), &updates, &d->follower, geometry, &last_cell, d->t,
                                 *d->pose);
      }
      std::string line;
      while (outcome == Outcome::kRunning && !updates.ended() && std::getline(std::cin, line)) {
        std::istringstream in(line);
        Pose2 pose;
        if (!(in >> d->t >> pose.x >> pose.y >> pose.yaw)) {
          if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
          end.failure = "bad odometry line '" + line + "' (want: t x y yaw)";
          break;
        }
        d->pose = pose;
        outcome =
            SendAndCollect(stream.get(), &updates, &d->follower, geometry, &last_cell, d->t, pose);
        const VelocityCommand cmd =
            outcome == Outcome::kRunning ? d->follower.pursuit().Step(pose) : VelocityCommand{};
        std::printf("%.4f %.4f\n", cmd.v, cmd.w);
        std::fflush(stdout);
      }
      if (outcome == Outcome::kRunning && end.failure.empty() && !updates.ended()) {
        end.failure = "odometry ended before the task was done";
      }
    }
    stream->WritesDone();
    // On our own failure, unblock the reader; a stream that ended keeps its status for Finish.
    if (outcome == Outcome::kRunning && !updates.reader_done()) ctx->TryCancel();
  }  // joins the reader
  end.status = stream->Finish();
  return end;
}

int Main(int argc, char** argv) {
  std::vector<std::string> argv_vec(argv + 1, argv + argc);
  auto args = cli::Args::Parse(
      argv_vec,
      {"target",    "token_file", "tls_ca",   "session",        "instruction", "formula",
       "start",     "yaw",        "noise",    "seed",           "rate",        "max_steps",
       "lookahead", "max_v",      "max_w",    "goal_tolerance", "deviation",   "connectivity",
       "timeout",   "push",       "reconnect"},
      {"sim"});
  if (!args.ok()) return BadInput(std::string(args.status().message()));
  auto session = args->Get("session");
  auto formula = args->Get("formula");
  auto instruction = args->Get("instruction");
  if (!session || formula.has_value() == instruction.has_value()) {
    return BadInput(
        "usage: ltlcg-robot --session ID (--formula F | --instruction TEXT) "
        "[--sim --start X,Y] [--target ADDR]");
  }
  Settings settings;
  settings.sim = args->Has("sim");
  PursuitParams params;
  double deviation = 0, timeout_s = 120, reconnect_s = 30;
  for (auto [flag, out] : std::initializer_list<std::pair<const char*, double*>>{
           {"lookahead", &params.lookahead_m},
           {"max_v", &params.max_v},
           {"max_w", &params.max_w},
           {"goal_tolerance", &params.goal_tolerance_m},
           {"yaw", &settings.yaw},
           {"noise", &settings.noise},
           {"rate", &settings.rate},
           {"deviation", &deviation},
           {"timeout", &timeout_s},
           {"reconnect", &reconnect_s}}) {
    auto v = args->GetDouble(flag, *out);
    if (!v.ok()) return BadInput(std::string(v.status().message()));
    if (!std::isfinite(*v)) return BadInput(absl::StrCat("--", flag, " must be finite"));
    *out = *v;
  }
  auto s = args->GetInt("seed", settings.seed);
  auto m = args->GetInt("max_steps", settings.max_steps);
  if (!s.ok() || !m.ok()) return BadInput("--seed and --max_steps must be integers");
  settings.seed = *s;
  settings.max_steps = *m;
  if (params.lookahead_m <= 0 || params.max_v <= 0 || params.max_w <= 0 ||
      params.goal_tolerance_m <= 0 || settings.rate <= 0 || settings.noise < 0 || deviation < 0 ||
      timeout_s <= 0 || settings.max_steps <= 0 || reconnect_s < 0) {
    return BadInput(
        "--lookahead, --max_v, --max_w, --goal_tolerance, --rate, --timeout and "
        "--max_steps must be > 0; --noise, --deviation and --reconnect >= 0");
  }
  const std::string conn = args->GetOr("connectivity", "8");
  if (conn != "8" && conn != "4") return BadInput("--connectivity must be 8 or 4");
  if (auto text = args->Get("start")) {
    auto start = ParsePoint(*text);
    if (!start) return BadInput("--start must be X,Y in metres, got '" + *text + "'");
    settings.start = *start;
  } else if (settings.sim) {
    return BadInput("--sim needs --start X,Y");
  }
  if (auto text = args->Get("push")) {
    settings.push = ParsePush(*text);
    if (!settings.push || !std::isfinite(settings.push->to.x) ||
        !std::isfinite(settings.push->to.y)) {
      return BadInput("--push must be STEP:X,Y (step >= 0, metres), got '" + *text + "'");
    }
    if (!settings.sim) return BadInput("--push needs --sim");
  }

  client::ChannelOptions options;
  options.target = args->GetOr("target", options.target);
  options.token_file = args->GetOr("token_file", "");
  options.tls_ca = args->GetOr("tls_ca", "");
  options.max_reconnect_backoff = std::chrono::seconds(1);
  auto client = client::RpcClient::Create(options);
  if (!client.ok()) return BadInput(std::string(client.status().message()));
  auto stub = pb::PlannerService::NewStub(client->channel());
  settings.timeout = std::chrono::milliseconds(static_cast<std::int64_t>(timeout_s * 1000));
  const auto reconnect_window =
      std::chrono::milliseconds(static_cast<std::int64_t>(reconnect_s * 1000));

  // The map geometry tells the loop when the robot enters a new cell.
  Geometry geometry;
  {
    pb::GetSessionRequest req;
    req.set_session_id(*session);
    pb::Session resp;
    // A robot may boot before its server: wait for it up to --reconnect (0: fail at once).
    auto ctx = client->NewContext(reconnect_s > 0 ? reconnect_window : settings.timeout);
    ctx->set_wait_for_ready(reconnect_s > 0);
    grpc::Status st = stub->GetSession(ctx.get(), req, &resp);
    if (st.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED && reconnect_s > 0) {
      std::cerr << "ltlcg-robot: no server at " << options.target << " within " << reconnect_s
                << " s (--reconnect)\n";
      return kFail;
    }
    if (!st.ok()) {
      std::cerr << "ltlcg-robot: " << options.target << ": " << client::FromGrpc(st).ToString()
                << "\n";
      return st.error_code() == grpc::StatusCode::NOT_FOUND ? kBadInput : kFail;
    }
    if (!resp.has_map()) {
      std::cerr << "ltlcg-robot: session " << *session << " has no map yet\n";
      return kFail;
    }
    geometry = {resp.map().origin_x(), resp.map().origin_y(), resp.map().resolution()};
  }

  Drive drive(settings, params);

  pb::ExecuteRequest first;
  first.mutable_start()->set_session_id(*session);
  if (formula) first.mutable_start()->set_formula(*formula);
  if (instruction) first.mutable_start()->set_instruction(*instruction);
  first.mutable_start()->mutable_options()->set_connectivity(conn == "8" ? pb::CONNECTIVITY_8
                                                                         : pb::CONNECTIVITY_4);
  first.mutable_start()->set_deviation_threshold_m(deviation);

  std::chrono::milliseconds wait_for_server{0};  // after losing the server: --reconnect
  for (int resumes = 0;; ++resumes) {
    const StreamEnd end =
        RunStream(*stub, *client, first, settings, geometry, wait_for_server, &drive);
    if (end.outcome == Outcome::kDone) return kOk;
    if (end.outcome == Outcome::kViolated) return kFail;
    if (!end.failure.empty()) {
      std::cerr << "ltlcg-robot: " << end.failure << "\n";
      return kFail;
    }
    const grpc::Status& st = end.status;
    if (end.server_missing) {
      std::cerr << "ltlcg-robot: " << options.target << " did not come back within " << reconnect_s
                << " s\n";
      return kFail;
    }
    // This robot cancels a stream only on its own failure (handled above) or in ServerWait, so
    // a CANCELLED stream was reset by the server: one that is shutting down resets a call that
    // reached it just before it stopped accepting calls.
    const bool lost = st.error_code() == grpc::StatusCode::UNAVAILABLE ||
                      st.error_code() == grpc::StatusCode::CANCELLED;
    if (lost && reconnect_s > 0 && resumes < kMaxResumes) {
      // The server went away mid-task (a crash or a restart): the next stream waits for it,
      // then continues with what the last update said is left, from where the robot is now.
      std::cerr << "ltlcg-robot: lost the server (" << client::FromGrpc(st).ToString()
                << "); waiting up to " << reconnect_s << " s for it\n";
      // Backing off keeps a server that is still shutting down from using up the resumes.
      std::this_thread::sleep_for(std::chrono::milliseconds(std::min(50L << resumes, 2000L)));
      wait_for_server = reconnect_window;
      if (!drive.follower.remaining().empty()) {
        // Still in the cell of the last update: its label is read already (resume). Moved on
        // since: the new cell is the next one to read, as a fresh start reads it.
        const auto here = drive.Current();
        const bool same_cell =
            here && geometry.CellOf(here->x, here->y) == drive.follower.remaining_at();
        first.mutable_start()->set_formula(drive.follower.remaining());
        first.mutable_start()->set_resume(same_cell);
        drive.follower.Resumed();
        std::cerr << "ltlcg-robot: resuming with " << drive.follower.remaining()
                  << (same_cell ? "" : " (from the next cell)") << "\n";
      }  // else no update arrived yet: the same request again
      continue;
    }
    if (!st.ok()) {
      std::cerr << "ltlcg-robot: " << options.target << ": " << client::FromGrpc(st).ToString()
                << "\n";
      if (st.error_code() == grpc::StatusCode::INVALID_ARGUMENT ||
          st.error_code() == grpc::StatusCode::NOT_FOUND) {
        return kBadInput;
      }
    } else {
      std::cerr << "ltlcg-robot: the server ended the stream without a verdict\n";
    }
    return kFail;
  }
}

}  // namespace
}  // namespace ltlcg::robot

int main(int argc, char** argv) { return ltlcg::robot::Main(argc, argv); }
