#include "core/automaton/bdd.h"

#include <algorithm>

namespace ltlcg::automaton {

Bdd::Bdd() {
  nodes_.push_back({kTerminalVar, kFalse, kFalse});
  nodes_.push_back({kTerminalVar, kTrue, kTrue});
}

Bdd::Ref Bdd::MakeNode(int v, Ref low, Ref high) {
  if (low == high) return low;  // reduction rule: a test with equal outcomes is no test
  auto [it, inserted] = unique_.try_emplace(std::make_tuple(v, low, high), 0);
  if (inserted) {
    it->second = static_cast<Ref>(nodes_.size());
    nodes_.push_back({v, low, high});
  }
  return it->second;
}

Bdd::Ref Bdd::Var(int v) { return MakeNode(v, kFalse, kTrue); }

Bdd::Ref Bdd::Ite(Ref f, Ref g, Ref h) {
  // Terminal cases first: they keep the recursion (bounded by the number of variables) short.
  if (f == kTrue) return g;
  if (f == kFalse) return h;
  if (g == h) return g;
  if (g == kTrue && h == kFalse) return f;
  auto key = std::make_tuple(f, g, h);
  if (auto it = ite_cache_.find(key); it != ite_cache_.end()) return it->second;
  const int v = std::min({var(f), var(g), var(h)});
  Ref hi = Ite(Cofactor(f, v, true), Cofactor(g, v, true), Cofactor(h, v, true));
  Ref lo = Ite(Cofactor(f, v, false), Cofactor(g, v, false), Cofactor(h, v, false));
  Ref r = MakeNode(v, lo, hi);
  ite_cache_.emplace(key, r);
  return r;
}

}  // namespace ltlcg::automaton
