// Google Benchmark suite of the planner (issue 3 section 4): the ../shared/bench maps with
// their formulas and starts, and generated maps, each as product A* (PrepareMap + PlanTask),
// product Dijkstra, and the plain Dijkstra flood yardstick on the same map. Counters: expanded
// nodes and automaton states. `ltlcg bench plan` prints the same cases as one report.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/plan/benchmark_suite.h"
#include "core/plan/grid_search.h"
#include "core/plan/memory_policy.h"
#include "core/plan/task_planner.h"

namespace {

using ltlcg::plan::BenchCase;

const std::vector<BenchCase>& Cases() {
  static const std::vector<BenchCase> cases = [] {
    ltlcg::plan::KeepFreedMemoryMapped();  // as ltlcg-server and the ltlcg CLI run
    std::vector<BenchCase> out;
    auto shared = ltlcg::plan::SharedBenchCases(LTLCG_SHARED_DIR "/bench");
    if (shared.ok()) out = *std::move(shared);
    for (int n : {100, 500}) {
      auto gen = ltlcg::plan::GeneratedCases(n);
      if (gen.ok()) out.insert(out.end(), gen->begin(), gen->end());
    }
    return out;
  }();
  return cases;
}

void BM_ProductAStar(benchmark::State& state) {
  const BenchCase& c = Cases()[state.range(0)];
  state.SetLabel(c.name);
  std::int64_t expanded = 0;
  for (auto _ : state) {
    auto prepared = ltlcg::plan::PrepareMap(c.grid, 0.0);
    ltlcg::plan::PlanRequest req;
    req.formula = c.formula;
    req.start = c.start;
    auto r = ltlcg::plan::PlanTask(**prepared, req);
    if (!r.ok()) state.SkipWithError(std::string(r.status().message()).c_str());
    expanded = r->expanded;
    benchmark::DoNotOptimize(r->cost);
  }
  state.counters["expanded"] = static_cast<double>(expanded);
}

void BM_ProductDijkstra(benchmark::State& state) {
  const BenchCase& c = Cases()[state.range(0)];
  state.SetLabel(c.name);
  auto prepared = ltlcg::plan::PrepareMap(c.grid, 0.0);
  std::int64_t expanded = 0;
  for (auto _ : state) {
    ltlcg::plan::PlanRequest req;
    req.formula = c.formula;
    req.start = c.start;
    req.algorithm = ltlcg::plan::PlanRequest::Algorithm::kProductDijkstra;
    auto r = ltlcg::plan::PlanTask(**prepared, req);
    if (!r.ok()) state.SkipWithError(std::string(r.status().message()).c_str());
    expanded = r->expanded;
  }
  state.counters["expanded"] = static_cast<double>(expanded);
}

void BM_DijkstraFlood(benchmark::State& state) {
  const BenchCase& c = Cases()[state.range(0)];
  state.SetLabel(c.name);
  auto prepared = ltlcg::plan::PrepareMap(c.grid, 0.0);
  const auto& graph = *(*prepared)->graph;
  for (auto _ : state) {
    auto flood =
        ltlcg::plan::DijkstraFlood(graph, ltlcg::plan::Connectivity::k8, graph.Pad(c.start));
    benchmark::DoNotOptimize(flood->settled);
  }
}

void AllCases(benchmark::internal::Benchmark* b) {
  for (std::size_t i = 0; i < Cases().size(); ++i) b->Arg(static_cast<int>(i));
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_ProductAStar)->Apply(AllCases);
BENCHMARK(BM_ProductDijkstra)->Apply(AllCases);
BENCHMARK(BM_DijkstraFlood)->Apply(AllCases);

}  // namespace
