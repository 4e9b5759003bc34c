// core/map benchmarks on the planning benchmark maps of ../shared/bench (see its README):
// parsing the interchange JSON, the label map (paper's reference planner: 0.14 s on big,
// 1.33 s on big_dense, 2.77 s on huge for its label precompute), safety margins and the raw EDT.
//   build/bin/bench_map [--benchmark_filter=Labels]
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#include "core/map/distance_transform.h"
#include "core/map/labels.h"
#include "core/map/load.h"
#include "core/map/map_json.h"
#include "core/map/safety.h"

namespace ltlcg::map {
namespace {

const SemanticGrid& BenchMap(const std::string& name) {
  static std::map<std::string, std::unique_ptr<SemanticGrid>> cache;
  auto& slot = cache[name];
  if (!slot) {
    auto grid = LoadMapFile(std::string(LTLCG_SHARED_DIR) + "/bench/" + name + ".json");
    if (!grid.ok()) {
      std::fprintf(stderr, "cannot load %s: %s\n", name.c_str(),
                   std::string(grid.status().message()).c_str());
      std::exit(1);
    }
    slot = std::make_unique<SemanticGrid>(*std::move(grid));
  }
  return *slot;
}

const char* const kMaps[] = {"office", "big", "big_dense", "huge"};

void BM_ParseMapJson(benchmark::State& state) {
  const std::string name = kMaps[state.range(0)];
  auto bytes = ReadFileBytes(std::string(LTLCG_SHARED_DIR) + "/bench/" + name + ".json");
  if (!bytes.ok()) {
    state.SkipWithError("cannot read map");
    return;
  }
  for (auto _ : state) {
    auto g = ParseMapJson(*bytes);
    benchmark::DoNotOptimize(g);
  }
  state.SetLabel(name);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes->size()));
}

void BM_Labels(benchmark::State& state) {
  const std::string name = kMaps[state.range(0)];
  const SemanticGrid& g = BenchMap(name);
  std::size_t sets = 0;
  for (auto _ : state) {
    auto l = ComputeLabels(g);
    sets = l->label_sets.size();
    benchmark::DoNotOptimize(l);
  }
  state.SetLabel(name + " (" + std::to_string(sets) + " label sets)");
  state.SetItemsProcessed(state.iterations() * g.num_cells());
}

void BM_SafeCells(benchmark::State& state) {
  const std::string name = kMaps[state.range(0)];
  const SemanticGrid& g = BenchMap(name);
  const double margin = static_cast<double>(state.range(1)) / 10;
  for (auto _ : state) {
    auto s = ComputeSafeCells(g, margin);
    benchmark::DoNotOptimize(s);
  }
  state.SetLabel(name + " margin " + std::to_string(margin) + " m");
  state.SetItemsProcessed(state.iterations() * g.num_cells());
}

void BM_SquaredEdt(benchmark::State& state) {
  const std::string name = kMaps[state.range(0)];
  const SemanticGrid& g = BenchMap(name);
  std::vector<std::uint8_t> seeds(static_cast<std::size_t>(g.num_cells()));
  for (std::size_t i = 0; i < seeds.size(); ++i) seeds[i] = g.cells()[i] != 0;
  std::vector<std::int64_t> out(seeds.size());
  for (auto _ : state) {
    SquaredDistanceTransform(g.width(), g.height(), seeds, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(name);
  state.SetItemsProcessed(state.iterations() * g.num_cells());
}

BENCHMARK(BM_ParseMapJson)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Labels)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SafeCells)
    ->Args({1, 0})
    ->Args({1, 5})
    ->Args({2, 5})
    ->Args({3, 5})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SquaredEdt)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ltlcg::map
