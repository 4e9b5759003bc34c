#include "core/ltl/lasso_eval.h"

#include <algorithm>

#include "core/ltl/internal/dag.h"

namespace ltlcg::ltl {
namespace {

using Values = std::vector<char>;  // truth value at every lasso position

class Lasso {
 public:
  Lasso(const std::vector<Letter>& prefix, const std::vector<Letter>& loop)
      : prefix_(prefix), loop_(loop.empty() ? kEmptyLoop : loop) {}

  std::size_t size() const { return prefix_.size() + loop_.size(); }
  std::size_t loop_start() const { return prefix_.size(); }
  std::size_t succ(std::size_t i) const { return i + 1 < size() ? i + 1 : loop_start(); }
  bool Holds(std::size_t i, const std::string& ap) const {
    const Letter& l = i < prefix_.size() ? prefix_[i] : loop_[i - prefix_.size()];
    return std::find(l.begin(), l.end(), ap) != l.end();
  }

  // a U b (weak: a W b) at every position. At a loop position, walk once around the loop:
  // the first b decides true, the first !a before any b decides false, and a loop of a's
  // without b repeats forever (false for U, true for W). At a prefix position, the expansion
  // law a U b = b | (a & X(a U b)) from the last prefix position backwards.
  Values Until(const Values& a, const Values& b, bool weak) const {
    Values v(size(), 0);
    for (std::size_t j = loop_start(); j < size(); ++j) {
      bool result = weak;
      std::size_t i = j;
      for (std::size_t step = 0; step < loop_.size(); ++step, i = succ(i)) {
        if (b[i]) {
          result = true;
          break;
        }
        if (!a[i]) {
          result = false;
          break;
        }
      }
      v[j] = result;
    }
    for (std::size_t i = loop_start(); i-- > 0;) v[i] = b[i] || (a[i] && v[i + 1]);
    return v;
  }

 private:
  static inline const std::vector<Letter> kEmptyLoop{Letter{}};
  const std::vector<Letter>& prefix_;
  const std::vector<Letter>& loop_;
};

Values Negate(Values v) {
  for (char& x : v) x = !x;
  return v;
}

}  // namespace

bool EvaluateOnLasso(const Formula& f, const std::vector<Letter>& prefix,
                     const std::vector<Letter>& loop) {
  const Lasso w(prefix, loop);
  const std::size_t n = w.size();
  const internal::Dag dag = internal::CollectDag(f);
  std::vector<Values> val(dag.nodes.size());
  const Values all_true(n, 1), all_false(n, 0);
  for (std::size_t k = 0; k < dag.nodes.size(); ++k) {
    const Formula& g = dag.nodes[k];
    auto arg = [&](std::size_t c) -> const Values& { return val[dag.IndexOf(g.child(c))]; };
    Values v(n, 0);
    switch (g.op()) {
      case Op::kTrue:
        v = all_true;
        break;
      case Op::kFalse:
        break;
      case Op::kAp:
        for (std::size_t i = 0; i < n; ++i) v[i] = w.Holds(i, g.ap_name());
        break;
      case Op::kNot:
        v = Negate(arg(0));
        break;
      case Op::kAnd:
        v = all_true;
        for (std::size_t c = 0; c < g.num_children(); ++c) {
          for (std::size_t i = 0; i < n; ++i) v[i] = v[i] && arg(c)[i];
        }
        break;
      case Op::kOr:
        for (std::size_t c = 0; c < g.num_children(); ++c) {
          for (std::size_t i = 0; i < n; ++i) v[i] = v[i] || arg(c)[i];
        }
        break;
      case Op::kImplies:
        for (std::size_t i = 0; i < n; ++i) v[i] = !arg(0)[i] || arg(1)[i];
        break;
      case Op::kEquiv:
        for (std::size_t i = 0; i < n; ++i) v[i] = arg(0)[i] == arg(1)[i];
        break;
      case Op::kNext:
        for (std::size_t i = 0; i < n; ++i) v[i] = arg(0)[w.succ(i)];
        break;
      case Op::kFinally:
        v = w.Until(all_true, arg(0), /*weak=*/false);
        break;
      case Op::kGlobally:
        v = w.Until(arg(0), all_false, /*weak=*/true);
        break;
      case Op::kUntil:
        v = w.Until(arg(0), arg(1), /*weak=*/false);
        break;
      case Op::kWeakUntil:
        v = w.Until(arg(0), arg(1), /*weak=*/true);
        break;
      case Op::kRelease:  // a R b = !(!a U !b)
        v = Negate(w.Until(Negate(arg(0)), Negate(arg(1)), /*weak=*/false));
        break;
    }
    val[k] = std::move(v);
  }
  return val.back()[0];
}

bool EvaluateOnStutteredWord(const Formula& f, const std::vector<Letter>& word) {
  if (word.empty()) return EvaluateOnLasso(f, {}, {Letter{}});
  const std::vector<Letter> prefix(word.begin(), word.end() - 1);
  return EvaluateOnLasso(f, prefix, {word.back()});
}

}  // namespace ltlcg::ltl
