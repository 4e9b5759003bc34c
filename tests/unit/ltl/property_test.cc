// Randomised property tests (fixed seeds): printer/parser round trips, NNF and Simplify
// preserve truth on random lasso words, and the lasso evaluator satisfies the LTL laws.
#include <atomic>
#include <random>
#include <set>
#include <thread>

#include "core/ltl/lasso_eval.h"
#include "core/ltl/parser.h"
#include "core/ltl/printer.h"
#include "core/ltl/random_formula.h"
#include "core/ltl/simplify.h"
#include "gtest/gtest.h"

namespace ltlcg::ltl {
namespace {

const std::vector<std::string> kAps = {"a", "b", "c"};

struct Lasso {
  std::vector<Letter> prefix, loop;
};

Lasso RandomLasso(std::mt19937_64& rng, const std::vector<std::string>& aps, int max_prefix = 3,
                  int max_loop = 3) {
  auto letter = [&] {
    Letter l;
    for (const std::string& ap : aps) {
      if (rng() & 1) l.push_back(ap);
    }
    return l;
  };
  Lasso w;
  const int p = static_cast<int>(rng() % (max_prefix + 1));
  const int l = 1 + static_cast<int>(rng() % max_loop);
  for (int i = 0; i < p; ++i) w.prefix.push_back(letter());
  for (int i = 0; i < l; ++i) w.loop.push_back(letter());
  return w;
}

bool Eval(const Formula& f, const Lasso& w) { return EvaluateOnLasso(f, w.prefix, w.loop); }

std::string Show(const Lasso& w) {
  auto letters = [](const std::vector<Letter>& v) {
    std::string s;
    for (const Letter& l : v) {
      s += "{";
      for (const std::string& ap : l) s += ap + ",";
      s += "}";
    }
    return s;
  };
  return letters(w.prefix) + "(" + letters(w.loop) + ")^w";
}

bool IsNnf(const Formula& f) {
  if (f.op() == Op::kImplies || f.op() == Op::kEquiv) return false;
  if (f.op() == Op::kNot) return f.child(0).is_ap();
  for (const Formula& c : f.children()) {
    if (!IsNnf(c)) return false;
  }
  return true;
}

TEST(Property, RoundTripThroughBothPrinters) {
  std::mt19937_64 rng(20261213);
  // Names that need quoting in one syntax or the other are part of the alphabet.
  const std::vector<std::string> aps = {"a", "b", "X", "t", "GF", "R", "x y", "i", "\"q\""};
  ParseOptions spot, lbt, autos;
  spot.syntax = Syntax::kSpot;
  lbt.syntax = Syntax::kLbt;
  for (int n = 0; n < 5000; ++n) {
    const Formula f = RandomFormula(rng, aps, 1 + n % 40);
    const std::string s = ToSpot(f), l = ToLbt(f);
    absl::StatusOr<Formula> fs = ParseFormula(s, spot);
    absl::StatusOr<Formula> fl = ParseFormula(l, lbt);
    absl::StatusOr<Formula> fa = ParseFormula(s, autos);
    ASSERT_TRUE(fs.ok()) << s << ": " << fs.status();
    ASSERT_TRUE(fl.ok()) << l << ": " << fl.status();
    ASSERT_TRUE(fa.ok()) << s << ": " << fa.status();
    ASSERT_EQ(*fs, f) << s;
    ASSERT_EQ(*fl, f) << l;
    ASSERT_EQ(*fa, f) << s;
    // Printing is a function of the formula: reprinting the parse gives the same text.
    ASSERT_EQ(ToSpot(*fs), s);
  }
}

TEST(Property, NnfAndSimplifyPreserveTruth) {
  std::mt19937_64 rng(42);
  for (int n = 0; n < 3000; ++n) {
    const Formula f = RandomFormula(rng, kAps, 1 + n % 25);
    const Formula nnf = ToNnf(f);
    const Formula simple = Simplify(f);
    ASSERT_TRUE(IsNnf(nnf)) << ToSpot(f) << " -> " << ToSpot(nnf);
    ASSERT_LE(simple.tree_size(), f.tree_size()) << ToSpot(f) << " -> " << ToSpot(simple);
    ASSERT_EQ(Simplify(simple), simple) << "not a fixpoint: " << ToSpot(simple);
    const Formula simple_nnf = Simplify(nnf);
    for (int k = 0; k < 8; ++k) {
      const Lasso w = RandomLasso(rng, kAps);
      const bool expected = Eval(f, w);
      ASSERT_EQ(Eval(nnf, w), expected)
          << ToSpot(f) << " vs NNF " << ToSpot(nnf) << " on " << Show(w);
      ASSERT_EQ(Eval(simple, w), expected)
          << ToSpot(f) << " vs simplified " << ToSpot(simple) << " on " << Show(w);
      ASSERT_EQ(Eval(simple_nnf, w), expected)
          << ToSpot(nnf) << " vs simplified " << ToSpot(simple_nnf) << " on " << Show(w);
    }
  }
}

// The simplifier must also be sound on formulas built to trigger its rules.
TEST(Property, SimplifyRulesOnTargetedFormulas) {
  std::mt19937_64 rng(7);
  RandomFormulaOptions temporal;
  temporal.ops = {Op::kFinally,   Op::kGlobally, Op::kNext, Op::kUntil, Op::kRelease,
                  Op::kWeakUntil, Op::kAnd,      Op::kOr,   Op::kNot};
  temporal.constant_probability = 0.2;
  for (int n = 0; n < 3000; ++n) {
    const Formula f = RandomFormula(rng, {"a", "b"}, 2 + n % 12, temporal);
    const Formula simple = Simplify(f);
    for (int k = 0; k < 8; ++k) {
      const Lasso w = RandomLasso(rng, {"a", "b"}, 2, 4);
      ASSERT_EQ(Eval(simple, w), Eval(f, w))
          << ToSpot(f) << " vs simplified " << ToSpot(simple) << " on " << Show(w);
    }
  }
}

// Laws of LTL that the evaluator must satisfy on every word; each uses the operators'
// definitions independently of how the evaluator computes them.
TEST(Property, LassoEvaluatorSatisfiesLtlLaws) {
  std::mt19937_64 rng(99);
  for (int n = 0; n < 2000; ++n) {
    const Formula a = RandomFormula(rng, kAps, 1 + n % 6);
    const Formula b = RandomFormula(rng, kAps, 1 + (n / 6) % 6);
    const Formula aub = Formula::Until(a, b);
    const std::pair<Formula, Formula> laws[] = {
        // Expansion laws.
        {aub, Formula::Or(b, Formula::And(a, Formula::Next(aub)))},
        {Formula::Release(a, b),
         Formula::And(b, Formula::Or(a, Formula::Next(Formula::Release(a, b))))},
        {Formula::Finally(a), Formula::Or(a, Formula::Next(Formula::Finally(a)))},
        {Formula::Globally(a), Formula::And(a, Formula::Next(Formula::Globally(a)))},
        // Dualities and definitions.
        {Formula::Release(a, b), Formula::Not(Formula::Until(Formula::Not(a), Formula::Not(b)))},
        {Formula::WeakUntil(a, b), Formula::Or(aub, Formula::Globally(a))},
        {Formula::Globally(a), Formula::Not(Formula::Finally(Formula::Not(a)))},
        {Formula::Next(Formula::Not(a)), Formula::Not(Formula::Next(a))},
        // a U b implies F b; G F is not F G.
        {Formula::Implies(aub, Formula::Finally(b)), Formula::True()},
        {Formula::Implies(Formula::Finally(Formula::Globally(a)),
                          Formula::Globally(Formula::Finally(a))),
         Formula::True()},
    };
    for (int k = 0; k < 6; ++k) {
      const Lasso w = RandomLasso(rng, kAps);
      for (const auto& [lhs, rhs] : laws) {
        ASSERT_EQ(Eval(lhs, w), Eval(rhs, w))
            << ToSpot(lhs) << " vs " << ToSpot(rhs) << " on " << Show(w);
      }
    }
  }
}

// The same infinite word written as different lassos gives the same verdicts: unrolling the
// loop into the prefix, repeating the loop, rotating it.
TEST(Property, LassoEvaluationDependsOnlyOnTheWord) {
  std::mt19937_64 rng(1234);
  for (int n = 0; n < 3000; ++n) {
    const Formula f = RandomFormula(rng, kAps, 1 + n % 20);
    const Lasso w = RandomLasso(rng, kAps);
    Lasso unrolled = w;
    unrolled.prefix.push_back(w.loop[0]);
    unrolled.loop.erase(unrolled.loop.begin());
    unrolled.loop.push_back(w.loop[0]);
    Lasso doubled = w;
    doubled.loop.insert(doubled.loop.end(), w.loop.begin(), w.loop.end());
    const bool v = Eval(f, w);
    ASSERT_EQ(Eval(f, unrolled), v) << ToSpot(f) << " on " << Show(w) << " / " << Show(unrolled);
    ASSERT_EQ(Eval(f, doubled), v) << ToSpot(f) << " on " << Show(w) << " / " << Show(doubled);
  }
}

TEST(Property, RandomFormulaIsDeterministicAndSized) {
  std::mt19937_64 r1(5), r2(5);
  RandomFormulaOptions no_constants;
  no_constants.constant_probability = 0;
  for (int n = 1; n < 200; ++n) {
    const Formula f1 = RandomFormula(r1, kAps, n, no_constants);
    const Formula f2 = RandomFormula(r2, kAps, n, no_constants);
    ASSERT_EQ(f1, f2);
    ASSERT_LE(f1.tree_size(), static_cast<std::uint32_t>(n));
  }
  // Every operator shows up.
  std::mt19937_64 rng(6);
  std::set<Op> seen;
  for (int n = 0; n < 500; ++n) {
    const Formula f = RandomFormula(rng, kAps, 15);
    std::vector<Formula> stack{f};
    while (!stack.empty()) {
      Formula g = stack.back();
      stack.pop_back();
      seen.insert(g.op());
      for (const Formula& c : g.children()) stack.push_back(c);
    }
  }
  EXPECT_EQ(seen.size(), 14u);
}

}  // namespace
}  // namespace ltlcg::ltl

namespace ltlcg::ltl {
namespace {

// The server parses, prints and drops formulas on many threads at once; interning and the
// deferred node deletion must keep every thread's formulas intact.
TEST(Property, ConcurrentParseAndPrint) {
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([t, &failures] {
      std::mt19937_64 rng(100 + t);
      for (int n = 0; n < 300; ++n) {
        // Deep chains share subformulas across threads and release them in long cascades.
        Formula f = RandomFormula(rng, kAps, 1 + n % 30);
        for (int k = 0; k < 50; ++k) f = Formula::Next(Formula::Or(f, Formula::Ap("a")));
        const std::string s = ToSpot(f);
        absl::StatusOr<Formula> back = ParseFormula(s, Syntax::kSpot);
        if (!back.ok() || *back != f || ToSpot(*back) != s) ++failures;
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
}

}  // namespace
}  // namespace ltlcg::ltl
