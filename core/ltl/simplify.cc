// Bottom-up rewriting over the formula DAG (internal/dag.h): every distinct subformula is
// rebuilt once from its already rewritten children, so shared subformulas cost nothing extra
// and nothing recurses on the C stack.
#include "core/ltl/simplify.h"

#include "absl/container/flat_hash_set.h"
#include "core/ltl/internal/dag.h"

namespace ltlcg::ltl {
namespace {

// Rebuilds each node of f's DAG from the rebuilt children; build(node, kids) gives the new
// node. Returns the rebuilt root.
template <typename Build>
Formula RebuildBottomUp(const Formula& f, Build build) {
  const internal::Dag dag = internal::CollectDag(f);
  std::vector<Formula> out(dag.nodes.size());
  std::vector<Formula> kids;
  for (std::size_t k = 0; k < dag.nodes.size(); ++k) {
    const Formula& g = dag.nodes[k];
    kids.clear();
    for (const Formula& c : g.children()) kids.push_back(out[dag.IndexOf(c)]);
    out[k] = build(g, kids);
  }
  return out.back();
}

// G F x and F G x hold at a position iff they hold at every later one, so X, F and G leave
// them unchanged.
bool SuffixInvariant(const Formula& f) {
  if (f.is_constant()) return true;
  if (f.num_children() != 1) return false;
  const Op inner = f.child(0).op();
  return (f.op() == Op::kGlobally && inner == Op::kFinally) ||
         (f.op() == Op::kFinally && inner == Op::kGlobally);
}

// Operands of an n-ary & (| when is_and is false) after merging same-operator temporal
// children (G a & G b = G(a & b), X a & X b = X(a & b); F a | F b = F(a | b),
// X a | X b = X(a | b)), placed where the first merged child was. Sets *complementary if
// some operand is the negation of another (a & !a = false, a | !a = true).
std::vector<Formula> MergeOperands(const std::vector<Formula>& kids, bool is_and,
                                   bool* complementary) {
  const Op spread = is_and ? Op::kGlobally : Op::kFinally;
  std::vector<Formula> spread_args, next_args;
  absl::flat_hash_set<std::uint64_t> ids;
  for (const Formula& k : kids) {
    ids.insert(k.id());
    if (k.op() == spread) spread_args.push_back(k.child(0));
    if (k.op() == Op::kNext) next_args.push_back(k.child(0));
  }
  *complementary = false;
  for (const Formula& k : kids) {
    if (k.op() == Op::kNot && ids.contains(k.child(0).id())) *complementary = true;
  }
  auto join = [is_and](std::vector<Formula> v) {
    return is_and ? Formula::And(std::move(v)) : Formula::Or(std::move(v));
  };
  std::vector<Formula> out;
  bool spread_done = false, next_done = false;
  for (const Formula& k : kids) {
    if (k.op() == spread && spread_args.size() > 1) {
      if (!spread_done) out.push_back(Formula::Make(spread, {join(spread_args)}));
      spread_done = true;
    } else if (k.op() == Op::kNext && next_args.size() > 1) {
      if (!next_done) out.push_back(Formula::Next(join(next_args)));
      next_done = true;
    } else {
      out.push_back(k);
    }
  }
  return out;
}

// Syntactic implication: true only when a -> b is valid in LTL (false: not shown). The rules of
// Somenzi & Bloem (CAV 2000) as Spot uses them: structure of & and |, a -> F a, G a -> a (and G a
// -> G b, X b when G a -> b, because G a holds at every later position), X a -> X b, a U b -> c
// when a -> c and b -> c, F a -> F b when a -> F b. `budget` bounds the recursion (each call
// spends one) so the check stays cheap on wide formulas; running out answers false.
bool Implies(const Formula& a, const Formula& b, int& budget) {
  if (a == b || a.is_false() || b.is_true()) return true;
  if (--budget < 0) return false;
  // Splitting the disjunctions of b or the conjunctions of a first is incomplete only in
  // combination with the rules below, never unsound.
  if (a.op() == Op::kOr) {
    for (const Formula& c : a.children()) {
      if (!Implies(c, b, budget)) return false;
    }
    return true;
  }
  if (b.op() == Op::kAnd) {
    for (const Formula& c : b.children()) {
      if (!Implies(a, c, budget)) return false;
    }
    return true;
  }
  if (b.op() == Op::kOr) {
    for (const Formula& c : b.children()) {
      if (Implies(a, c, budget)) return true;
    }
  }
  if (a.op() == Op::kAnd) {
    for (const Formula& c : a.children()) {
      if (Implies(c, b, budget)) return true;
    }
  }
  switch (b.op()) {
    case Op::kFinally:
      if (Implies(a, b.child(0), budget)) return true;  // a -> b1 -> F b1
      break;
    case Op::kUntil:
    case Op::kWeakUntil:
      if (Implies(a, b.child(1), budget)) return true;  // a -> b2 -> b1 U b2
      break;
    case Op::kGlobally:
      if (a.op() == Op::kGlobally && Implies(a, b.child(0), budget)) return true;
      break;
    case Op::kNext:
      if (a.op() == Op::kGlobally && Implies(a, b.child(0), budget)) return true;
      if (a.op() == Op::kNext && Implies(a.child(0), b.child(0), budget)) return true;
      break;
    default:
      break;
  }
  switch (a.op()) {
    case Op::kGlobally:
      return Implies(a.child(0), b, budget);  // G a1 -> a1
    case Op::kFinally:
      // F a1 -> F b1 when a1 -> F b1 (F b1 at a later position holds now).
      return b.op() == Op::kFinally && Implies(a.child(0), b, budget);
    case Op::kNext:
      return b.op() == Op::kFinally && Implies(a.child(0), b, budget);
    case Op::kUntil:
      // At the first position a1 U a2 gives a1 or a2; and it eventually gives a2.
      if (Implies(a.child(0), b, budget) && Implies(a.child(1), b, budget)) return true;
      return b.op() == Op::kFinally && Implies(a.child(1), b, budget);
    default:
      return false;
  }
}

// Operands of an n-ary & (| when is_and is false) without the ones another operand makes
// redundant: in a | b, a goes when a -> b; in a & b, b goes when a -> b. Of two equivalent
// operands the first stays. O(n^2) implication checks of bounded cost.
std::vector<Formula> DropImpliedOperands(const std::vector<Formula>& kids, bool is_and) {
  std::vector<bool> dropped(kids.size(), false);
  for (std::size_t i = 0; i < kids.size(); ++i) {
    for (std::size_t j = 0; j < kids.size() && !dropped[i]; ++j) {
      if (i == j || dropped[j]) continue;
      int budget = 64;
      const bool redundant =
          is_and ? Implies(kids[j], kids[i], budget) : Implies(kids[i], kids[j], budget);
      if (!redundant) continue;
      // Equivalent operands: keep the earlier one.
      int back = 64;
      const bool equivalent =
          is_and ? Implies(kids[i], kids[j], back) : Implies(kids[j], kids[i], back);
      if (!equivalent || j < i) dropped[i] = true;
    }
  }
  std::vector<Formula> out;
  for (std::size_t i = 0; i < kids.size(); ++i) {
    if (!dropped[i]) out.push_back(kids[i]);
  }
  return out;
}

Formula SimplifyNode(const Formula& g, const std::vector<Formula>& k) {
  switch (g.op()) {
    case Op::kTrue:
    case Op::kFalse:
    case Op::kAp:
      return g;
    case Op::kNot:
      return Formula::Not(k[0]);
    case Op::kNext:
      if (SuffixInvariant(k[0])) return k[0];
      return Formula::Next(k[0]);
    case Op::kFinally: {
      const Formula& a = k[0];
      if (a.op() == Op::kFinally || SuffixInvariant(a)) return a;     // FF a = F a
      if (a.op() == Op::kUntil) return Formula::Finally(a.child(1));  // F(a U b) = F b
      if (a.op() == Op::kGlobally && a.child(0).op() == Op::kNext) {  // FGX a = FG a
        return Formula::Finally(Formula::Globally(a.child(0).child(0)));
      }
      return Formula::Finally(a);
    }
    case Op::kGlobally: {
      const Formula& a = k[0];
      if (a.op() == Op::kGlobally || SuffixInvariant(a)) return a;       // GG a = G a
      if (a.op() == Op::kRelease) return Formula::Globally(a.child(1));  // G(a R b) = G b
      if (a.op() == Op::kFinally && a.child(0).op() == Op::kNext) {      // GFX a = GF a
        return Formula::Globally(Formula::Finally(a.child(0).child(0)));
      }
      return Formula::Globally(a);
    }
    case Op::kUntil:
      if (k[1].op() == Op::kFinally) return k[1];         // a U F b = F b
      if (k[0].is_true()) return Formula::Finally(k[1]);  // true U b = F b
      return Formula::Until(k[0], k[1]);
    case Op::kRelease:
      if (k[1].op() == Op::kGlobally) return k[1];          // a R G b = G b
      if (k[0].is_false()) return Formula::Globally(k[1]);  // false R b = G b
      return Formula::Release(k[0], k[1]);
    case Op::kWeakUntil:
      if (k[1].is_false()) return Formula::Globally(k[0]);  // a W false = G a
      if (k[0].is_true()) return Formula::True();           // true W b = true
      return Formula::WeakUntil(k[0], k[1]);
    case Op::kImplies:
      return Formula::Implies(k[0], k[1]);
    case Op::kEquiv:
      return Formula::Equiv(k[0], k[1]);
    case Op::kAnd:
    case Op::kOr: {
      const bool is_and = g.op() == Op::kAnd;
      bool complementary = false;
      std::vector<Formula> merged =
          MergeOperands(DropImpliedOperands(k, is_and), is_and, &complementary);
      if (complementary) return Formula::Constant(!is_and);
      return is_and ? Formula::And(std::move(merged)) : Formula::Or(std::move(merged));
    }
  }
  return g;
}

}  // namespace

Formula ToNnf(const Formula& f) {
  // pos[k] / neg[k]: NNF of the k-th DAG node and of its negation.
  const internal::Dag dag = internal::CollectDag(f);
  std::vector<Formula> pos(dag.nodes.size()), neg(dag.nodes.size());
  std::vector<Formula> p, n;
  for (std::size_t k = 0; k < dag.nodes.size(); ++k) {
    const Formula& g = dag.nodes[k];
    p.clear();
    n.clear();
    for (const Formula& c : g.children()) {
      p.push_back(pos[dag.IndexOf(c)]);
      n.push_back(neg[dag.IndexOf(c)]);
    }
    switch (g.op()) {
      case Op::kTrue:
      case Op::kFalse:
      case Op::kAp:
        pos[k] = g;
        neg[k] = Formula::Not(g);
        break;
      case Op::kNot:
        pos[k] = n[0];
        neg[k] = p[0];
        break;
      case Op::kAnd:
        pos[k] = Formula::And(p);
        neg[k] = Formula::Or(n);
        break;
      case Op::kOr:
        pos[k] = Formula::Or(p);
        neg[k] = Formula::And(n);
        break;
      case Op::kImplies:
        pos[k] = Formula::Or(n[0], p[1]);
        neg[k] = Formula::And(p[0], n[1]);
        break;
      case Op::kEquiv:
        pos[k] = Formula::Or(Formula::And(p[0], p[1]), Formula::And(n[0], n[1]));
        neg[k] = Formula::Or(Formula::And(p[0], n[1]), Formula::And(n[0], p[1]));
        break;
      case Op::kNext:
        pos[k] = Formula::Next(p[0]);
        neg[k] = Formula::Next(n[0]);
        break;
      case Op::kFinally:
        pos[k] = Formula::Finally(p[0]);
        neg[k] = Formula::Globally(n[0]);
        break;
      case Op::kGlobally:
        pos[k] = Formula::Globally(p[0]);
        neg[k] = Formula::Finally(n[0]);
        break;
      case Op::kUntil:
        pos[k] = Formula::Until(p[0], p[1]);
        neg[k] = Formula::Release(n[0], n[1]);
        break;
      case Op::kRelease:
        pos[k] = Formula::Release(p[0], p[1]);
        neg[k] = Formula::Until(n[0], n[1]);
        break;
      case Op::kWeakUntil:  // !(a W b) = !b U (!a & !b)
        pos[k] = Formula::WeakUntil(p[0], p[1]);
        neg[k] = Formula::Until(n[1], Formula::And(n[0], n[1]));
        break;
    }
  }
  return pos.back();
}

Formula Simplify(const Formula& f) {
  // Each rule makes the tree strictly smaller, so the passes reach a fixpoint.
  Formula cur = f;
  for (;;) {
    Formula next = RebuildBottomUp(cur, SimplifyNode);
    if (next == cur) return cur;
    cur = std::move(next);
  }
}

}  // namespace ltlcg::ltl
