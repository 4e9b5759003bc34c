// libFuzzer target for the LTL parsers. For every input, in Spot, LBT (plain and with
// dialect letters) and auto syntax: parsing must return a formula or an error, never crash;
// anything that parses must print back, in both syntaxes, to text that parses to the
// identical formula; NNF and Simplify must agree with the formula on a few lasso words.
// Any violation aborts.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/match.h"
#include "core/ltl/lasso_eval.h"
#include "core/ltl/parser.h"
#include "core/ltl/printer.h"
#include "core/ltl/simplify.h"

namespace {

using namespace ltlcg::ltl;

[[noreturn]] void Fail(const char* what, std::string_view input, const std::string& detail) {
  std::fprintf(stderr, "%s\ninput: %.*s\n%s\n", what, static_cast<int>(input.size()), input.data(),
               detail.c_str());
  std::abort();
}

// How deep the operators of ToLbt(f) nest: its printer writes an n-ary & or | as a balanced
// tree of binary ones, ceil(log2 n) levels deep, where the formula itself counts one level.
std::size_t LbtDepth(const Formula& f, absl::flat_hash_map<std::uint64_t, std::size_t>* memo) {
  if (auto it = memo->find(f.id()); it != memo->end()) return it->second;
  std::size_t below = 0;
  for (const Formula& c : f.children()) below = std::max(below, LbtDepth(c, memo));
  std::size_t levels = f.num_children() > 0 ? 1 : 0;
  while ((std::size_t{1} << levels) < f.num_children()) ++levels;
  memo->emplace(f.id(), below + levels);
  return below + levels;
}

void CheckRoundTrip(const Formula& f, std::string_view input) {
  const std::string spot = ToSpot(f), lbt = ToLbt(f);
  ParseOptions big;  // the printed text may be longer and deeper than the input
  big.limits.max_length = 1 << 24;
  big.limits.max_depth = f.depth() + 16;
  big.limits.max_nodes = 1 << 24;
  big.syntax = Syntax::kSpot;
  absl::StatusOr<Formula> s = ParseFormula(spot, big);
  if (!s.ok() || *s != f) Fail("ToSpot does not round-trip", input, spot);
  absl::flat_hash_map<std::uint64_t, std::size_t> memo;
  big.limits.max_depth = LbtDepth(f, &memo) + 16;
  big.syntax = Syntax::kLbt;
  absl::StatusOr<Formula> l = ParseFormula(lbt, big);
  if (!l.ok() || *l != f) Fail("ToLbt does not round-trip", input, lbt);
}

void CheckRewrites(const Formula& f, std::string_view input) {
  if (f.tree_size() > 300) return;  // keep executions fast
  const std::vector<std::string> aps = f.Propositions();
  const Formula nnf = ToNnf(f), simple = Simplify(f);
  // Three lassos over the formula's own propositions: nothing, everything, alternating.
  std::vector<Letter> words[3][2];
  Letter all(aps.begin(), aps.end()), half;
  for (std::size_t i = 0; i < aps.size(); i += 2) half.push_back(aps[i]);
  words[0][1] = {Letter{}};
  words[1][0] = {half};
  words[1][1] = {all, Letter{}};
  words[2][0] = {all, Letter{}};
  words[2][1] = {half, all};
  for (auto& w : words) {
    const bool v = EvaluateOnLasso(f, w[0], w[1]);
    if (EvaluateOnLasso(nnf, w[0], w[1]) != v)
      Fail("ToNnf changed the meaning", input, ToSpot(nnf));
    if (EvaluateOnLasso(simple, w[0], w[1]) != v) {
      Fail("Simplify changed the meaning", input, ToSpot(simple));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  ParseOptions options[4];
  options[0].syntax = Syntax::kSpot;
  options[1].syntax = Syntax::kLbt;
  options[2].syntax = Syntax::kLbt;
  options[2].prefix_letter_aps = {"B", "R", "Y", "C", "X", "Z"};
  options[3].syntax = Syntax::kAuto;
  std::vector<Formula> checked;  // the syntaxes often agree; check each formula once
  for (const ParseOptions& o : options) {
    absl::StatusOr<Formula> f = ParseFormula(input, o);
    if (!f.ok()) {
      // Every rejection is a clear InvalidArgument naming a column or a limit.
      const absl::string_view msg = f.status().message();
      const bool clear = absl::StartsWith(msg, "column ") || absl::StartsWith(msg, "formula ");
      if (f.status().code() != absl::StatusCode::kInvalidArgument || !clear) {
        Fail("unexpected error status", input, f.status().ToString());
      }
      continue;
    }
    if (std::find(checked.begin(), checked.end(), *f) != checked.end()) continue;
    checked.push_back(*f);
    CheckRoundTrip(*f, input);
    CheckRewrites(*f, input);
  }
  return 0;
}
