// Google Benchmark suite of the planner (issue 3 section 4): the ../shared/bench maps with
// their formulas and starts, and generated maps, each as product A* (PrepareMap + PlanTask,
// and PlanTask alone on a prepared map), product Dijkstra, and the plain Dijkstra flood yardstick
// on the same map. Counters: expanded nodes and automaton states. `ltlcg bench plan` prints the
// same cases as one report. BM_RegionPotentials{Sweep,Dijkstra}/R: the heuristic's eq. 5 table
// (region_potentials.h) for a sequence of 8 objects over R regions, by both algorithms side by
// side.
#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "core/plan/benchmark_suite.h"
#include "core/plan/grid_search.h"
#include "core/plan/memory_policy.h"
#include "core/plan/region_potentials.h"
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

// Product A* on case state.range(0). With `prepare_map_each_time`, every iteration prepares
// the map too (labels, margins, components), as a one-off `ltlcg plan` does; without, the map
// is prepared once and only PlanTask is timed, as the service plans on a session's map: the
// planner's own work (automaton, heuristic, search and waypoints; `ltlcg bench plan` compares
// all but the waypoints with the chained 2D searches).
void RunProductAStar(benchmark::State& state, bool prepare_map_each_time) {
  const BenchCase& c = Cases()[state.range(0)];
  state.SetLabel(c.name);
  ltlcg::plan::PlanRequest req;
  req.formula = c.formula;
  req.start = c.start;
  auto prepared = ltlcg::plan::PrepareMap(c.grid, 0.0);
  std::int64_t expanded = 0;
  for (auto _ : state) {
    if (prepare_map_each_time) prepared = ltlcg::plan::PrepareMap(c.grid, 0.0);
    auto r = ltlcg::plan::PlanTask(**prepared, req);
    if (!r.ok()) state.SkipWithError(std::string(r.status().message()).c_str());
    expanded = r->expanded;
    benchmark::DoNotOptimize(r->cost);
  }
  state.counters["expanded"] = static_cast<double>(expanded);
}
void BM_ProductAStar(benchmark::State& state) { RunProductAStar(state, true); }
void BM_PlanOnPreparedMap(benchmark::State& state) { RunProductAStar(state, false); }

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

// F(p0 & F(p1 & ... F p7)): state i waits for p_i (class i), state 8 stops everywhere (done,
// so not a source of events), state 9 is the sink; class 8 is free space. R regions of 3 x 3
// cells, classes in turn, scattered over 1000 x 1000 cells.
struct SequenceRegions {
  ltlcg::plan::LetterClasses lc;
  std::vector<std::uint8_t> reachable;
  std::vector<std::int32_t> region_class;
  std::vector<ltlcg::plan::CellBox> boxes;
};

SequenceRegions MakeSequenceRegions(int regions) {
  constexpr int kObjects = 8;
  SequenceRegions s;
  ltlcg::plan::LetterClasses& lc = s.lc;
  lc.num_states = kObjects + 2;
  lc.num_classes = kObjects + 1;
  lc.sink.assign(lc.num_states, 0);
  lc.sink[kObjects + 1] = 1;
  lc.next.resize(static_cast<std::size_t>(lc.num_states) * lc.num_classes);
  lc.stop.assign(lc.next.size(), 0);
  for (int q = 0; q < lc.num_states; ++q) {
    for (int k = 0; k < lc.num_classes; ++k) {
      const bool advance = q < kObjects && k == q;
      lc.next[q * lc.num_classes + k] = q > kObjects ? q : advance ? q + 1 : q;
      lc.stop[q * lc.num_classes + k] = q == kObjects || (advance && q == kObjects - 1);
    }
  }
  s.reachable.assign(lc.num_states, 0);
  for (int q = 0; q < kObjects; ++q) s.reachable[q] = 1;
  std::mt19937 rng(3);
  for (int r = 0; r < regions; ++r) {
    s.region_class.push_back(r % kObjects);
    const std::int32_t col = static_cast<std::int32_t>(rng() % 998);
    const std::int32_t row = static_cast<std::int32_t>(rng() % 998);
    s.boxes.push_back({col, col + 2, row, row + 2});
  }
  return s;
}

template <auto Algorithm>
void BM_RegionPotentials(benchmark::State& state) {
  const SequenceRegions s = MakeSequenceRegions(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    std::vector<double> g = Algorithm(s.lc, s.reachable, s.region_class, s.boxes);
    benchmark::DoNotOptimize(g.data());
  }
}
void BM_RegionPotentialsSweep(benchmark::State& state) {
  BM_RegionPotentials<ltlcg::plan::RegionPotentials>(state);
}
void BM_RegionPotentialsDijkstra(benchmark::State& state) {
  BM_RegionPotentials<ltlcg::plan::RegionPotentialsByDijkstra>(state);
}
BENCHMARK(BM_RegionPotentialsSweep)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RegionPotentialsDijkstra)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMicrosecond);

void AllCases(benchmark::internal::Benchmark* b) {
  for (std::size_t i = 0; i < Cases().size(); ++i) b->Arg(static_cast<int>(i));
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_ProductAStar)->Apply(AllCases);
BENCHMARK(BM_PlanOnPreparedMap)->Apply(AllCases);
BENCHMARK(BM_ProductDijkstra)->Apply(AllCases);
BENCHMARK(BM_DijkstraFlood)->Apply(AllCases);

}  // namespace
