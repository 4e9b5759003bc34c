// Satisfiability and equivalence over infinite words (tableau -> GBA -> emptiness). Every
// witness is checked with the independent lasso evaluator (core/ltl/lasso_eval.h).
#include "core/automaton/equivalence.h"

#include <random>
#include <thread>

#include "core/automaton/emptiness.h"
#include "core/automaton/ltl_to_gba.h"
#include "core/ltl/lasso_eval.h"
#include "core/ltl/random_formula.h"
#include "gtest/gtest.h"
#include "tests/unit/automaton/test_util.h"

namespace ltlcg::automaton {
namespace {

using testing::Parse;

// Checks CheckEquivalence(f, g) and, for a difference, that the witness really separates them.
void ExpectVerifiedResult(const ltl::Formula& f, const ltl::Formula& g, bool expect_equivalent) {
  auto r = CheckEquivalence(f, g);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->equivalent, expect_equivalent) << f.ToString() << " vs " << g.ToString();
  if (!r->equivalent) {
    ASSERT_TRUE(r->witness.has_value());
    ASSERT_FALSE(r->witness->loop.empty());
    const bool vf = ltl::EvaluateOnLasso(f, r->witness->prefix, r->witness->loop);
    const bool vg = ltl::EvaluateOnLasso(g, r->witness->prefix, r->witness->loop);
    EXPECT_NE(vf, vg) << f.ToString() << " vs " << g.ToString() << " on "
                      << FormatLasso(*r->witness);
    EXPECT_EQ(vf, r->witness_satisfies_first);
  } else {
    EXPECT_FALSE(r->witness.has_value());
  }
}

TEST(Equivalence, KnownIdentities) {
  const std::vector<std::pair<const char*, const char*>> identities = {
      {"!(a U b)", "!a R !b"},
      {"F G F a", "G F a"},
      {"G F G a", "F G a"},
      {"a W b", "(a U b) | G a"},
      {"G(a & b)", "G a & G b"},
      {"F(a | b)", "F a | F b"},
      {"X(a U b)", "X a U X b"},
      {"!X a", "X !a"},
      {"F a", "true U a"},
      {"G a", "false R a"},
      {"a R b", "b W (a & b)"},
      {"a U b", "b | (a & X(a U b))"},
      {"G(a -> F b)", "G(!a | F b)"},
      {"(a <-> b)", "(a & b) | (!a & !b)"},
      {"F F a", "F a"},
      {"G(a | F a)", "G F a"},
  };
  for (const auto& [x, y] : identities) ExpectVerifiedResult(Parse(x), Parse(y), true);
}

TEST(Equivalence, KnownDifferences) {
  const std::vector<std::pair<const char*, const char*>> differences = {
      {"F G a", "G F a"},  // agree on stutter-ended words, differ on (a;!a)^omega
      {"a U b", "a W b"},
      {"F a", "G a"},
      {"X a", "a"},
      {"F(a & F b)", "F(b & F a)"},
      {"G(a -> F b)", "G(a -> X b)"},
      {"a", "!a"},
      {"true", "false"},
      {"F a & G !b", "F a"},
  };
  for (const auto& [x, y] : differences) ExpectVerifiedResult(Parse(x), Parse(y), false);
}

TEST(Satisfiability, BasicCases) {
  EXPECT_TRUE(*IsSatisfiable(Parse("F a & G !b")));
  EXPECT_FALSE(*IsSatisfiable(Parse("F a & G !a")));
  EXPECT_FALSE(*IsSatisfiable(Parse("G F a & F G !a")));
  EXPECT_FALSE(*IsSatisfiable(Parse("a & !a")));
  EXPECT_FALSE(*IsSatisfiable(Parse("false")));
  EXPECT_TRUE(*IsSatisfiable(Parse("true")));
  EXPECT_FALSE(*IsSatisfiable(Parse("(a U b) & G !b")));
  EXPECT_TRUE(*IsSatisfiable(Parse("(a W b) & G !b")));
  // The model is a real model.
  auto m = FindModel(Parse("G F a & G F !a & G(a -> X !a)"));
  ASSERT_TRUE(m.ok() && m->has_value());
  EXPECT_TRUE(
      ltl::EvaluateOnLasso(Parse("G F a & G F !a & G(a -> X !a)"), (*m)->prefix, (*m)->loop));
}

TEST(Equivalence, LimitsAndCancellationAreErrors) {
  BuchiLimits tiny;
  tiny.max_states = 2;
  EXPECT_EQ(CheckEquivalence(Parse("F(a & F(b & F c))"), Parse("F(a & F(c & F b))"), tiny)
                .status()
                .code(),
            absl::StatusCode::kResourceExhausted);
  BuchiLimits small_formula;
  small_formula.max_formula_size = 5;
  EXPECT_EQ(IsSatisfiable(Parse("F(a & F(b & F c))"), small_formula).status().code(),
            absl::StatusCode::kResourceExhausted);
  CancelToken cancel;
  cancel.Cancel();
  EXPECT_EQ(CheckEquivalence(Parse("F a"), Parse("F b"), {}, &cancel).status().code(),
            absl::StatusCode::kCancelled);
}

TEST(LassoText, FormatAndParseRoundTrip) {
  LassoWord w{{{"a", "b"}, {}}, {{"c"}, {}}};
  EXPECT_EQ(FormatLasso(w), "a,b;;cycle{c;}");
  auto back = ParseLasso(FormatLasso(w));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->prefix, w.prefix);
  EXPECT_EQ(back->loop, w.loop);
  EXPECT_EQ(FormatLasso({{}, {{"a"}}}), "cycle{a}");
  EXPECT_FALSE(ParseLasso("a;b").ok());
  EXPECT_FALSE(ParseLetters("a b").ok());
  EXPECT_EQ(ParseLetters("a,b;;c")->size(), 3u);
  EXPECT_TRUE(ParseLetters("")->at(0).empty());
}

// Property: a formula against its mutants. A reported difference comes with a verified
// witness; a reported equivalence is never contradicted by random lasso words.
TEST(EquivalenceProperty, MutantsAndRandomLassos) {
  std::mt19937_64 rng(424242);
  const std::vector<std::string> aps = {"a", "b", "c"};
  int different = 0, equivalent = 0;
  for (int i = 0; i < 1200; ++i) {
    const ltl::Formula f = ltl::RandomFormula(rng, aps, 2 + static_cast<int>(rng() % 10));
    const ltl::Formula g = testing::Mutate(rng, f, aps);
    auto r = CheckEquivalence(f, g);
    ASSERT_TRUE(r.ok()) << f.ToString() << " vs " << g.ToString() << ": " << r.status();
    if (!r->equivalent) {
      ++different;
      ASSERT_TRUE(r->witness.has_value());
      ASSERT_NE(ltl::EvaluateOnLasso(f, r->witness->prefix, r->witness->loop),
                ltl::EvaluateOnLasso(g, r->witness->prefix, r->witness->loop))
          << f.ToString() << " vs " << g.ToString() << " on " << FormatLasso(*r->witness);
    } else {
      ++equivalent;
      for (int w = 0; w < 30; ++w) {
        auto prefix = testing::RandomWord(rng, aps, 0, 4);
        auto loop = testing::RandomWord(rng, aps, 1, 4);
        ASSERT_EQ(ltl::EvaluateOnLasso(f, prefix, loop), ltl::EvaluateOnLasso(g, prefix, loop))
            << f.ToString() << " reported equivalent to " << g.ToString();
      }
    }
    // Satisfiability agrees with the evaluator on found models.
    auto model = FindModel(f);
    ASSERT_TRUE(model.ok());
    if (model->has_value()) {
      ASSERT_TRUE(ltl::EvaluateOnLasso(f, (*model)->prefix, (*model)->loop)) << f.ToString();
    }
  }
  // Both outcomes occur often enough for the property to mean something.
  EXPECT_GT(different, 600);
  EXPECT_GT(equivalent, 20);
}

// Property: random pairs of independent formulas; if random lassos separate them, the check
// must say "different" (completeness), and every witness is verified (soundness).
TEST(EquivalenceProperty, RandomPairsAgreeWithSampling) {
  std::mt19937_64 rng(99);
  const std::vector<std::string> aps = {"a", "b"};
  for (int i = 0; i < 800; ++i) {
    const ltl::Formula f = ltl::RandomFormula(rng, aps, 1 + static_cast<int>(rng() % 7));
    const ltl::Formula g = ltl::RandomFormula(rng, aps, 1 + static_cast<int>(rng() % 7));
    auto r = CheckEquivalence(f, g);
    ASSERT_TRUE(r.ok()) << r.status();
    bool separated = false;
    for (int w = 0; w < 20 && !separated; ++w) {
      auto prefix = testing::RandomWord(rng, aps, 0, 3);
      auto loop = testing::RandomWord(rng, aps, 1, 3);
      separated = ltl::EvaluateOnLasso(f, prefix, loop) != ltl::EvaluateOnLasso(g, prefix, loop);
    }
    if (separated) {
      ASSERT_FALSE(r->equivalent) << f.ToString() << " vs " << g.ToString();
    }
    if (!r->equivalent) {
      ASSERT_NE(ltl::EvaluateOnLasso(f, r->witness->prefix, r->witness->loop),
                ltl::EvaluateOnLasso(g, r->witness->prefix, r->witness->loop))
          << f.ToString() << " vs " << g.ToString() << " on " << FormatLasso(*r->witness);
    }
  }
}

// The server checks equivalences concurrently: results must not depend on interleaving.
TEST(Equivalence, ConcurrentCallsAgreeWithSequentialOnes) {
  std::mt19937_64 rng(5);
  const std::vector<std::string> aps = {"a", "b", "c"};
  std::vector<std::pair<ltl::Formula, ltl::Formula>> pairs;
  std::vector<bool> expected;
  for (int i = 0; i < 64; ++i) {
    ltl::Formula f = ltl::RandomFormula(rng, aps, 8);
    pairs.emplace_back(f, testing::Mutate(rng, f, aps));
    expected.push_back(CheckEquivalence(pairs.back().first, pairs.back().second)->equivalent);
  }
  std::vector<int> got(pairs.size(), -1);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (std::size_t i = t; i < pairs.size(); i += 4) {
        auto r = CheckEquivalence(pairs[i].first, pairs[i].second);
        got[i] = r.ok() ? r->equivalent : 2;
      }
    });
  }
  for (auto& th : threads) th.join();
  for (std::size_t i = 0; i < pairs.size(); ++i) EXPECT_EQ(got[i], expected[i] ? 1 : 0);
}

TEST(Gba, AcceptanceSetsArePerEventuality) {
  auto gba = TranslateToGba(Parse("G F a & G F b"));
  ASSERT_TRUE(gba.ok());
  EXPECT_EQ(gba->num_acceptance_sets(), 2);
  auto lasso = FindAcceptingLasso(*gba);
  ASSERT_TRUE(lasso.ok() && lasso->has_value());
  EXPECT_FALSE((*lasso)->cycle.empty());
}

}  // namespace
}  // namespace ltlcg::automaton
