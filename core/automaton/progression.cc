#include "core/automaton/progression.h"

#include <string_view>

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
  Formula Step(const Formula& f) {
    switch (f.op()) {
      case Op::kTrue:
      case Op::kFalse:
        return f;
      case Op::kAp:
        return Formula::Constant(letter_.contains(f.ap_name()));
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
      case Op::kNext:
        return f.child(0);
      case Op::kFinally:
        return Formula::Or(Run(f.child(0)), f);
      case Op::kGlobally:
        return Formula::And(Run(f.child(0)), f);
      case Op::kUntil:
      case Op::kWeakUntil:
        // f U g = g | (f & X(f U g)); W unfolds the same way, it only differs in acceptance.
        return Formula::Or(Run(f.child(1)), Formula::And(Run(f.child(0)), f));
      case Op::kRelease:
        // f R g = g & (f | X(f R g))
        return Formula::And(Run(f.child(1)), Formula::Or(Run(f.child(0)), f));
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
      case Op::kAp:
        return letter_.contains(f.ap_name());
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
      case Op::kNext:
      case Op::kFinally:
      case Op::kGlobally:
        return Run(f.child(0));
      case Op::kUntil:
      case Op::kRelease:
        return Run(f.child(1));
      case Op::kWeakUntil:
        return Run(f.child(0)) || Run(f.child(1));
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
