// Helpers shared by the automaton tests: formula parsing that fails the test loudly, random
// words, and meaning-changing formula mutations.
#pragma once

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/ltl/formula.h"
#include "core/ltl/lasso_eval.h"
#include "core/ltl/parser.h"
#include "gtest/gtest.h"

namespace ltlcg::automaton::testing {

inline ltl::Formula Parse(const std::string& text) {
  ltl::ParseOptions options;
  options.syntax = ltl::Syntax::kSpot;
  auto f = ltl::ParseFormula(text, options);
  EXPECT_TRUE(f.ok()) << text << ": " << f.status();
  return f.ok() ? *f : ltl::Formula::False();
}

inline ltl::Letter RandomLetter(std::mt19937_64& rng, const std::vector<std::string>& aps) {
  ltl::Letter letter;
  for (const std::string& p : aps) {
    if (rng() & 1) letter.push_back(p);
  }
  return letter;
}

inline std::vector<ltl::Letter> RandomWord(std::mt19937_64& rng,
                                           const std::vector<std::string>& aps, int min_len,
                                           int max_len) {
  std::uniform_int_distribution<int> len(min_len, max_len);
  std::vector<ltl::Letter> word(len(rng));
  for (auto& l : word) l = RandomLetter(rng, aps);
  return word;
}

// Replaces one random node of f: an operator by a sibling operator of the same arity, an AP by
// another AP or its negation. The result usually, but not always, means something else.
inline ltl::Formula Mutate(std::mt19937_64& rng, const ltl::Formula& f,
                           const std::vector<std::string>& aps) {
  using ltl::Formula;
  using ltl::Op;
  std::uniform_int_distribution<std::uint32_t> pick(0, f.tree_size() - 1);
  std::uint32_t target = pick(rng);
  // Pre-order walk that rebuilds the node numbered `target`.
  std::function<Formula(const Formula&)> walk = [&](const Formula& g) -> Formula {
    if (target == 0) {
      target = static_cast<std::uint32_t>(-1);
      switch (g.op()) {
        case Op::kTrue:
          return Formula::False();
        case Op::kFalse:
          return Formula::True();
        case Op::kAp: {
          const std::string& other = aps[rng() % aps.size()];
          return other == g.ap_name() ? Formula::Not(g) : Formula::Ap(other);
        }
        case Op::kNot:
          return g.child(0);
        case Op::kNext:
          return Formula::Finally(g.child(0));
        case Op::kFinally:
          return Formula::Globally(g.child(0));
        case Op::kGlobally:
          return Formula::Next(g.child(0));
        case Op::kAnd:
          return Formula::Or(std::vector<Formula>(g.children().begin(), g.children().end()));
        case Op::kOr:
          return Formula::And(std::vector<Formula>(g.children().begin(), g.children().end()));
        case Op::kImplies:
          return Formula::Implies(g.child(1), g.child(0));
        case Op::kEquiv:
          return Formula::Not(g);
        case Op::kUntil:
          return Formula::Release(g.child(0), g.child(1));
        case Op::kRelease:
          return Formula::WeakUntil(g.child(0), g.child(1));
        case Op::kWeakUntil:
          return Formula::Until(g.child(0), g.child(1));
      }
      return g;
    }
    --target;
    if (g.num_children() == 0) return g;
    std::vector<Formula> kids;
    for (const Formula& c : g.children()) kids.push_back(walk(c));
    if (g.is_ap()) return g;
    return Formula::Make(g.op(), std::move(kids));
  };
  return walk(f);
}

}  // namespace ltlcg::automaton::testing
