// Formula progression: the two primitives the planning automaton is made of
// (../shared/docs/semantics.md, "Stopping here").
//
// A letter is the set of propositions that hold (names not in the formula are irrelevant).
#pragma once

#include <string>
#include <vector>

#include "core/ltl/formula.h"

namespace ltlcg::automaton {

// Progress(f, s): the obligation on the rest of the word once `s` has been read, i.e. for every
// infinite word w, s.w satisfies f iff w satisfies Progress(f, s). Standard one-step unfolding
// (X f -> f, F f -> s(f) | F f, f U g -> s(g) | (s(f) & f U g), ...); constants are folded by
// the Formula constructors. The result is a Boolean combination of temporal subformulas of f.
// O(|f|) as a DAG.
ltl::Formula Progress(const ltl::Formula& obligation, const std::vector<std::string>& letter);

// HoldsOnConstantWord(f, s): whether the constant word s s s ... satisfies f. On a constant word
// every suffix is the same word, so X, F and G vanish, p U q = q, p R q = q, p W q = p | q.
// O(|f|) as a DAG.
bool HoldsOnConstantWord(const ltl::Formula& obligation, const std::vector<std::string>& letter);

// The rules behind both, for one atom (a proposition or a temporal formula: anything but a
// Boolean connective or a constant) in terms of its operands, so that they live in one place
// whatever represents obligations: formulas here, BDDs over atoms in the planning automaton's
// construction (build_planning_dfa.cc), which lifts them to Boolean combinations itself.
//
// UnfoldAtom: Progress(atom, s). `alg` provides Value, Constant(bool), Or, And, Holds(ap) (the
// letter holds the proposition), Progressed(operand) (the operand progressed by s), Read(operand)
// (the operand itself, as X leaves it) and Self() (the atom itself, still to do).
template <typename Algebra>
typename Algebra::Value UnfoldAtom(const ltl::Formula& atom, Algebra& alg) {
  using ltl::Op;
  switch (atom.op()) {
    case Op::kAp:
      return alg.Constant(alg.Holds(atom));
    case Op::kNext:
      return alg.Read(atom.child(0));
    case Op::kFinally:
      return alg.Or(alg.Progressed(atom.child(0)), alg.Self());
    case Op::kGlobally:
      return alg.And(alg.Progressed(atom.child(0)), alg.Self());
    case Op::kUntil:
    case Op::kWeakUntil:
      // f U g = g | (f & X(f U g)); W unfolds the same way, it only differs in acceptance.
      return alg.Or(alg.Progressed(atom.child(1)),
                    alg.And(alg.Progressed(atom.child(0)), alg.Self()));
    case Op::kRelease:
      // f R g = g & (f | X(f R g))
      return alg.And(alg.Progressed(atom.child(1)),
                     alg.Or(alg.Progressed(atom.child(0)), alg.Self()));
    default:  // not an atom (progression.cc's switches list every operator, for -Wswitch)
      break;
  }
  return alg.Constant(false);
}

// HoldsOnConstantWord(atom, s): `holds(ap)` for a proposition, `holds_on(operand)` for the
// operands' verdicts on the same constant word.
template <typename HoldsAp, typename HoldsOn>
bool AtomHoldsOnConstantWord(const ltl::Formula& atom, HoldsAp&& holds, HoldsOn&& holds_on) {
  using ltl::Op;
  switch (atom.op()) {
    case Op::kAp:
      return holds(atom);
    case Op::kNext:
    case Op::kFinally:
    case Op::kGlobally:
      return holds_on(atom.child(0));
    case Op::kUntil:
    case Op::kRelease:
      return holds_on(atom.child(1));
    case Op::kWeakUntil:
      return holds_on(atom.child(0)) || holds_on(atom.child(1));
    default:  // not an atom
      break;
  }
  return false;
}

}  // namespace ltlcg::automaton
