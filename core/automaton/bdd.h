// A small reduced ordered binary decision diagram (ROBDD) package, one instance per automaton
// construction.
//
// Why not BuDDy: BuDDy keeps one process-wide node table, so the server's concurrent automaton
// builds would all serialise on one lock and the table would keep every variable ever created.
// An instance owned by one construction is thread-safe by ownership and frees everything when
// the construction ends. Formula progression needs only a few hundred nodes, so a plain
// unique table plus one if-then-else cache is enough.
//
// Nodes are canonical: two Refs are equal iff they denote the same Boolean function, which is
// what makes progression states "normalised modulo propositional equivalence".
// Variable order = variable number (smaller numbers nearer the root).
#pragma once

#include <cstdint>
#include <limits>
#include <tuple>
#include <vector>

#include "absl/container/flat_hash_map.h"

namespace ltlcg::automaton {

class Bdd {
 public:
  using Ref = std::int32_t;
  static constexpr Ref kFalse = 0;
  static constexpr Ref kTrue = 1;

  Bdd();

  // The function "variable v holds"; v >= 0.
  Ref Var(int v);
  Ref Not(Ref f) { return Ite(f, kFalse, kTrue); }
  Ref And(Ref f, Ref g) { return Ite(f, g, kFalse); }
  Ref Or(Ref f, Ref g) { return Ite(f, kTrue, g); }
  Ref Iff(Ref f, Ref g) { return Ite(f, g, Not(g)); }
  // if f then g else h. O(|f| * |g| * |h|) worst case, memoised.
  Ref Ite(Ref f, Ref g, Ref h);

  static bool IsConstant(Ref f) { return f == kFalse || f == kTrue; }
  int var(Ref f) const { return nodes_[f].var; }
  Ref low(Ref f) const { return nodes_[f].low; }
  Ref high(Ref f) const { return nodes_[f].high; }
  // Number of nodes ever created (the two terminals included); nodes are never freed.
  std::size_t num_nodes() const { return nodes_.size(); }

  // Value of f under the assignment value_of(var) -> bool. O(number of variables).
  template <typename ValueOf>
  bool Evaluate(Ref f, ValueOf&& value_of) const {
    while (!IsConstant(f)) f = value_of(var(f)) ? high(f) : low(f);
    return f == kTrue;
  }

 private:
  static constexpr int kTerminalVar = std::numeric_limits<int>::max();
  struct Node {
    int var;
    Ref low, high;
  };
  Ref MakeNode(int var, Ref low, Ref high);
  // Cofactor of f with respect to the top variable v (f itself if f does not test v).
  Ref Cofactor(Ref f, int v, bool value) const {
    if (var(f) != v) return f;
    return value ? high(f) : low(f);
  }

  std::vector<Node> nodes_;
  absl::flat_hash_map<std::tuple<int, Ref, Ref>, Ref> unique_;
  absl::flat_hash_map<std::tuple<Ref, Ref, Ref>, Ref> ite_cache_;
};

}  // namespace ltlcg::automaton
