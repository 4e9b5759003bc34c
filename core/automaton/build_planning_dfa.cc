#include "core/automaton/build_planning_dfa.h"

#include <algorithm>
#include <cstdint>
#include <string_view>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/str_cat.h"
#include "core/automaton/bdd.h"
#include "core/automaton/minimize_dfa.h"
#include "core/automaton/progression.h"
#include "core/automaton/sink_states.h"

namespace ltlcg::automaton {
namespace {

using ltl::Formula;
using ltl::Op;
using Letter = std::vector<std::string>;

// Obligations as BDDs over atoms (propositions and temporal subformulas: everything that is not
// a Boolean connective), with progression and the constant-word test lifted from atoms
// (progression.h) to BDDs. Both are homomorphic over the Boolean connectives, so progressing a
// BDD is composing it with the progressed atoms, memoised per letter.
class ObligationSpace {
 public:
  ObligationSpace(std::vector<Letter> letters, std::int64_t max_nodes)
      : letters_(std::move(letters)), compose_memo_(letters_.size()), max_nodes_(max_nodes) {}

  Bdd::Ref FromFormula(const Formula& f) {
    if (auto it = from_formula_memo_.find(f.id()); it != from_formula_memo_.end()) {
      return it->second;
    }
    Bdd::Ref r;
    switch (f.op()) {
      case Op::kTrue:
        r = Bdd::kTrue;
        break;
      case Op::kFalse:
        r = Bdd::kFalse;
        break;
      case Op::kNot:
        r = bdd_.Not(FromFormula(f.child(0)));
        break;
      case Op::kAnd:
      case Op::kOr: {
        r = f.op() == Op::kAnd ? Bdd::kTrue : Bdd::kFalse;
        for (const Formula& c : f.children()) {
          r = f.op() == Op::kAnd ? bdd_.And(r, FromFormula(c)) : bdd_.Or(r, FromFormula(c));
        }
        break;
      }
      case Op::kImplies:
        r = bdd_.Or(bdd_.Not(FromFormula(f.child(0))), FromFormula(f.child(1)));
        break;
      case Op::kEquiv:
        r = bdd_.Iff(FromFormula(f.child(0)), FromFormula(f.child(1)));
        break;
      default:
        r = bdd_.Var(AtomVar(f));
        break;
    }
    from_formula_memo_.emplace(f.id(), r);
    return r;
  }

  // Obligation after reading letter `c` in obligation `r`.
  Bdd::Ref Progress(Bdd::Ref r, int c) {
    if (Bdd::IsConstant(r)) return r;
    auto& memo = compose_memo_[c];
    if (auto it = memo.find(r); it != memo.end()) return it->second;
    const int v = bdd_.var(r);
    const Bdd::Ref hi = bdd_.high(r), lo = bdd_.low(r);
    Bdd::Ref result = bdd_.Ite(AtomProgress(v, c), Progress(hi, c), Progress(lo, c));
    memo.emplace(r, result);
    return result;
  }

  // Stopping on letter `c` forever satisfies obligation `r`.
  bool HoldsOnConstant(Bdd::Ref r, int c) {
    return bdd_.Evaluate(r, [&](int v) { return AtomConstant(v, c); });
  }

  absl::Status CheckSize() const {
    if (static_cast<std::int64_t>(bdd_.num_nodes()) > max_nodes_) {
      return absl::ResourceExhaustedError(
          absl::StrCat("planning automaton: obligation space exceeds ", max_nodes_, " BDD nodes"));
    }
    return absl::OkStatus();
  }

 private:
  int AtomVar(const Formula& f) {
    auto [it, inserted] = atom_var_.try_emplace(f.id(), static_cast<int>(atoms_.size()));
    if (inserted) {
      atoms_.push_back(f);
      atom_progress_.emplace_back(letters_.size(), kUnset);
      atom_constant_.emplace_back(letters_.size(), -1);
    }
    return it->second;
  }

  // Progression of atom v by letter c: progression.h's UnfoldAtom over BDDs, so an atom's
  // progression is built from its operands' progressions, BDDs over smaller atoms, and each atom
  // is progressed once per letter. (Progressing the atom as a formula would unfold every nested
  // atom again: F(a & F(b & F c)) re-progresses F(b & F c) and F c, quadratic in the depth.)
  Bdd::Ref AtomProgress(int v, int c) {
    if (atom_progress_[v][c] == kUnset) {
      // The BDD and the atom tables grow below, so work on a copy of the atom.
      const Formula atom = atoms_[v];
      BddAlgebra alg{*this, v, c};
      const Bdd::Ref r = UnfoldAtom(atom, alg);
      atom_progress_[v][c] = r;
    }
    return atom_progress_[v][c];
  }

  // UnfoldAtom's algebra: BDDs over the atoms, for atom `v` and letter `c`.
  struct BddAlgebra {
    using Value = Bdd::Ref;
    ObligationSpace& s;
    int v, c;
    Bdd::Ref Constant(bool b) const { return b ? Bdd::kTrue : Bdd::kFalse; }
    Bdd::Ref Or(Bdd::Ref a, Bdd::Ref b) const { return s.bdd_.Or(a, b); }
    Bdd::Ref And(Bdd::Ref a, Bdd::Ref b) const { return s.bdd_.And(a, b); }
    bool Holds(const Formula& ap) const { return s.LetterHolds(c, ap); }
    Bdd::Ref Progressed(const Formula& operand) const {
      return s.Progress(s.FromFormula(operand), c);
    }
    Bdd::Ref Read(const Formula& operand) const { return s.FromFormula(operand); }
    Bdd::Ref Self() const { return s.bdd_.Var(v); }
  };

  // HoldsOnConstantWord, lifted the same way.
  bool AtomConstant(int v, int c) {
    if (atom_constant_[v][c] < 0) {
      const Formula atom = atoms_[v];
      const bool holds = AtomHoldsOnConstantWord(
          atom, [&](const Formula& ap) { return LetterHolds(c, ap); },
          [&](const Formula& operand) { return HoldsOnConstant(FromFormula(operand), c); });
      atom_constant_[v][c] = holds ? 1 : 0;
    }
    return atom_constant_[v][c] != 0;
  }

  bool LetterHolds(int c, const Formula& ap) const {
    const Letter& letter = letters_[c];
    return std::find(letter.begin(), letter.end(), ap.ap_name()) != letter.end();
  }

  static constexpr Bdd::Ref kUnset = -1;
  std::vector<Letter> letters_;
  Bdd bdd_;
  std::vector<Formula> atoms_;
  absl::flat_hash_map<std::uint64_t, int> atom_var_;
  std::vector<std::vector<Bdd::Ref>> atom_progress_;
  std::vector<std::vector<std::int8_t>> atom_constant_;
  absl::flat_hash_map<std::uint64_t, Bdd::Ref> from_formula_memo_;
  std::vector<absl::flat_hash_map<Bdd::Ref, Bdd::Ref>> compose_memo_;
  std::int64_t max_nodes_;
};

// Projects each letter onto the formula's propositions; returns the distinct projections (in
// first-occurrence order) and each letter's projection index. A projection's key is its bit set
// over the formula's propositions.
void ProjectLetters(const std::vector<std::string>& props, const std::vector<Letter>& letters,
                    std::vector<Letter>* classes, std::vector<int>* class_of) {
  absl::flat_hash_map<std::string_view, std::size_t> prop_index;
  for (std::size_t i = 0; i < props.size(); ++i) prop_index.emplace(props[i], i);
  absl::flat_hash_map<std::vector<std::uint64_t>, int> ids;
  std::vector<std::uint64_t> key((props.size() + 63) / 64);
  for (const Letter& letter : letters) {
    std::fill(key.begin(), key.end(), 0);
    for (const std::string& p : letter) {
      if (auto it = prop_index.find(p); it != prop_index.end()) {
        key[it->second / 64] |= std::uint64_t{1} << (it->second % 64);
      }
    }
    auto [it, inserted] = ids.try_emplace(key, static_cast<int>(classes->size()));
    if (inserted) {
      Letter projected;
      for (std::size_t i = 0; i < props.size(); ++i) {
        if ((key[i / 64] >> (i % 64)) & 1) projected.push_back(props[i]);
      }
      classes->push_back(std::move(projected));
    }
    class_of->push_back(it->second);
  }
}

}  // namespace

absl::StatusOr<PlanningDfa> BuildPlanningDfa(const ltl::Formula& formula,
                                             std::vector<std::vector<std::string>> letters,
                                             const DfaLimits& limits, const CancelToken* cancel) {
  if (letters.empty()) {
    return absl::InvalidArgumentError("planning automaton: no letters to build over");
  }
  const std::vector<std::string> props = formula.Propositions();
  std::vector<Letter> classes;
  std::vector<int> class_of;
  ProjectLetters(props, letters, &classes, &class_of);
  const int num_classes = static_cast<int>(classes.size());

  // Lazy exploration: BFS over the obligations reachable by the given letters.
  ObligationSpace space(classes, limits.max_bdd_nodes);
  std::vector<Bdd::Ref> states{space.FromFormula(formula)};
  absl::flat_hash_map<Bdd::Ref, StateId> state_of{{states[0], 0}};
  PlanningDfa raw;
  raw.propositions = props;
  raw.letters = classes;
  for (std::size_t q = 0; q < states.size(); ++q) {
    if (cancel != nullptr) {
      if (absl::Status s = cancel->Check(); !s.ok()) return s;
    }
    if (absl::Status s = space.CheckSize(); !s.ok()) return s;
    for (int c = 0; c < num_classes; ++c) {
      Bdd::Ref succ = space.Progress(states[q], c);
      auto [it, inserted] = state_of.try_emplace(succ, static_cast<StateId>(states.size()));
      if (inserted) {
        if (static_cast<std::int64_t>(states.size()) >= limits.max_states) {
          return absl::ResourceExhaustedError(absl::StrCat("planning automaton: more than ",
                                                           limits.max_states, " obligations for ",
                                                           formula.ToString()));
        }
        states.push_back(succ);
      }
      raw.next.push_back(it->second);
    }
  }
  raw.num_states = static_cast<std::int32_t>(states.size());
  raw.stop_accepts.reserve(states.size() * num_classes);
  for (Bdd::Ref s : states) {
    for (int c = 0; c < num_classes; ++c) raw.stop_accepts.push_back(space.HoldsOnConstant(s, c));
  }

  PlanningDfa min = MinimizePlanningDfa(raw);
  const std::size_t n = static_cast<std::size_t>(min.num_states);
  if (static_cast<std::int64_t>(n) * static_cast<std::int64_t>(letters.size()) >
      limits.max_table_entries) {
    return absl::ResourceExhaustedError(absl::StrCat("planning automaton: ", n, " states x ",
                                                     letters.size(), " letters exceeds ",
                                                     limits.max_table_entries, " table entries"));
  }
  // Expand the projected columns back to the caller's letters.
  PlanningDfa out;
  out.propositions = props;
  out.letters = std::move(letters);
  out.num_states = min.num_states;
  out.initial = min.initial;
  const std::size_t k = out.letters.size();
  out.next.resize(n * k);
  out.stop_accepts.resize(n * k);
  for (std::size_t q = 0; q < n; ++q) {
    for (std::size_t a = 0; a < k; ++a) {
      out.next[q * k + a] = min.next[q * num_classes + class_of[a]];
      out.stop_accepts[q * k + a] = min.stop_accepts[q * num_classes + class_of[a]];
    }
  }
  // Whether an accepting stop is reachable does not depend on which letters share a column.
  out.sink = ComputeSinkStates(min);
  return out;
}

absl::StatusOr<PlanningDfa> BuildPlanningDfaFullAlphabet(const ltl::Formula& formula,
                                                         const DfaLimits& limits,
                                                         const CancelToken* cancel) {
  const std::vector<std::string> props = formula.Propositions();
  const int max_aps = std::min(limits.max_full_alphabet_aps, 30);
  if (static_cast<int>(props.size()) > max_aps) {
    return absl::InvalidArgumentError(
        absl::StrCat("planning automaton: the formula has ", props.size(),
                     " propositions; the full alphabet (2^n letters) is limited to ", max_aps,
                     " propositions, build over the letters that occur instead"));
  }
  std::vector<Letter> letters(std::size_t{1} << props.size());
  for (std::size_t i = 0; i < letters.size(); ++i) {
    for (std::size_t j = 0; j < props.size(); ++j) {
      if (i & (std::size_t{1} << j)) letters[i].push_back(props[j]);
    }
  }
  return BuildPlanningDfa(formula, std::move(letters), limits, cancel);
}

absl::StatusOr<bool> AcceptsFiniteWord(const ltl::Formula& formula,
                                       const std::vector<std::vector<std::string>>& word,
                                       const DfaLimits& limits) {
  if (word.empty()) {
    return absl::InvalidArgumentError("a path word has at least one letter (the start cell)");
  }
  // Letters compared as sets: order and repetition of names inside a letter do not matter.
  std::vector<Letter> distinct;
  std::vector<LetterId> ids;
  absl::flat_hash_map<std::vector<std::string>, LetterId> index;
  for (const Letter& letter : word) {
    Letter key = letter;
    std::sort(key.begin(), key.end());
    key.erase(std::unique(key.begin(), key.end()), key.end());
    auto [it, inserted] = index.try_emplace(key, static_cast<LetterId>(distinct.size()));
    if (inserted) distinct.push_back(key);
    ids.push_back(it->second);
  }
  absl::StatusOr<PlanningDfa> dfa = BuildPlanningDfa(formula, std::move(distinct), limits);
  if (!dfa.ok()) return dfa.status();
  StateId q = dfa->initial;
  for (LetterId a : ids) q = dfa->Next(q, a);
  return dfa->StopAccepts(q, ids.back());
}

}  // namespace ltlcg::automaton
