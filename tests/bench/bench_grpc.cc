// gRPC overhead of Plan (issue 6 section 1): the same plan requests, side by side in one run,
//
//   BM_PlanInProcess  the core calls the Plan RPC makes, on the map the server prepared the
//                     same way (PrepareGridJson): parse the formula under the service limits
//                     (ParseTaskFormula), plan::PlanTask, FillPlan into a PlanResponse;
//   BM_PlanGrpc       PlannerService/Plan over a loopback TCP channel to an ltlcg-server
//                     service (PlannerServiceImpl with its session store, metrics and cancel
//                     watcher) running in this process: serialization, HTTP/2, the server's
//                     thread pool, the RPC envelope (auth, metrics, log line) on top.
//
// for three maps (the loadtest's 48 x 32 sample apartment, a generated 100 x 100 map and the
// 211 x 117 office of ../shared/bench) and 1 and 4 concurrent callers (threads in both cases,
// each gRPC thread on its own connection). Items per second are plans per second. After the
// run it prints, per map and concurrency, grpc/in-process throughput (target >= 0.70) and the
// added latency per call.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "client/ltlcg/loadtest.h"
#include "core/ltl/printer.h"
#include "core/map/map_json.h"
#include "core/plan/benchmark_suite.h"
#include "grpcpp/grpcpp.h"
#include "server/grpc/convert.h"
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
  std::string session_id;  // on the in-process server
  std::shared_ptr<const ltlcg::plan::PreparedMap> prepared;
};

// One in-process ltlcg-server service on 127.0.0.1 and the workloads uploaded into it.
class Fixture {
 public:
  static Fixture& Get() {
    static Fixture* f = new Fixture();  // never destroyed: threads of the last run may linger
    return *f;
  }
  const std::vector<Workload>& workloads() const { return workloads_; }
  ServiceEnv& env() { return env_; }
  std::string target() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  Fixture() : store_(StoreOptions()), planner_(&env_) {
    env_.metrics = &metrics_;
    env_.sessions = &store_;
    env_.cancels = &watcher_;
    env_.llm_unavailable = "bench_grpc has no LLM";
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
    builder.RegisterService(&planner_);
    builder.SetMaxReceiveMessageSize(env_.config.max_message_bytes);
    builder.SetMaxSendMessageSize(env_.config.max_message_bytes);
    server_ = builder.BuildAndStart();
    if (!server_ || port_ == 0) {
      std::fprintf(stderr, "bench_grpc: cannot start the in-process server\n");
      std::abort();
    }
    MakeWorkloads();
    auto channel = grpc::CreateChannel(target(), grpc::InsecureChannelCredentials());
    auto stub = pb::PlannerService::NewStub(channel);
    for (Workload& w : workloads_) {
      pb::CreateSessionRequest create;
      create.set_name("bench_grpc " + w.name);
      create.set_safety_margin_m(w.margin);
      pb::Session session;
      grpc::ClientContext c1;
      Check(stub->CreateSession(&c1, create, &session), "CreateSession");
      w.session_id = session.session_id();
      pb::UploadMapRequest upload;
      upload.set_session_id(w.session_id);
      upload.set_grid_json(w.map_json);
      pb::UploadMapResponse uploaded;
      grpc::ClientContext c2;
      Check(stub->UploadMap(&c2, upload, &uploaded), "UploadMap");
      // The in-process side prepares the same bytes the same way the upload did.
      auto prepared = ltlcg::server::PrepareGridJson(env_, w.map_json, w.margin);
      if (!prepared.ok()) {
        std::fprintf(stderr, "bench_grpc: %s\n", std::string(prepared.status().message()).c_str());
        std::abort();
      }
      w.prepared = *prepared;
    }
  }

  static ltlcg::server::SessionStoreOptions StoreOptions() { return {}; }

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

  ServiceEnv env_;
  ltlcg::server::Metrics metrics_;
  ltlcg::server::SessionStore store_;
  ltlcg::server::CancelWatcher watcher_;
  ltlcg::server::PlannerServiceImpl planner_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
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

void BM_PlanGrpc(benchmark::State& state) {
  Fixture& f = Fixture::Get();
  const Workload* found = WorkloadOrSkip(state);
  if (found == nullptr) return;
  const Workload& w = *found;
  // One connection per calling thread, like separate robots.
  grpc::ChannelArguments args;
  args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  args.SetMaxReceiveMessageSize(64 << 20);
  auto channel = grpc::CreateCustomChannel(f.target(), grpc::InsecureChannelCredentials(), args);
  auto stub = pb::PlannerService::NewStub(channel);
  pb::PlanRequest req;
  req.set_session_id(w.session_id);
  req.mutable_start()->mutable_cell()->set_col(w.start.col);
  req.mutable_start()->mutable_cell()->set_row(w.start.row);
  {  // connect outside the timed loop
    grpc::ClientContext ctx;
    pb::PlanResponse resp;
    req.set_formula(w.formulas[0]);
    (void)stub->Plan(&ctx, req, &resp);
  }
  std::size_t next = static_cast<std::size_t>(state.thread_index());
  for (auto _ : state) {
    req.set_formula(w.formulas[next++ % w.formulas.size()]);
    grpc::ClientContext ctx;
    pb::PlanResponse resp;
    grpc::Status s = stub->Plan(&ctx, req, &resp);
    if (!s.ok()) {
      state.SkipWithError(s.error_message().c_str());
      break;
    }
    benchmark::DoNotOptimize(resp.cost());
  }
  state.SetItemsProcessed(state.iterations());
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
      const bool grpc = r.benchmark_name().rfind("BM_PlanGrpc", 0) == 0;
      auto it = r.counters.find("items_per_second");
      if (it == r.counters.end()) continue;
      Entry& e = entries_[r.report_label + " threads:" + std::to_string(r.threads)];
      (grpc ? e.grpc_rate : e.local_rate) = it->second.value;
      (grpc ? e.grpc_ns : e.local_ns) = r.GetAdjustedRealTime();
      (grpc ? e.grpc_cpu_ns : e.local_cpu_ns) = r.GetAdjustedCPUTime();
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\n%-30s %12s %9s %7s %12s %12s %9s %10s\n", "map / concurrent callers",
                "in-proc/s", "gRPC/s", "ratio", "cpu us in", "cpu us rpc", "cpu ratio", "added us");
    for (const auto& [key, e] : entries_) {
      if (e.local_rate <= 0 || e.grpc_rate <= 0) continue;
      // Added wall latency per call only for one caller (with several, time per iteration is
      // the inverse throughput). cpu = process CPU per plan (every thread of the process);
      // cpu ratio = in-process / gRPC CPU per plan, the throughput ratio when the cores are
      // the limit.
      const bool one = key.size() > 10 && key.compare(key.size() - 10, 10, " threads:1") == 0;
      const std::string added =
          one ? std::to_string(static_cast<long>((e.grpc_ns - e.local_ns) / 1e3)) : "-";
      std::printf("%-30s %12.1f %9.1f %7.3f %12.1f %12.1f %9.3f %10s\n", key.c_str(), e.local_rate,
                  e.grpc_rate, e.grpc_rate / e.local_rate, e.local_cpu_ns / 1e3,
                  e.grpc_cpu_ns / 1e3, e.local_cpu_ns / e.grpc_cpu_ns, added.c_str());
    }
    std::printf(
        "ratio = gRPC / in-process plans per second (wall); cpu ratio = in-process / gRPC "
        "process CPU per plan; same requests, one run; target >= 0.70\n");
  }

 private:
  struct Entry {
    double local_rate = 0, grpc_rate = 0, local_ns = 0, grpc_ns = 0, local_cpu_ns = 0,
           grpc_cpu_ns = 0;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
