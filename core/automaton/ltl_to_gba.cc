#include "core/automaton/ltl_to_gba.h"

#include <algorithm>
#include <deque>
#include <set>
#include <tuple>

#include "absl/container/flat_hash_map.h"
#include "absl/container/flat_hash_set.h"
#include "absl/strings/str_cat.h"
#include "core/ltl/simplify.h"

namespace ltlcg::automaton {
namespace {

using ltl::Formula;
using ltl::Op;

// One partially expanded term of a state's expansion.
struct Branch {
  std::vector<Formula> todo;
  absl::flat_hash_set<std::uint64_t> done;  // formula ids already unfolded in this term
  std::vector<std::int32_t> positive, negative;
  std::vector<Formula> next;
  std::vector<std::int32_t> postponed;
};

void SortUnique(std::vector<std::int32_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

class Tableau {
 public:
  Tableau(const Formula& nnf, const BuchiLimits& limits, const CancelToken* cancel)
      : limits_(limits), cancel_(cancel) {
    gba_.propositions = nnf.Propositions();
    for (std::size_t i = 0; i < gba_.propositions.size(); ++i) {
      ap_index_.emplace(gba_.propositions[i], static_cast<std::int32_t>(i));
    }
    std::vector<Formula> init;
    if (!nnf.is_true()) init.push_back(nnf);
    StateOf(std::move(init));
  }

  absl::StatusOr<Gba> Run() {
    std::int64_t num_edges = 0;
    for (std::size_t q = 0; q < gba_.states.size(); ++q) {
      if (cancel_ != nullptr) {
        if (absl::Status s = cancel_->Check(); !s.ok()) return s;
      }
      std::vector<Branch> terms;
      if (absl::Status s = Expand(gba_.states[q], &terms); !s.ok()) return s;
      std::vector<Gba::Edge> out;
      std::set<std::tuple<std::int32_t, std::vector<std::int32_t>, std::vector<std::int32_t>,
                          std::vector<std::int32_t>>>
          seen;
      for (Branch& t : terms) {
        std::sort(t.next.begin(), t.next.end());
        t.next.erase(std::unique(t.next.begin(), t.next.end()), t.next.end());
        SortUnique(t.positive);
        SortUnique(t.negative);
        SortUnique(t.postponed);
        Gba::Edge e;
        e.dst = StateOf(std::move(t.next));
        e.positive = std::move(t.positive);
        e.negative = std::move(t.negative);
        e.postponed = std::move(t.postponed);
        if (!seen.emplace(e.dst, e.positive, e.negative, e.postponed).second) continue;
        out.push_back(std::move(e));
      }
      num_edges += static_cast<std::int64_t>(out.size());
      gba_.edges[q] = std::move(out);
      if (gba_.num_states() > limits_.max_states) {
        return absl::ResourceExhaustedError(
            absl::StrCat("Büchi translation: more than ", limits_.max_states, " states"));
      }
      if (num_edges > limits_.max_edges) {
        return absl::ResourceExhaustedError(
            absl::StrCat("Büchi translation: more than ", limits_.max_edges, " edges"));
      }
    }
    return std::move(gba_);
  }

 private:
  std::int32_t StateOf(std::vector<Formula> obligations) {
    auto [it, inserted] = state_index_.try_emplace(obligations, gba_.num_states());
    if (inserted) {
      gba_.states.push_back(std::move(obligations));
      gba_.edges.emplace_back();
    }
    return it->second;
  }

  std::int32_t EventualityIndex(const Formula& f) {
    auto [it, inserted] = eventuality_index_.try_emplace(
        f.id(), static_cast<std::int32_t>(gba_.eventualities.size()));
    if (inserted) gba_.eventualities.push_back(f);
    return it->second;
  }

  // Adds literal p (or !p) to the branch; false if it contradicts the branch.
  static bool AddLiteral(Branch& b, std::int32_t p, bool positive) {
    auto& opposite = positive ? b.negative : b.positive;
    if (std::find(opposite.begin(), opposite.end(), p) != opposite.end()) return false;
    (positive ? b.positive : b.negative).push_back(p);
    return true;
  }

  // Depth-first expansion of the conjunction `state` into its terms.
  absl::Status Expand(const std::vector<Formula>& state, std::vector<Branch>* terms) {
    std::vector<Branch> stack(1);
    stack[0].todo = state;
    std::int64_t steps = 0;
    while (!stack.empty()) {
      Branch b = std::move(stack.back());
      stack.pop_back();
      bool alive = true;
      while (alive && !b.todo.empty()) {
        if (++steps > limits_.max_edges) {
          return absl::ResourceExhaustedError(absl::StrCat(
              "Büchi translation: expansion of one state exceeds ", limits_.max_edges, " steps"));
        }
        Formula f = std::move(b.todo.back());
        b.todo.pop_back();
        if (!b.done.insert(f.id()).second) continue;
        // Fork: `alt` is the other alternative of a disjunctive unfolding, explored later.
        auto fork = [&](auto&& make_alternative) {
          Branch alt = b;
          make_alternative(alt);
          stack.push_back(std::move(alt));
        };
        switch (f.op()) {
          case Op::kTrue:
            break;
          case Op::kFalse:
            alive = false;
            break;
          case Op::kAp:
            alive = AddLiteral(b, ap_index_.at(f.ap_name()), true);
            break;
          case Op::kNot:
            if (!f.child(0).is_ap()) {
              return absl::InternalError("Büchi translation: input is not in negation normal form");
            }
            alive = AddLiteral(b, ap_index_.at(f.child(0).ap_name()), false);
            break;
          case Op::kAnd:
            for (const Formula& c : f.children()) b.todo.push_back(c);
            break;
          case Op::kOr:
            // Alternatives 2..n go on the stack (last first, so they pop in order).
            for (std::size_t i = f.num_children(); i-- > 1;) {
              fork([&](Branch& alt) { alt.todo.push_back(f.child(i)); });
            }
            b.todo.push_back(f.child(0));
            break;
          case Op::kNext:
            b.next.push_back(f.child(0));
            break;
          case Op::kGlobally:
            b.todo.push_back(f.child(0));
            b.next.push_back(f);
            break;
          case Op::kFinally: {
            const std::int32_t ev = EventualityIndex(f);
            fork([&](Branch& alt) {
              alt.next.push_back(f);
              alt.postponed.push_back(ev);
            });
            b.todo.push_back(f.child(0));
            break;
          }
          case Op::kUntil: {
            const std::int32_t ev = EventualityIndex(f);
            fork([&](Branch& alt) {
              alt.todo.push_back(f.child(0));
              alt.next.push_back(f);
              alt.postponed.push_back(ev);
            });
            b.todo.push_back(f.child(1));
            break;
          }
          case Op::kWeakUntil:
            fork([&](Branch& alt) {
              alt.todo.push_back(f.child(0));
              alt.next.push_back(f);
            });
            b.todo.push_back(f.child(1));
            break;
          case Op::kRelease:
            fork([&](Branch& alt) {
              alt.todo.push_back(f.child(1));
              alt.next.push_back(f);
            });
            b.todo.push_back(f.child(0));
            b.todo.push_back(f.child(1));
            break;
          case Op::kImplies:
          case Op::kEquiv:
            return absl::InternalError("Büchi translation: input is not in negation normal form");
        }
      }
      if (alive) terms->push_back(std::move(b));
    }
    return absl::OkStatus();
  }

  BuchiLimits limits_;
  const CancelToken* cancel_;
  Gba gba_;
  absl::flat_hash_map<std::string, std::int32_t> ap_index_;
  // Keys are sorted by the structural order, so state numbering does not depend on history.
  absl::flat_hash_map<std::vector<Formula>, std::int32_t> state_index_;
  absl::flat_hash_map<std::uint64_t, std::int32_t> eventuality_index_;
};

}  // namespace

absl::StatusOr<Gba> TranslateToGba(const ltl::Formula& formula, const BuchiLimits& limits,
                                   const CancelToken* cancel) {
  if (formula.tree_size() > limits.max_formula_size) {
    return absl::ResourceExhaustedError(absl::StrCat("Büchi translation: formula has ",
                                                     formula.tree_size(), " nodes, limit ",
                                                     limits.max_formula_size));
  }
  return Tableau(ltl::ToNnf(formula), limits, cancel).Run();
}

}  // namespace ltlcg::automaton
