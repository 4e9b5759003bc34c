// Parsing and printing speed over the distinct raw_ltl formulas of the eng2ltl data sets
// (read from LTLCG_SHARED_DIR at start-up), plus one large random formula.
//   Parse/<domain>: the data set's own dialect; nothing else holds the formulas, so every
//                   parse also interns (and afterwards frees) its nodes.
//   ParseSpot, ParseLbt: the same formulas as printed by ToSpot / ToLbt.
//   ParseSpotWarm: as ParseSpot while the formulas stay alive (interning only looks up).
//   ToSpot, ToLbt: printing.
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "benchmark/benchmark.h"
#include "core/ltl/dialects.h"
#include "core/ltl/parser.h"
#include "core/ltl/printer.h"
#include "core/ltl/random_formula.h"
#include "nlohmann/json.hpp"

namespace ltlcg::ltl {
namespace {

constexpr const char* kDomains[] = {"drone", "cleanup", "pick"};

std::vector<std::string> DistinctRaw(const std::string& domain) {
  std::ifstream in(std::string(LTLCG_SHARED_DIR) + "/data/eng2ltl/" + domain + "/golden.jsonl");
  std::set<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) out.insert(nlohmann::json::parse(line).at("raw_ltl").get<std::string>());
  }
  if (out.empty())
    std::fprintf(stderr, "no formulas for %s: is ../shared there?\n", domain.c_str());
  return {out.begin(), out.end()};
}

// Raw texts per domain and all texts re-printed in both syntaxes.
struct Corpus {
  std::vector<std::string> raw[3];
  std::vector<std::string> spot, lbt;
  Corpus() {
    for (int d = 0; d < 3; ++d) {
      raw[d] = DistinctRaw(kDomains[d]);
      const ParseOptions dialect = *DatasetDialect(kDomains[d]);
      for (const std::string& r : raw[d]) {
        absl::StatusOr<Formula> f = ParseFormula(r, dialect);
        if (!f.ok()) continue;
        spot.push_back(ToSpot(*f));
        lbt.push_back(ToLbt(*f));
      }
    }
  }
};

const Corpus& GetCorpus() {
  static const Corpus* c = new Corpus();
  return *c;
}

std::int64_t Bytes(const std::vector<std::string>& v) {
  std::int64_t n = 0;
  for (const std::string& s : v) n += static_cast<std::int64_t>(s.size());
  return n;
}

void ParseAll(benchmark::State& state, const std::vector<std::string>& texts,
              const ParseOptions& options) {
  for (auto _ : state) {
    for (const std::string& t : texts) {
      absl::StatusOr<Formula> f = ParseFormula(t, options);
      if (!f.ok()) state.SkipWithError("parse failed");
      benchmark::DoNotOptimize(f);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(texts.size()));
  state.SetBytesProcessed(state.iterations() * Bytes(texts));
}

void BM_ParseDataset(benchmark::State& state) {
  const int d = static_cast<int>(state.range(0));
  state.SetLabel(kDomains[d]);
  ParseAll(state, GetCorpus().raw[d], *DatasetDialect(kDomains[d]));
}
BENCHMARK(BM_ParseDataset)->DenseRange(0, 2);

void BM_ParseSpot(benchmark::State& state) {
  ParseAll(state, GetCorpus().spot, ParseOptions{Syntax::kSpot, {}, {}});
}
BENCHMARK(BM_ParseSpot);

void BM_ParseLbt(benchmark::State& state) {
  ParseAll(state, GetCorpus().lbt, ParseOptions{Syntax::kLbt, {}, {}});
}
BENCHMARK(BM_ParseLbt);

void BM_ParseAutoLbt(benchmark::State& state) {
  // kAuto on prefix text: the infix attempt fails first.
  ParseAll(state, GetCorpus().lbt, ParseOptions{Syntax::kAuto, {}, {}});
}
BENCHMARK(BM_ParseAutoLbt);

void BM_ParseSpotWarm(benchmark::State& state) {
  std::vector<Formula> alive;
  for (const std::string& s : GetCorpus().spot) alive.push_back(*ParseFormula(s, Syntax::kSpot));
  ParseAll(state, GetCorpus().spot, ParseOptions{Syntax::kSpot, {}, {}});
}
BENCHMARK(BM_ParseSpotWarm);

template <std::string (*Print)(const Formula&)>
void BM_Print(benchmark::State& state) {
  std::vector<Formula> formulas;
  for (const std::string& s : GetCorpus().spot) formulas.push_back(*ParseFormula(s, Syntax::kSpot));
  std::int64_t bytes = 0;
  for (auto _ : state) {
    for (const Formula& f : formulas) {
      std::string text = Print(f);
      bytes += static_cast<std::int64_t>(text.size());
      benchmark::DoNotOptimize(text);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(formulas.size()));
  state.SetBytesProcessed(bytes);
}
BENCHMARK_TEMPLATE(BM_Print, ToSpot)->Name("BM_ToSpot");
BENCHMARK_TEMPLATE(BM_Print, ToLbt)->Name("BM_ToLbt");

void BM_ParseLargeRandom(benchmark::State& state) {
  std::mt19937_64 rng(1);
  const std::vector<std::string> aps = {"a", "b", "c", "d", "e", "f"};
  const std::vector<std::string> texts = {
      ToSpot(RandomFormula(rng, aps, static_cast<int>(state.range(0))))};
  ParseAll(state, texts, ParseOptions{Syntax::kSpot, {}, {}});
}
BENCHMARK(BM_ParseLargeRandom)->Arg(100)->Arg(900);

}  // namespace
}  // namespace ltlcg::ltl
