// Automaton benchmarks over the 399 distinct raw_ltl formulas of the eng2ltl data sets
// (../shared/data/eng2ltl) and, for the larger comparison of ../shared/bench/README.md, 386
// random formulas up to tree size 18 (785 in all). One iteration processes the whole set, so
// the time per iteration compares directly with Spot's figures there (ltl2tgba -B -D: about
// 61 ms for the 399, 213 ms for the 785, as whole processes).
#include <fstream>
#include <random>
#include <set>

#include "benchmark/benchmark.h"
#include "core/automaton/build_planning_dfa.h"
#include "core/automaton/equivalence.h"
#include "core/automaton/ltl_to_gba.h"
#include "core/ltl/dialects.h"
#include "core/ltl/parser.h"
#include "core/ltl/random_formula.h"
#include "nlohmann/json.hpp"

namespace ltlcg::automaton {
namespace {

const std::vector<ltl::Formula>& DatasetFormulas() {
  static const auto* formulas = [] {
    auto* out = new std::vector<ltl::Formula>();
    for (const std::string domain : {"drone", "cleanup", "pick"}) {
      std::ifstream in(std::string(LTLCG_SHARED_DIR) + "/data/eng2ltl/" + domain + "/golden.jsonl");
      const auto dialect = ltl::DatasetDialect(domain);
      std::set<std::string> seen;
      for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        const auto raw = nlohmann::json::parse(line).at("raw_ltl").get<std::string>();
        if (!seen.insert(raw).second) continue;
        if (auto f = ltl::ParseFormula(raw, *dialect); f.ok()) out->push_back(*f);
      }
    }
    return out;
  }();
  return *formulas;
}

// The data-set formulas plus random ones over 4 propositions, tree sizes 2..18.
const std::vector<ltl::Formula>& DatasetAndRandomFormulas() {
  static const auto* formulas = [] {
    auto* out = new std::vector<ltl::Formula>(DatasetFormulas());
    std::mt19937_64 rng(2024);
    const std::vector<std::string> aps = {"a", "b", "c", "d"};
    for (int i = 0; i < 386; ++i) {
      out->push_back(ltl::RandomFormula(rng, aps, 2 + i % 17));
    }
    return out;
  }();
  return *formulas;
}

template <typename Fn>
void RunOverAll(benchmark::State& state, const std::vector<ltl::Formula>& formulas, Fn&& fn) {
  if (formulas.empty()) {
    state.SkipWithError("no data-set formulas (is ../shared/data/eng2ltl there?)");
    return;
  }
  std::int64_t failures = 0;
  for (auto _ : state) {
    for (const ltl::Formula& f : formulas) failures += fn(f) ? 0 : 1;
  }
  state.counters["formulas"] = static_cast<double>(formulas.size());
  state.counters["failures"] = static_cast<double>(failures);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(formulas.size()));
}

void BM_PlanningDfaFullAlphabet(benchmark::State& state) {
  std::int64_t states = 0;
  RunOverAll(state, DatasetFormulas(), [&](const ltl::Formula& f) {
    auto dfa = BuildPlanningDfaFullAlphabet(f);
    if (dfa.ok()) states += dfa->num_states;
    return dfa.ok();
  });
  state.counters["states/iter"] =
      benchmark::Counter(static_cast<double>(states), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_PlanningDfaFullAlphabet)->Unit(benchmark::kMillisecond);

// Over a map's letters: the five label sets of a typical map (free, each object alone).
void BM_PlanningDfaMapLetters(benchmark::State& state) {
  RunOverAll(state, DatasetFormulas(), [](const ltl::Formula& f) {
    std::vector<std::vector<std::string>> letters = {{}};
    for (const auto& p : f.Propositions()) letters.push_back({p});
    return BuildPlanningDfa(f, std::move(letters)).ok();
  });
}
BENCHMARK(BM_PlanningDfaMapLetters)->Unit(benchmark::kMillisecond);

void BM_GbaTranslation(benchmark::State& state) {
  std::int64_t states = 0;
  RunOverAll(state, DatasetFormulas(), [&](const ltl::Formula& f) {
    auto gba = TranslateToGba(f);
    if (gba.ok()) states += gba->num_states();
    return gba.ok();
  });
  state.counters["states/iter"] =
      benchmark::Counter(static_cast<double>(states), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_GbaTranslation)->Unit(benchmark::kMillisecond);

void BM_SelfEquivalence(benchmark::State& state) {
  RunOverAll(state, DatasetFormulas(), [](const ltl::Formula& f) {
    auto r = CheckEquivalence(f, f);
    return r.ok() && r->equivalent;
  });
}
BENCHMARK(BM_SelfEquivalence)->Unit(benchmark::kMillisecond);

void BM_PlanningDfaFullAlphabet785(benchmark::State& state) {
  RunOverAll(state, DatasetAndRandomFormulas(),
             [](const ltl::Formula& f) { return BuildPlanningDfaFullAlphabet(f).ok(); });
}
BENCHMARK(BM_PlanningDfaFullAlphabet785)->Unit(benchmark::kMillisecond);

void BM_GbaTranslation785(benchmark::State& state) {
  RunOverAll(state, DatasetAndRandomFormulas(),
             [](const ltl::Formula& f) { return TranslateToGba(f).ok(); });
}
BENCHMARK(BM_GbaTranslation785)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ltlcg::automaton
