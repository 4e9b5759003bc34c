// ltlcg loadtest: a bounded load generator for ltlcg-server on this machine.
//
//   ltlcg loadtest --target ADDR --clients N --duration S
//                  [--mix plan:70,translate:20,upload:10] [--requests MAX] [--sessions K]
//                  [--connections C] [--timeout SECONDS] [--seed S]
//                  [--token_file F] [--tls_ca F] [--json]
//
// It refuses targets that are not loopback (exit 2): it is a measuring tool, not a way to
// flood someone else's server. Set-up creates K sessions of its own ("loadtest-<pid>-<i>")
// with generated sample maps (a 48 x 32 apartment: hallway, kitchen, living room, dining room,
// bedroom; loadtest.h), then N client threads spread over C connections issue RPCs back to
// back, each picking an operation by the mix weights, until S seconds have passed or MAX
// RPCs were issued, whichever comes first; the sessions it created are deleted at the end.
//
//   plan       Plan of a sample formula from the hallway in a random own session
//   translate  Translate of a sample instruction on a random own session's map; each
//              instruction carries a request tag so the server's translation cache never
//              answers it and every translation reaches the LLM (for the mock LLM:
//              tests/data/loadtest_mock_fixtures.jsonl)
//   upload     UploadMap of a new sample-map variant into a random own session
//   session    a session flood: CreateSession + UploadMap, kept until the end
//
// Report: throughput, per RPC the calls, errors, rate and p50/p95/p99/max latency (of the calls
// that returned OK, nearest rank), and every non-OK outcome by RPC and code with a message
// sample; a translation that returns OK with a failed TranslationStatus counts as an error
// under that status. Per connection it reports its clients' calls and errors (with the times of
// the first and last), how often its channel lost the connection and failed to reconnect, and
// over the run the errors in each second, so that a client-side burst on one connection can be
// told from errors the server returned. --json prints one object instead of the table. Exit 0
// when every call succeeded, 1 when any failed (or set-up did), 2 on bad input.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "client/ltlcg/args.h"
#include "client/ltlcg/command_registry.h"
#include "client/ltlcg/loadtest.h"
#include "client/rpc/channel.h"
#include "ltlcodegen/v1/planner.grpc.pb.h"
#include "nlohmann/json.hpp"

namespace ltlcg::cli {
namespace {

namespace pb = ::ltlcodegen::v1;
using client::RpcClient;
using loadtest::Op;
using Clock = std::chrono::steady_clock;

constexpr char kName[] = "loadtest";
constexpr int kMaxClients = 1024;
constexpr double kMaxDurationS = 3600;
constexpr double kSafetyMarginM = 0.25;
constexpr std::size_t kMaxLostTimes = 16;  // per connection, in the report

int BadInput(const std::string& problem) {
  std::cerr << "ltlcg " << kName << ": " << problem << "\n";
  return kExitBadInput;
}

struct Settings {
  std::string target;
  int clients = 8;
  double duration_s = 10;
  loadtest::Mix mix{};
  std::string mix_text;
  std::int64_t max_requests = 1'000'000;
  int sessions = 0;
  int connections = 0;
  std::chrono::milliseconds timeout{30'000};
  std::uint64_t seed = 1;
  bool json = false;
};

// Outcomes of one operation (one worker's, or merged).
struct OpStats {
  std::int64_t calls = 0;
  std::int64_t ok = 0;
  std::vector<double> latencies_ms;  // of the OK calls
};

struct ErrorStats {
  std::int64_t count = 0;
  std::string sample;  // the first message seen
};

// How many errors, and when the first and the last happened (seconds since the run started):
// a burst on one connection and errors spread over the run point at different causes.
struct ErrorSpan {
  std::int64_t count = 0;
  double first_s = 0, last_s = 0;

  void Add(double at_s) {
    if (count++ == 0 || at_s < first_s) first_s = at_s;
    last_s = std::max(last_s, at_s);
  }
  void Merge(const ErrorSpan& other) {
    if (other.count == 0) return;
    if (count == 0 || other.first_s < first_s) first_s = other.first_s;
    last_s = std::max(last_s, other.last_s);
    count += other.count;
  }
};

// The same over the whole run, with the errors of each second.
struct ErrorTimes {
  ErrorSpan span;
  std::map<int, std::int64_t> per_second;  // only seconds with errors

  void Add(double at_s) {
    span.Add(at_s);
    ++per_second[static_cast<int>(at_s)];
  }
  void Merge(const ErrorTimes& other) {
    span.Merge(other.span);
    for (const auto& [second, n] : other.per_second) per_second[second] += n;
  }
};

struct Stats {
  std::array<OpStats, loadtest::kNumOps> ops;
  // (operation, code name) -> count and sample.
  std::map<std::pair<int, std::string>, ErrorStats> errors;
  ErrorTimes times;

  void Error(Op op, const std::string& code, const std::string& message, double at_s) {
    ErrorStats& e = errors[{static_cast<int>(op), code}];
    if (e.count++ == 0) e.sample = message;
    times.Add(at_s);
  }
  void Merge(Stats& other) {
    for (int i = 0; i < loadtest::kNumOps; ++i) {
      ops[i].calls += other.ops[i].calls;
      ops[i].ok += other.ops[i].ok;
      ops[i].latencies_ms.insert(ops[i].latencies_ms.end(), other.ops[i].latencies_ms.begin(),
                                 other.ops[i].latencies_ms.end());
    }
    for (auto& [key, e] : other.errors) {
      ErrorStats& mine = errors[key];
      if (mine.count == 0) mine.sample = e.sample;
      mine.count += e.count;
    }
    times.Merge(other.times);
  }
};

// One connection over the run: its clients' calls and errors, and what its channel's
// connectivity state did. A lost connection fails its clients' calls at once while gRPC backs
// off between reconnects (the calls are not wait-for-ready), which shows here as errors on
// one connection only, next to `lost` and `connect_failures`.
struct ConnectionReport {
  int clients = 0;
  std::int64_t calls = 0;
  ErrorSpan errors;
  int lost = 0;              // times its state left READY
  int connect_failures = 0;  // times it entered TRANSIENT_FAILURE
  std::vector<double> lost_at_s;
};

std::string CodeName(grpc::StatusCode code) {
  return absl::StatusCodeToString(static_cast<absl::StatusCode>(code));
}

// Everything the workers share.
class LoadTest {
 public:
  explicit LoadTest(Settings settings) : s_(std::move(settings)) {}

  // Opens the connections and creates the sessions; exit code on failure.
  int SetUp(const client::ChannelOptions& base) {
    for (int i = 0; i < s_.connections; ++i) {
      client::ChannelOptions options = base;
      options.private_connection = true;
      auto c = RpcClient::Create(options);
      if (!c.ok()) return BadInput(std::string(c.status().message()));
      stubs_.push_back(pb::PlannerService::NewStub(c->channel()));
      clients_.push_back(*std::move(c));
    }
    const auto t0 = Clock::now();
    for (int i = 0; i < s_.sessions; ++i) {
      std::string id;
      grpc::Status st = CreateWithMap(0, absl::StrCat("loadtest-", getpid(), "-", i),
                                      static_cast<std::uint32_t>(i), &id);
      if (!st.ok()) {
        std::cerr << "ltlcg " << kName << ": set-up of session " << i << " on " << s_.target << ": "
                  << CodeName(st.error_code()) << ": " << st.error_message() << "\n";
        CleanUp();
        return kExitFailure;
      }
      own_sessions_.push_back(id);
    }
    setup_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return kExitOk;
  }

  void Run() {
    std::vector<Stats> per_worker(s_.clients);
    std::vector<std::thread> workers;
    start_ = Clock::now();
    deadline_ = start_ + std::chrono::microseconds(static_cast<std::int64_t>(s_.duration_s * 1e6));
    connections_.assign(clients_.size(), {});
    std::vector<std::thread> watchers;
    for (std::size_t c = 0; c < clients_.size(); ++c) {
      watchers.emplace_back([this, c] { Watch(*clients_[c].channel(), &connections_[c]); });
    }
    for (int w = 0; w < s_.clients; ++w) {
      workers.emplace_back([this, w, &per_worker] { Work(w, &per_worker[w]); });
    }
    for (auto& t : workers) t.join();
    workers_done_.store(true);
    for (auto& t : watchers) t.join();
    elapsed_s_ = SinceStart();
    for (int w = 0; w < s_.clients; ++w) {
      ConnectionReport& c = connections_[ConnectionOf(w)];
      ++c.clients;
      for (const OpStats& o : per_worker[w].ops) c.calls += o.calls;
      c.errors.Merge(per_worker[w].times.span);
      stats_.Merge(per_worker[w]);
    }
  }

  // Deletes every session this run created.
  void CleanUp() {
    std::vector<std::string> ids = own_sessions_;
    ids.insert(ids.end(), flood_sessions_.begin(), flood_sessions_.end());
    for (std::size_t i = 0; i < ids.size(); ++i) {
      pb::DeleteSessionRequest req;
      req.set_session_id(ids[i]);
      pb::DeleteSessionResponse resp;
      auto ctx = clients_[i % clients_.size()].NewContext(s_.timeout);
      grpc::Status st = stubs_[i % stubs_.size()]->DeleteSession(ctx.get(), req, &resp);
      if (!st.ok() && st.error_code() != grpc::StatusCode::NOT_FOUND) ++cleanup_failures_;
    }
    own_sessions_.clear();
    flood_sessions_.clear();
  }

  int Report() const {
    std::int64_t total = 0, failed = 0;
    for (const auto& op : stats_.ops) total += op.calls;
    for (const auto& [key, e] : stats_.errors) failed += e.count;
    if (s_.json) {
      std::cout << Json(total, failed).dump() << "\n";
    } else {
      PrintTable(total, failed);
    }
    return failed == 0 && cleanup_failures_ == 0 ? kExitOk : kExitFailure;
  }

 private:
  double SinceStart() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  std::size_t ConnectionOf(int worker) const {
    return static_cast<std::size_t>(worker) % stubs_.size();
  }

  // Follows one channel's connectivity state until the workers are done, one wait per change
  // (states passed through between two waits are not seen); waits end every 100 ms to notice
  // the end of a run that --requests cut short.
  void Watch(grpc::Channel& channel, ConnectionReport* report) {
    grpc_connectivity_state state = channel.GetState(/*try_to_connect=*/false);
    while (!workers_done_.load()) {
      const auto until = std::chrono::system_clock::now() + std::chrono::milliseconds(100);
      if (!channel.WaitForStateChange(state, until)) continue;
      const grpc_connectivity_state next = channel.GetState(false);
      if (state == GRPC_CHANNEL_READY && next != GRPC_CHANNEL_READY) {
        ++report->lost;
        if (report->lost_at_s.size() < kMaxLostTimes) report->lost_at_s.push_back(SinceStart());
      }
      if (next == GRPC_CHANNEL_TRANSIENT_FAILURE) ++report->connect_failures;
      state = next;
    }
  }

  void Work(int worker, Stats* stats) {
    std::mt19937_64 rng(s_.seed * 1'000'003 + static_cast<std::uint64_t>(worker));
    const int total_weight = loadtest::TotalWeight(s_.mix);
    const std::size_t conn = ConnectionOf(worker);
    while (Clock::now() < deadline_) {
      const std::int64_t seq = issued_.fetch_add(1);
      if (seq >= s_.max_requests) break;
      const Op op = loadtest::PickOp(s_.mix, static_cast<int>(rng() % total_weight));
      OpStats& o = stats->ops[static_cast<int>(op)];
      ++o.calls;
      const auto t0 = Clock::now();
      const bool ok = Issue(op, conn, seq, rng, stats);
      if (ok) {
        ++o.ok;
        o.latencies_ms.push_back(
            std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      }
    }
  }

  const std::string& RandomSession(std::mt19937_64& rng) const {
    return own_sessions_[rng() % own_sessions_.size()];
  }

  pb::Pose StartPose() const {
    pb::Pose pose;
    const auto start = loadtest::SampleStart();
    pose.mutable_cell()->set_col(start[0]);
    pose.mutable_cell()->set_row(start[1]);
    return pose;
  }

  grpc::Status Upload(std::size_t conn, const std::string& session, std::uint32_t variant) {
    pb::UploadMapRequest req;
    req.set_session_id(session);
    req.set_grid_json(loadtest::SampleMapJson(variant));
    pb::UploadMapResponse resp;
    auto ctx = clients_[conn].NewContext(s_.timeout);
    return stubs_[conn]->UploadMap(ctx.get(), req, &resp);
  }

  grpc::Status CreateWithMap(std::size_t conn, const std::string& name, std::uint32_t variant,
                             std::string* id) {
    pb::CreateSessionRequest req;
    req.set_name(name);
    req.set_safety_margin_m(kSafetyMarginM);
    pb::Session session;
    auto ctx = clients_[conn].NewContext(s_.timeout);
    grpc::Status st = stubs_[conn]->CreateSession(ctx.get(), req, &session);
    if (!st.ok()) return st;
    *id = session.session_id();
    return Upload(conn, *id, variant);
  }

  // One RPC; false (with the outcome recorded in `stats`) when it did not succeed.
  bool Issue(Op op, std::size_t conn, std::int64_t seq, std::mt19937_64& rng, Stats* stats) {
    grpc::Status st;
    switch (op) {
      case Op::kPlan: {
        pb::PlanRequest req;
        req.set_session_id(RandomSession(rng));
        const auto& formulas = loadtest::SampleFormulas();
        req.set_formula(formulas[rng() % formulas.size()]);
        *req.mutable_start() = StartPose();
        pb::PlanResponse resp;
        auto ctx = clients_[conn].NewContext(s_.timeout);
        st = stubs_[conn]->Plan(ctx.get(), req, &resp);
        break;
      }
      case Op::kTranslate: {
        pb::TranslateRequest req;
        req.set_session_id(RandomSession(rng));
        const auto& instructions = loadtest::SampleInstructions();
        req.set_instruction(absl::StrCat(instructions[rng() % instructions.size()], " (load test ",
                                         getpid(), " request ", seq, ")"));
        *req.mutable_start() = StartPose();
        pb::TranslateResponse resp;
        auto ctx = clients_[conn].NewContext(s_.timeout);
        st = stubs_[conn]->Translate(ctx.get(), req, &resp);
        if (st.ok() && resp.status() != pb::TRANSLATION_STATUS_OK) {
          stats->Error(op, pb::TranslationStatus_Name(resp.status()), resp.message(), SinceStart());
          return false;
        }
        break;
      }
      case Op::kUpload:
        st = Upload(conn, RandomSession(rng), static_cast<std::uint32_t>(rng() % 1000));
        break;
      case Op::kSession: {
        std::string id;
        st = CreateWithMap(conn, absl::StrCat("loadtest-", getpid(), "-flood-", seq),
                           static_cast<std::uint32_t>(seq), &id);
        if (!id.empty()) {
          std::lock_guard<std::mutex> lock(flood_mu_);
          flood_sessions_.push_back(id);
        }
        break;
      }
    }
    if (!st.ok()) {
      stats->Error(op, CodeName(st.error_code()), st.error_message(), SinceStart());
      return false;
    }
    return true;
  }

  struct Row {
    std::string rpc;
    std::int64_t calls, ok;
    double rate, p50, p95, p99, max, mean;
  };

  std::vector<Row> Rows() const {
    std::vector<Row> rows;
    for (int i = 0; i < loadtest::kNumOps; ++i) {
      OpStats o = stats_.ops[i];  // a copy: Percentile sorts
      if (o.calls == 0) continue;
      double sum = 0;
      for (double v : o.latencies_ms) sum += v;
      rows.push_back({std::string(loadtest::RpcName(static_cast<Op>(i))), o.calls, o.ok,
                      o.ok / elapsed_s_, loadtest::Percentile(o.latencies_ms, 50),
                      loadtest::Percentile(o.latencies_ms, 95),
                      loadtest::Percentile(o.latencies_ms, 99),
                      o.latencies_ms.empty() ? 0 : o.latencies_ms.back(),
                      o.latencies_ms.empty() ? 0 : sum / o.latencies_ms.size()});
    }
    return rows;
  }

  nlohmann::ordered_json Json(std::int64_t total, std::int64_t failed) const {
    nlohmann::ordered_json j;
    j["target"] = s_.target;
    j["clients"] = s_.clients;
    j["connections"] = s_.connections;
    j["sessions"] = s_.sessions;
    j["duration_s"] = s_.duration_s;
    j["max_requests"] = s_.max_requests;
    j["mix"] = nlohmann::ordered_json::object();
    for (int i = 0; i < loadtest::kNumOps; ++i) {
      if (s_.mix[i] > 0) j["mix"][std::string(loadtest::OpName(static_cast<Op>(i)))] = s_.mix[i];
    }
    j["setup_ms"] = setup_ms_;
    j["elapsed_s"] = elapsed_s_;
    j["requests"] = total;
    j["errors"] = failed;
    j["throughput_rps"] = (total - failed) / elapsed_s_;
    j["rpcs"] = nlohmann::ordered_json::object();
    for (const Row& r : Rows()) {
      j["rpcs"][r.rpc] = {
          {"calls", r.calls},
          {"ok", r.ok},
          {"errors", r.calls - r.ok},
          {"throughput_rps", r.rate},
          {"latency_ms",
           {{"p50", r.p50}, {"p95", r.p95}, {"p99", r.p99}, {"max", r.max}, {"mean", r.mean}}}};
    }
    j["error_details"] = nlohmann::ordered_json::array();
    for (const auto& [key, e] : stats_.errors) {
      j["error_details"].push_back(
          {{"rpc", std::string(loadtest::RpcName(static_cast<Op>(key.first)))},
           {"code", key.second},
           {"count", e.count},
           {"message", e.sample}});
    }
    j["errors_per_second"] = nlohmann::ordered_json::object();
    for (const auto& [second, n] : stats_.times.per_second) {
      j["errors_per_second"][std::to_string(second)] = n;
    }
    j["per_connection"] = nlohmann::ordered_json::array();
    for (const ConnectionReport& c : connections_) {
      nlohmann::ordered_json e = {
          {"clients", c.clients},     {"calls", c.calls},
          {"errors", c.errors.count}, {"lost", c.lost},
          {"lost_at_s", c.lost_at_s}, {"connect_failures", c.connect_failures}};
      if (c.errors.count > 0) {
        e["first_error_s"] = c.errors.first_s;
        e["last_error_s"] = c.errors.last_s;
      }
      j["per_connection"].push_back(std::move(e));
    }
    j["cleanup_failures"] = cleanup_failures_;
    return j;
  }

  void PrintTable(std::int64_t total, std::int64_t failed) const {
    std::string mix;
    for (int i = 0; i < loadtest::kNumOps; ++i) {
      if (s_.mix[i] == 0) continue;
      absl::StrAppend(&mix, mix.empty() ? "" : ",", loadtest::OpName(static_cast<Op>(i)), ":",
                      s_.mix[i]);
    }
    std::cout << absl::StrFormat(
        "loadtest %s: %d clients on %d connections, %d sessions, mix %s, %.1f s "
        "(limit %.1f s / %d requests)\n",
        s_.target, s_.clients, s_.connections, s_.sessions, mix, elapsed_s_, s_.duration_s,
        s_.max_requests);
    std::cout << absl::StrFormat("%-24s %9s %9s %10s %9s %9s %9s %9s\n", "rpc", "calls", "errors",
                                 "ok/s", "p50 ms", "p95 ms", "p99 ms", "max ms");
    for (const Row& r : Rows()) {
      std::cout << absl::StrFormat("%-24s %9d %9d %10.1f %9.2f %9.2f %9.2f %9.2f\n", r.rpc, r.calls,
                                   r.calls - r.ok, r.rate, r.p50, r.p95, r.p99, r.max);
    }
    std::cout << absl::StrFormat("%-24s %9d %9d %10.1f\n", "total", total, failed,
                                 (total - failed) / elapsed_s_);
    if (stats_.errors.empty()) {
      std::cout << "no errors\n";
    } else {
      std::cout << "errors:\n";
      for (const auto& [key, e] : stats_.errors) {
        std::cout << absl::StrFormat("  %s %s x%d: %s\n",
                                     loadtest::RpcName(static_cast<Op>(key.first)), key.second,
                                     e.count, e.sample);
      }
    }
    bool troubled_header = false;
    for (std::size_t i = 0; i < connections_.size(); ++i) {
      const ConnectionReport& c = connections_[i];
      if (c.errors.count == 0 && c.lost == 0 && c.connect_failures == 0) continue;
      if (!std::exchange(troubled_header, true)) std::cout << "connections with trouble:\n";
      std::cout << absl::StrFormat("  connection %d (%d clients): %d calls, %d errors", i,
                                   c.clients, c.calls, c.errors.count);
      if (c.errors.count > 0) {
        std::cout << absl::StrFormat(" from %.1f s to %.1f s", c.errors.first_s, c.errors.last_s);
      }
      std::cout << absl::StrFormat("; lost %d times, %d failed connects\n", c.lost,
                                   c.connect_failures);
    }
    if (cleanup_failures_ > 0) {
      std::cout << cleanup_failures_ << " of its sessions could not be deleted\n";
    }
  }

  Settings s_;
  std::vector<RpcClient> clients_;
  std::vector<std::unique_ptr<pb::PlannerService::Stub>> stubs_;
  std::vector<std::string> own_sessions_;
  std::mutex flood_mu_;
  std::vector<std::string> flood_sessions_;
  std::atomic<std::int64_t> issued_{0};
  std::atomic<bool> workers_done_{false};
  Clock::time_point start_, deadline_;
  double setup_ms_ = 0, elapsed_s_ = 0;
  Stats stats_;
  std::vector<ConnectionReport> connections_;
  int cleanup_failures_ = 0;
};

int RunLoadTest(const std::vector<std::string>& argv) {
  auto args = Args::Parse(argv,
                          {"target", "clients", "duration", "mix", "requests", "sessions",
                           "connections", "timeout", "seed", "token_file", "tls_ca"},
                          {"json"});
  if (!args.ok()) return BadInput(std::string(args.status().message()));
  if (!args->positional().empty()) {
    return BadInput(absl::StrCat("unexpected argument '", args->positional()[0], "'"));
  }
  Settings s;
  s.target = args->GetOr("target", "127.0.0.1:50051");
  if (!loadtest::IsLoopbackTarget(s.target)) {
    return BadInput(absl::StrCat("refusing target '", s.target,
                                 "': a load test may only run against this machine (localhost, "
                                 "127.0.0.0/8, [::1] or a unix: socket)"));
  }
  auto clients = args->GetInt("clients", 8);
  if (!clients.ok() || *clients < 1 || *clients > kMaxClients) {
    return BadInput(absl::StrCat("--clients must be an integer in 1..", kMaxClients));
  }
  s.clients = *clients;
  auto duration = args->GetDouble("duration", 10);
  if (!duration.ok() || !(*duration > 0) || *duration > kMaxDurationS) {
    return BadInput(absl::StrCat("--duration must be seconds in (0, ", kMaxDurationS, "]"));
  }
  s.duration_s = *duration;
  s.mix_text = args->GetOr("mix", "plan:70,translate:20,upload:10");
  auto mix = loadtest::ParseMix(s.mix_text);
  if (!mix.ok()) return BadInput(std::string(mix.status().message()));
  s.mix = *mix;
  auto requests = args->GetInt("requests", 1'000'000);
  if (!requests.ok() || *requests < 1) {
    return BadInput("--requests must be a positive integer (the most RPCs to issue)");
  }
  s.max_requests = *requests;
  auto sessions = args->GetInt("sessions", std::min(s.clients, 8));
  if (!sessions.ok() || *sessions < 1 || *sessions > 1000) {
    return BadInput("--sessions must be an integer in 1..1000");
  }
  s.sessions = *sessions;
  auto connections = args->GetInt("connections", std::min(s.clients, 8));
  if (!connections.ok() || *connections < 1 || *connections > s.clients) {
    return BadInput("--connections must be an integer in 1..--clients");
  }
  s.connections = *connections;
  auto timeout = args->GetDouble("timeout", 30);
  if (!timeout.ok() || !(*timeout > 0)) {
    return BadInput("--timeout must be a positive number of seconds (per RPC)");
  }
  s.timeout = std::chrono::milliseconds(static_cast<std::int64_t>(*timeout * 1000));
  auto seed = args->GetInt("seed", 1);
  if (!seed.ok()) return BadInput(std::string(seed.status().message()));
  s.seed = static_cast<std::uint64_t>(*seed);
  s.json = args->Has("json");

  client::ChannelOptions options;
  options.target = s.target;
  options.token_file = args->GetOr("token_file", "");
  options.tls_ca = args->GetOr("tls_ca", "");
  LoadTest test(s);
  if (int code = test.SetUp(options); code != kExitOk) return code;
  test.Run();
  test.CleanUp();
  return test.Report();
}

Registration loadtest_reg(
    "loadtest",
    "bounded load test of a server on this machine: --target ADDR --clients N --duration S "
    "[--mix plan:70,translate:20,upload:10,session:0] [--requests MAX] [--json]",
    RunLoadTest);

}  // namespace
}  // namespace ltlcg::cli
