#include "core/automaton/progression.h"

#include <string_view>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "absl/container/flat_hash_set.h"

namespace ltlcg::automaton {
namespace {

using ltl::Formula;
using ltl::Op;

class Progressor {
 public:
  explicit Progressor(const std::vector<std::string>& letter)
      : letter_(letter.begin(), letter.end()) {}

  Formula Run(const Formula& f) {
    if (auto it = memo_.find(f.id()); it != memo_.end()) return it->second;
    Formula r = Step(f);
    memo_.emplace(f.id(), r);
    return r;
  }

 private:
  // UnfoldAtom's algebra: formulas, with `self` the atom being unfolded.
  struct Algebra {
    using Value = Formula;
    Progressor& p;
    const Formula& self;
    Formula Constant(bool b) const { return Formula::Constant(b); }
    Formula Or(Formula a, Formula b) const { return Formula::Or(std::move(a), std::move(b)); }
    Formula And(Formula a, Formula b) const { return Formula::And(std::move(a), std::move(b)); }
    bool Holds(const Formula& ap) const { return p.letter_.contains(ap.ap_name()); }
    Formula Progressed(const Formula& operand) const { return p.Run(operand); }
    Formula Read(const Formula& operand) const { return operand; }
    Formula Self() const { return self; }
  };

  Formula Step(const Formula& f) {
    switch (f.op()) {
      case Op::kTrue:
      case Op::kFalse:
        return f;
      case Op::kNot:
        return Formula::Not(Run(f.child(0)));
      case Op::kAnd:
      case Op::kOr: {
        std::vector<Formula> kids;
        kids.reserve(f.num_children());
        for (const Formula& c : f.children()) kids.push_back(Run(c));
        return f.op() == Op::kAnd ? Formula::And(std::move(kids)) : Formula::Or(std::move(kids));
      }
      case Op::kImplies:
        return Formula::Implies(Run(f.child(0)), Run(f.child(1)));
      case Op::kEquiv:
        return Formula::Equiv(Run(f.child(0)), Run(f.child(1)));
      case Op::kAp:
      case Op::kNext:
      case Op::kFinally:
      case Op::kGlobally:
      case Op::kUntil:
      case Op::kWeakUntil:
      case Op::kRelease: {
        Algebra alg{*this, f};
        return UnfoldAtom(f, alg);
      }
    }
    return f;
  }

  absl::flat_hash_set<std::string_view> letter_;
  absl::flat_hash_map<std::uint64_t, Formula> memo_;
};

class ConstantWordEvaluator {
 public:
  explicit ConstantWordEvaluator(const std::vector<std::string>& letter)
      : letter_(letter.begin(), letter.end()) {}

  bool Run(const Formula& f) {
    if (auto it = memo_.find(f.id()); it != memo_.end()) return it->second;
    bool r = Step(f);
    memo_.emplace(f.id(), r);
    return r;
  }

 private:
  bool Step(const Formula& f) {
    switch (f.op()) {
      case Op::kTrue:
        return true;
      case Op::kFalse:
        return false;
      case Op::kNot:
        return !Run(f.child(0));
      case Op::kAnd:
        for (const Formula& c : f.children()) {
          if (!Run(c)) return false;
        }
        return true;
      case Op::kOr:
        for (const Formula& c : f.children()) {
          if (Run(c)) return true;
        }
        return false;
      case Op::kImplies:
        return !Run(f.child(0)) || Run(f.child(1));
      case Op::kEquiv:
        return Run(f.child(0)) == Run(f.child(1));
      case Op::kAp:
      case Op::kNext:
      case Op::kFinally:
      case Op::kGlobally:
      case Op::kUntil:
      case Op::kWeakUntil:
      case Op::kRelease:
        return AtomHoldsOnConstantWord(
            f, [&](const Formula& ap) { return letter_.contains(ap.ap_name()); },
            [&](const Formula& operand) { return Run(operand); });
    }
    return false;
  }

  absl::flat_hash_set<std::string_view> letter_;
  absl::flat_hash_map<std::uint64_t, bool> memo_;
};

}  // namespace

ltl::Formula Progress(const ltl::Formula& obligation, const std::vector<std::string>& letter) {
  return Progressor(letter).Run(obligation);
}

bool HoldsOnConstantWord(const ltl::Formula& obligation, const std::vector<std::string>& letter) {
  return ConstantWordEvaluator(letter).Run(obligation);
}

}  // namespace ltlcg::automaton
