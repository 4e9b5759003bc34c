// gRPC overhead of Plan (issue 6 section 1): the same plan requests, side by side in one run,
//
//   BM_PlanInProcess  the core calls the Plan RPC makes, on the map the server prepared the
//                     same way (PrepareGridJson): parse the formula under the service limits
//                     (ParseTaskFormula), the automaton from a cache of the map's automata
//                     (as each session map has), plan::PlanTask, FillPlan into a PlanResponse;
//   BM_PlanGrpc       PlannerService/Plan over a loopback TCP channel to an ltlcg-server
//                     service (PlannerServiceImpl with its session store, metrics and cancel
//                     watcher) running in this process: serialization, HTTP/2, the server's
//                     thread pool, the RPC envelope (auth, metrics, log line) on top.
//
//   BM_PlanGrpcRemote the same RPC to the same service running in a child process (forked at
//                     start-up, before any gRPC thread exists), as for robots on other
//                     machines. Its counter server_us is the child's CPU time per plan
//                     (CLOCK_PROCESS_CPUTIME_ID, read over a pipe before and after the timed
//                     loop): the service's own cost, which bounds its throughput.
//   BM_UnaryCallGrpcRemote GetSession to the child: the server's fixed cost of a unary call
//                     (server_us), which every Plan pays on top of planning.
//   BM_BareCallGrpcRemote grpc.health.v1 Check to the child: a unary call with no service
//                     work at all (no auth, metrics or log line), the floor gRPC itself sets.
//
// for three maps (the loadtest's 48 x 32 sample apartment, a generated 100 x 100 map and the
// 211 x 117 office of ../shared/bench) and 1 and 4 concurrent callers (threads in both cases,
// each gRPC thread on its own connection). Items per second are plans per second. After the
// run it prints, per map and concurrency, grpc/in-process throughput (target >= 0.70), the
// added latency per call, and the server process's CPU per plan of the remote variant.
//
// Why both: in one process the client's and the server's gRPC threads share one epoll set
// (gRPC's epoll1 engine), so server threads also read the client's replies and wake its
// threads; the whole-process CPU of BM_PlanGrpc is client + server + those hand-offs.
#include <benchmark/benchmark.h>

#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "client/ltlcg/loadtest.h"
#include "client/rpc/channel.h"
#include "core/ltl/printer.h"
#include "core/map/map_json.h"
#include "core/plan/benchmark_suite.h"
#include "core/plan/memory_policy.h"
#include "core/plan/planning_dfa_cache.h"
#include "grpcpp/grpcpp.h"
#include "server/grpc/convert.h"
#include "server/grpc/health_service.h"
#include "server/grpc/server_setup.h"
#include "server/grpc/service.h"
#include "server/grpc/tasks.h"

namespace {

namespace pb = ::ltlcodegen::v1;
using ltlcg::server::ServiceEnv;

struct Workload {
  std::string name;
  std::string map_json;
  std::vector<std::string> formulas;  // Spot infix
  ltlcg::map::Cell start;
  double margin = 0;
  std::string session_id;         // on the in-process server
  std::string remote_session_id;  // on the child's server (empty without one)
  std::shared_ptr<const ltlcg::plan::PreparedMap> prepared;
  std::shared_ptr<ltlcg::plan::PlanningDfaCache> automata =
      std::make_shared<ltlcg::plan::PlanningDfaCache>();
};

// An ltlcg-server service (PlannerServiceImpl with its session store, metrics and cancel
// watcher) listening on 127.0.0.1, started by ltlcg-server's own StartServer (server_setup.h),
// the same way in this process and in the child.
class ServiceHost {
 public:
  ServiceHost() : store_(ltlcg::server::SessionStoreOptions{}), planner_(&env_) {
    env_.metrics = &metrics_;
    env_.sessions = &store_;
    env_.cancels = &watcher_;
    env_.llm_unavailable = "bench_grpc has no LLM";
    env_.config.listen = "127.0.0.1:0";
    grpc::Service* const services[] = {&planner_, &health_};
    auto started = ltlcg::server::StartServer(env_.config, services);
    if (!started.ok()) {
      std::fprintf(stderr, "bench_grpc: %s\n", std::string(started.status().message()).c_str());
      std::abort();
    }
    server_ = std::move(started->server);
    port_ = started->port;
  }
  ServiceEnv& env() { return env_; }
  int port() const { return port_; }

 private:
  ServiceEnv env_;
  ltlcg::server::Metrics metrics_;
  ltlcg::server::SessionStore store_;
  ltlcg::server::CancelWatcher watcher_;
  ltlcg::server::PlannerServiceImpl planner_;
  ltlcg::server::HealthService health_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
};

// The service in a child process. Protocol on two pipes: the child writes its port (int)
// once; then for each byte the parent writes it answers its own CPU time in ns (int64); EOF
// (the parent exited) ends it, and PR_SET_PDEATHSIG covers a parent that crashed.
class RemoteService {
 public:
  // Must run before this process starts any thread (fork). Get() stays null if it fails.
  static void Start() {
    int to_child[2], from_child[2];
    if (pipe(to_child) != 0 || pipe(from_child) != 0) return;
    const pid_t pid = fork();
    if (pid < 0) return;
    if (pid == 0) {
      close(to_child[1]);
      close(from_child[0]);
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      ServeChild(to_child[0], from_child[1]);  // never returns
    }
    close(to_child[0]);
    close(from_child[1]);
    auto* r = new RemoteService();
    r->pid_ = pid;
    r->request_fd_ = to_child[1];
    r->reply_fd_ = from_child[0];
    if (!ReadAll(r->reply_fd_, &r->port_, sizeof(r->port_))) {
      std::fprintf(stderr, "bench_grpc: the child server did not start\n");
      std::abort();
    }
    instance_ = r;
  }
  static RemoteService* Get() { return instance_; }
  // Closes the request pipe (the child exits on EOF) and reaps the child.
  static void Stop() {
    if (instance_ == nullptr) return;
    close(instance_->request_fd_);
    waitpid(instance_->pid_, nullptr, 0);
  }

  std::string target() const { return "127.0.0.1:" + std::to_string(port_); }
  // The child's process CPU time (every thread, exited ones included), in ns.
  std::int64_t CpuNanos() {
    std::lock_guard<std::mutex> lock(mu_);
    const char c = 'c';
    std::int64_t ns = 0;
    if (write(request_fd_, &c, 1) != 1 || !ReadAll(reply_fd_, &ns, sizeof(ns))) {
      std::fprintf(stderr, "bench_grpc: lost the child server\n");
      std::abort();
    }
    return ns;
  }

 private:
  static bool ReadAll(int fd, void* data, std::size_t size) {
    auto* p = static_cast<char*>(data);
    while (size > 0) {
      const ssize_t n = read(fd, p, size);
      if (n <= 0) return false;
      p += n;
      size -= static_cast<std::size_t>(n);
    }
    return true;
  }
  [[noreturn]] static void ServeChild(int request_fd, int reply_fd) {
    auto* host = new ServiceHost();  // lives until _exit
    const int port = host->port();
    if (write(reply_fd, &port, sizeof(port)) != sizeof(port)) _exit(1);
    char c;
    while (read(request_fd, &c, 1) == 1) {
      timespec ts{};
      clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
      const std::int64_t ns = std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
      if (write(reply_fd, &ns, sizeof(ns)) != sizeof(ns)) break;
    }
    std::fflush(stderr);
    _exit(0);  // no destructors: the server's threads may still be polling
  }

  static inline RemoteService* instance_ = nullptr;
  std::mutex mu_;
  pid_t pid_ = -1;
  int request_fd_ = -1, reply_fd_ = -1, port_ = 0;
};

// The in-process service and the workloads uploaded into it (and into the child's).
class Fixture {
 public:
  static Fixture& Get() {
    static Fixture* f = new Fixture();  // never destroyed: threads of the last run may linger
    return *f;
  }
  const std::vector<Workload>& workloads() const { return workloads_; }
  ServiceEnv& env() { return host_.env(); }
  std::string target() const { return "127.0.0.1:" + std::to_string(host_.port()); }

 private:
  Fixture() {
    MakeWorkloads();
    for (Workload& w : workloads_) {
      w.session_id = Upload(target(), w);
      if (RemoteService* remote = RemoteService::Get()) {
        w.remote_session_id = Upload(remote->target(), w);
      }
      // The in-process side prepares the same bytes the same way the upload did.
      auto prepared = ltlcg::server::PrepareGridJson(env(), w.map_json, w.margin);
      if (!prepared.ok()) {
        std::fprintf(stderr, "bench_grpc: %s\n", std::string(prepared.status().message()).c_str());
        std::abort();
      }
      w.prepared = *prepared;
    }
  }

  // Creates a session for `w` on the service at `target`, uploads its map; the session id.
  static std::string Upload(const std::string& target, const Workload& w) {
    auto channel = grpc::CreateChannel(target, grpc::InsecureChannelCredentials());
    auto stub = pb::PlannerService::NewStub(channel);
    pb::CreateSessionRequest create;
    create.set_name("bench_grpc " + w.name);
    create.set_safety_margin_m(w.margin);
    pb::Session session;
    grpc::ClientContext c1;
    Check(stub->CreateSession(&c1, create, &session), "CreateSession");
    pb::UploadMapRequest upload;
    upload.set_session_id(session.session_id());
    upload.set_grid_json(w.map_json);
    pb::UploadMapResponse uploaded;
    grpc::ClientContext c2;
    Check(stub->UploadMap(&c2, upload, &uploaded), "UploadMap");
    return session.session_id();
  }

  static void Check(const grpc::Status& s, const char* what) {
    if (!s.ok()) {
      std::fprintf(stderr, "bench_grpc: %s: %s\n", what, s.error_message().c_str());
      std::abort();
    }
  }

  void MakeWorkloads() {
    Workload apartment;
    apartment.name = "apartment_48x32";
    apartment.map_json = ltlcg::loadtest::SampleMapJson(0);
    apartment.formulas = ltlcg::loadtest::SampleFormulas();
    apartment.start = {ltlcg::loadtest::SampleStart()[0], ltlcg::loadtest::SampleStart()[1]};
    apartment.margin = 0.25;
    workloads_.push_back(apartment);

    auto generated = ltlcg::plan::GeneratedCases(100);
    if (generated.ok() && !generated->empty()) {
      Workload g;
      g.name = "generated_100x100";
      g.map_json = ltlcg::map::MapToJson(*(*generated)[0].grid);
      // The cases of one size share the map; take those on the first case's map.
      for (const auto& c : *generated) {
        if (c.grid == (*generated)[0].grid) g.formulas.push_back(ltlcg::ltl::ToSpot(c.formula));
      }
      g.start = (*generated)[0].start;
      workloads_.push_back(g);
    }
    auto shared = ltlcg::plan::SharedBenchCases(LTLCG_SHARED_DIR "/bench");
    if (shared.ok()) {
      for (const auto& c : *shared) {
        if (c.name.find("office") == std::string::npos) continue;
        Workload o;
        o.name = "office_211x117";
        o.map_json = ltlcg::map::MapToJson(*c.grid);
        o.formulas = {ltlcg::ltl::ToSpot(c.formula)};
        o.start = c.start;
        workloads_.push_back(o);
        break;
      }
    }
  }

  ServiceHost host_;
  std::vector<Workload> workloads_;
};

// The workload state.range(0) names, labelled; nullptr (the benchmark skipped) if absent.
const Workload* WorkloadOrSkip(benchmark::State& state) {
  const auto& workloads = Fixture::Get().workloads();
  if (static_cast<std::size_t>(state.range(0)) >= workloads.size()) {
    state.SkipWithError("workload not available (../shared/bench missing?)");
    return nullptr;
  }
  const Workload& w = workloads[state.range(0)];
  state.SetLabel(w.name);
  return &w;
}

void BM_PlanInProcess(benchmark::State& state) {
  Fixture& f = Fixture::Get();
  const Workload* found = WorkloadOrSkip(state);
  if (found == nullptr) return;
  const Workload& w = *found;
  std::size_t next = static_cast<std::size_t>(state.thread_index());
  for (auto _ : state) {
    const std::string& text = w.formulas[next++ % w.formulas.size()];
    ltlcg::plan::PlanRequest req;
    req.start = w.start;
    if (!ltlcg::server::ParseTaskFormula(f.env(), text, &req.formula).ok()) {
      state.SkipWithError("formula");
      break;
    }
    auto dfa = w.automata->Get(req.formula, w.prepared->labels);
    if (!dfa.ok()) {
      state.SkipWithError("automaton");
      break;
    }
    req.dfa = *dfa;
    auto result = ltlcg::plan::PlanTask(*w.prepared, req);
    if (!result.ok() || result->status != ltlcg::plan::PlanStatus::kOk) {
      state.SkipWithError("plan failed");
      break;
    }
    pb::PlanResponse resp;
    ltlcg::server::FillPlan(*result, req.formula, &resp);
    benchmark::DoNotOptimize(resp.cost());
  }
  state.SetItemsProcessed(state.iterations());
}

// A channel on a connection of its own (the client's private_connection): one per calling
// thread, like separate robots.
std::shared_ptr<grpc::Channel> OwnConnection(const std::string& target) {
  ltlcg::client::ChannelOptions options;
  options.target = target;
  options.private_connection = true;
  auto client = ltlcg::client::RpcClient::Create(options);
  if (!client.ok()) {
    std::fprintf(stderr, "bench_grpc: %s\n", std::string(client.status().message()).c_str());
    std::abort();
  }
  return client->channel();
}

// Thread 0's share of the child's CPU per call since `before` (Google Benchmark sums a
// counter over threads; only thread 0 sets it).
void SetServerUs(benchmark::State& state, RemoteService& remote, std::int64_t before) {
  if (state.thread_index() != 0) return;
  const double calls = static_cast<double>(state.iterations()) * state.threads();
  state.counters["server_us"] =
      static_cast<double>(remote.CpuNanos() - before) / 1e3 / std::max(calls, 1.0);
}

// One unary call per timed iteration: `call(i)` makes this thread's i-th call (i starts at the
// thread's index, so threads spread over a workload's formulas). One untimed call first opens
// the connection. Thread 0 calls `at_start` in the first timed iteration, after every thread
// has connected. A failed call ends the benchmark with its message.
void RunUnaryCalls(benchmark::State& state, const std::function<grpc::Status(std::size_t)>& call,
                   const std::function<void()>& at_start) {
  std::size_t next = static_cast<std::size_t>(state.thread_index());
  (void)call(next);
  bool first = state.thread_index() == 0 && at_start;
  for (auto _ : state) {
    if (first) {
      at_start();
      first = false;
    }
    grpc::Status s = call(next++);
    if (!s.ok()) {
      state.SkipWithError(s.error_message().c_str());
      break;
    }
  }
  state.SetItemsProcessed(state.iterations());
}

// Plan over gRPC to the service at `target`, where `w` is session `session_id`.
void RunPlanGrpc(benchmark::State& state, const Workload& w, const std::string& target,
                 const std::string& session_id, const std::function<void()>& at_start = {}) {
  auto stub = pb::PlannerService::NewStub(OwnConnection(target));
  pb::PlanRequest req;
  req.set_session_id(session_id);
  req.mutable_start()->mutable_cell()->set_col(w.start.col);
  req.mutable_start()->mutable_cell()->set_row(w.start.row);
  RunUnaryCalls(
      state,
      [&](std::size_t i) {
        req.set_formula(w.formulas[i % w.formulas.size()]);
        grpc::ClientContext ctx;
        pb::PlanResponse resp;
        grpc::Status s = stub->Plan(&ctx, req, &resp);
        benchmark::DoNotOptimize(resp.cost());
        return s;
      },
      at_start);
}

void BM_PlanGrpc(benchmark::State& state) {
  Fixture& f = Fixture::Get();
  const Workload* found = WorkloadOrSkip(state);
  if (found == nullptr) return;
  RunPlanGrpc(state, *found, f.target(), found->session_id);
}

// The child's CPU is read by thread 0 in the first timed iteration and after the last one
// (Google Benchmark's threads start and stop the timed loop at a barrier).
void BM_PlanGrpcRemote(benchmark::State& state) {
  const Workload* found = WorkloadOrSkip(state);
  if (found == nullptr) return;
  RemoteService* remote = RemoteService::Get();
  if (remote == nullptr || found->remote_session_id.empty()) {
    state.SkipWithError("no child server");
    return;
  }
  std::int64_t before = 0;
  RunPlanGrpc(state, *found, remote->target(), found->remote_session_id,
              [&] { before = remote->CpuNanos(); });
  SetServerUs(state, *remote, before);
}

// The server's fixed cost of a unary call: GetSession to the child, whose handler only looks
// the session up. Every Plan pays it on top of planning, so for gRPC to keep 70 % of the
// in-process throughput a plan has to cost at least 0.7 / 0.3 times this in process.
void BM_UnaryCallGrpcRemote(benchmark::State& state) {
  RemoteService* remote = RemoteService::Get();
  const auto& workloads = Fixture::Get().workloads();
  if (remote == nullptr || workloads.empty() || workloads[0].remote_session_id.empty()) {
    state.SkipWithError("no child server");
    return;
  }
  auto stub = pb::PlannerService::NewStub(OwnConnection(remote->target()));
  pb::GetSessionRequest req;
  req.set_session_id(workloads[0].remote_session_id);
  std::int64_t before = 0;
  RunUnaryCalls(
      state,
      [&](std::size_t) {
        grpc::ClientContext ctx;
        pb::Session session;
        return stub->GetSession(&ctx, req, &session);
      },
      [&] { before = remote->CpuNanos(); });
  SetServerUs(state, *remote, before);
}

// gRPC's own floor: a health check, whose handler sets one enum and which skips the RPC
// envelope (auth, metrics, log line). What GetSession costs beyond this is the envelope and the
// session lookup.
void BM_BareCallGrpcRemote(benchmark::State& state) {
  RemoteService* remote = RemoteService::Get();
  if (remote == nullptr) {
    state.SkipWithError("no child server");
    return;
  }
  auto stub = grpc::health::v1::Health::NewStub(OwnConnection(remote->target()));
  grpc::health::v1::HealthCheckRequest req;
  std::int64_t before = 0;
  RunUnaryCalls(
      state,
      [&](std::size_t) {
        grpc::ClientContext ctx;
        grpc::health::v1::HealthCheckResponse resp;
        return stub->Check(&ctx, req, &resp);
      },
      [&] { before = remote->CpuNanos(); });
  SetServerUs(state, *remote, before);
}

// Arg: the workload (0 apartment, 1 generated, 2 office; a missing one is skipped).
// Wall time gives plans/s; the CPU column is the whole process's CPU time (client, server and
// gRPC threads), which other tenants of a shared machine do not inflate.
BENCHMARK(BM_PlanInProcess)
    ->DenseRange(0, 2)
    ->Threads(1)
    ->Threads(4)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_PlanGrpc)
    ->DenseRange(0, 2)
    ->Threads(1)
    ->Threads(4)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
// CPU column: this process only (the clients); server_us: the child's CPU per plan.
BENCHMARK(BM_PlanGrpcRemote)
    ->DenseRange(0, 2)
    ->Threads(1)
    ->Threads(4)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

BENCHMARK(BM_UnaryCallGrpcRemote)->Threads(1)->Threads(4)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_BareCallGrpcRemote)->Threads(1)->Threads(4)->UseRealTime()->MeasureProcessCPUTime();

// Console output plus the ratio table at the end.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      // With --benchmark_repetitions, the medians; otherwise the single runs.
      if (r.run_type == Run::RT_Aggregate) {
        if (r.aggregate_name != "median") continue;
      } else if (r.repetitions > 1) {
        continue;
      }
      const std::string name = r.benchmark_name();
      auto it = r.counters.find("items_per_second");
      if (it == r.counters.end()) continue;
      const bool unary = name.rfind("BM_UnaryCallGrpcRemote", 0) == 0;
      if (unary || name.rfind("BM_BareCallGrpcRemote", 0) == 0) {
        auto server = r.counters.find("server_us");
        if (server != r.counters.end()) {
          (unary ? unary_server_us_ : bare_server_us_)[r.threads] = server->second.value;
        }
        continue;
      }
      Entry& e = entries_[r.report_label + " threads:" + std::to_string(r.threads)];
      if (name.rfind("BM_PlanGrpcRemote", 0) == 0) {
        auto server = r.counters.find("server_us");
        if (server != r.counters.end()) e.remote_server_us = server->second.value;
        e.remote_client_us = r.GetAdjustedCPUTime() / 1e3;
        continue;
      }
      const bool grpc = name.rfind("BM_PlanGrpc", 0) == 0;
      (grpc ? e.grpc_rate : e.local_rate) = it->second.value;
      (grpc ? e.grpc_ns : e.local_ns) = r.GetAdjustedRealTime();
      (grpc ? e.grpc_cpu_ns : e.local_cpu_ns) = r.GetAdjustedCPUTime();
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\n%-30s %10s %8s %6s %10s %10s %9s %8s | %10s %10s %9s\n",
                "map / concurrent callers", "in-proc/s", "gRPC/s", "ratio", "cpu us in",
                "cpu us rpc", "cpu ratio", "added us", "server us", "client us", "srv ratio");
    for (const auto& [key, e] : entries_) {
      if (e.local_rate <= 0 || (e.grpc_rate <= 0 && e.remote_server_us <= 0)) continue;
      // Added wall latency per call only for one caller (with several, time per iteration is
      // the inverse throughput). cpu = process CPU per plan (every thread of the process);
      // cpu ratio = in-process / gRPC CPU per plan, the throughput ratio when the cores are
      // the limit.
      const bool one = key.size() > 10 && key.compare(key.size() - 10, 10, " threads:1") == 0;
      const std::string added =
          one ? std::to_string(static_cast<long>((e.grpc_ns - e.local_ns) / 1e3)) : "-";
      if (e.grpc_rate > 0) {
        std::printf("%-30s %10.1f %8.1f %6.3f %10.1f %10.1f %9.3f %8s", key.c_str(), e.local_rate,
                    e.grpc_rate, e.grpc_rate / e.local_rate, e.local_cpu_ns / 1e3,
                    e.grpc_cpu_ns / 1e3, e.local_cpu_ns / e.grpc_cpu_ns, added.c_str());
      } else {  // BM_PlanGrpc filtered out: the remote columns only
        std::printf("%-30s %10.1f %8s %6s %10.1f %10s %9s %8s", key.c_str(), e.local_rate, "-", "-",
                    e.local_cpu_ns / 1e3, "-", "-", "-");
      }
      if (e.remote_server_us > 0) {
        std::printf(" | %10.1f %10.1f %9.3f\n", e.remote_server_us, e.remote_client_us,
                    e.local_cpu_ns / 1e3 / e.remote_server_us);
      } else {
        std::printf(" | %10s %10s %9s\n", "-", "-", "-");
      }
    }
    std::printf(
        "ratio = gRPC / in-process plans per second (wall); cpu ratio = in-process / gRPC "
        "process CPU per plan (client and server in one process); same requests, one run; "
        "target >= 0.70\n"
        "server us / client us = CPU per plan of the server process / of the calling process "
        "when the service runs in a child process; srv ratio = cpu us in / server us\n");
    const auto print_floor = [](const char* what, const std::map<int, double>& by_callers) {
      for (const auto& [threads, us] : by_callers) {
        std::printf(
            "%s, %d caller(s): %.1f us of server CPU per call, so a plan needs >= %.0f us in "
            "process for srv ratio >= 0.70\n",
            what, threads, us, us * 0.7 / 0.3);
      }
    };
    print_floor("unary call (GetSession)", unary_server_us_);
    print_floor("bare unary call (health Check, no service work)", bare_server_us_);
  }

 private:
  struct Entry {
    double local_rate = 0, grpc_rate = 0, local_ns = 0, grpc_ns = 0, local_cpu_ns = 0,
           grpc_cpu_ns = 0, remote_server_us = 0, remote_client_us = 0;
  };
  std::map<std::string, Entry> entries_;
  std::map<int, double> unary_server_us_, bare_server_us_;  // by callers
};

}  // namespace

int main(int argc, char** argv) {
  // ltlcg-server's allocator policy, for the in-process plans, the in-process service and
  // the forked one alike.
  ltlcg::plan::KeepFreedMemoryMapped();
  RemoteService::Start();  // first: fork only while this process has one thread
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    RemoteService::Stop();
    return 1;
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  RemoteService::Stop();
  return 0;
}
