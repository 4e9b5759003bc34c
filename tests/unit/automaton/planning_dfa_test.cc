// The planning automaton against the worked examples of ../shared/docs/semantics.md and
// against direct evaluation of the formula on the stutter-extended word.
#include <random>
#include <thread>

#include "core/automaton/build_planning_dfa.h"
#include "core/automaton/lasso_word.h"
#include "core/automaton/minimize_dfa.h"
#include "core/automaton/progression.h"
#include "core/automaton/readable_obligations.h"
#include "core/automaton/sink_states.h"
#include "core/ltl/lasso_eval.h"
#include "core/ltl/random_formula.h"
#include "gtest/gtest.h"
#include "tests/unit/automaton/test_util.h"
#include "tests/unit/common/semantics_examples.h"

namespace ltlcg::automaton {
namespace {

using testing::Parse;

using Example = ltlcg::testing::SemanticsExample;
constexpr const auto& kExamples = ltlcg::testing::kSemanticsExamples;

// `word` with every proposition outside `keep` removed (the letters of a full alphabet).
std::vector<ltl::Letter> Project(const std::vector<ltl::Letter>& word,
                                 const std::vector<std::string>& keep) {
  std::vector<ltl::Letter> out;
  for (const auto& l : word) {
    ltl::Letter p;
    for (const auto& name : l) {
      if (std::find(keep.begin(), keep.end(), name) != keep.end()) p.push_back(name);
    }
    out.push_back(p);
  }
  return out;
}

// Runs `dfa` over `word` (letters must be letters of the dfa, matched as sets).
bool RunDfa(const PlanningDfa& dfa, const std::vector<ltl::Letter>& word) {
  auto id_of = [&](ltl::Letter l) {
    std::sort(l.begin(), l.end());
    for (std::size_t a = 0; a < dfa.num_letters(); ++a) {
      ltl::Letter m = dfa.letters[a];
      std::sort(m.begin(), m.end());
      if (m == l) return static_cast<LetterId>(a);
    }
    ADD_FAILURE() << "letter not in automaton";
    return LetterId{0};
  };
  StateId q = dfa.initial;
  LetterId last = 0;
  for (const auto& l : word) {
    last = id_of(l);
    q = dfa.Next(q, last);
  }
  return dfa.StopAccepts(q, last);
}

TEST(PlanningDfa, SemanticsExamplesOverTheWordsLetters) {
  for (const Example& ex : kExamples) {
    auto word = ParseLetters(ex.word);
    ASSERT_TRUE(word.ok());
    auto verdict = AcceptsFiniteWord(Parse(ex.formula), *word);
    ASSERT_TRUE(verdict.ok()) << verdict.status();
    EXPECT_EQ(*verdict, ex.accept) << ex.formula << " on " << ex.word;
  }
}

TEST(PlanningDfa, SemanticsExamplesOverTheFullAlphabetAndAMapsLetters) {
  for (const Example& ex : kExamples) {
    const ltl::Formula f = Parse(ex.formula);
    auto word = *ParseLetters(ex.word);
    auto full = BuildPlanningDfaFullAlphabet(f);
    ASSERT_TRUE(full.ok()) << full.status();
    // Letters of the word projected onto the formula's propositions are in the full alphabet.
    EXPECT_EQ(RunDfa(*full, Project(word, f.Propositions())), ex.accept)
        << ex.formula << " on " << ex.word;

    // A "map" with extra labels nobody mentions: {}, {a}, {b}, {a,b}, {c}, {door}, {a,door}.
    std::vector<ltl::Letter> map_letters = {{},    {"a"},    {"b"},        {"a", "b"},
                                            {"c"}, {"door"}, {"a", "door"}};
    auto lazy = BuildPlanningDfa(f, map_letters);
    ASSERT_TRUE(lazy.ok()) << lazy.status();
    bool all_present = true;
    for (const auto& l : word) {
      ltl::Letter s = l;
      std::sort(s.begin(), s.end());
      all_present &= std::find(map_letters.begin(), map_letters.end(), s) != map_letters.end();
    }
    if (all_present) {
      EXPECT_EQ(RunDfa(*lazy, word), ex.accept) << ex.formula << " on " << ex.word;
    }
  }
}

TEST(Progression, PrimitivesFollowTheDocument) {
  // Constant-word collapse rules of "Stopping here".
  const ltl::Letter s = {"p"};
  EXPECT_TRUE(HoldsOnConstantWord(Parse("X p"), s));
  EXPECT_TRUE(HoldsOnConstantWord(Parse("G p & F p"), s));
  EXPECT_FALSE(HoldsOnConstantWord(Parse("p U q"), s));
  EXPECT_FALSE(HoldsOnConstantWord(Parse("p R q"), s));
  EXPECT_TRUE(HoldsOnConstantWord(Parse("p W q"), s));
  EXPECT_FALSE(HoldsOnConstantWord(Parse("q W q2"), s));
  // Progression unfolds one step.
  EXPECT_EQ(Progress(Parse("F a"), {"b"}), Parse("F a"));
  EXPECT_EQ(Progress(Parse("F a"), {"a"}), ltl::Formula::True());
  EXPECT_EQ(Progress(Parse("X(a U b)"), {}), Parse("a U b"));
  EXPECT_EQ(Progress(Parse("a U b"), {"c"}), ltl::Formula::False());
  EXPECT_EQ(Progress(Parse("G !c & F a"), {"c"}), ltl::Formula::False());
  EXPECT_EQ(Progress(Parse("b R a"), {"a"}), Parse("b R a"));
  EXPECT_EQ(Progress(Parse("b R a"), {"a", "b"}), ltl::Formula::True());
}

TEST(PlanningDfa, SequencedTaskHasOneStatePerStageAndAFalseSink) {
  auto dfa = BuildPlanningDfaFullAlphabet(Parse("F(a & F(b & F c)) & G !d"));
  ASSERT_TRUE(dfa.ok()) << dfa.status();
  // Stages: need a, need b, need c, done, violated.
  EXPECT_EQ(dfa->num_states, 5);
  EXPECT_EQ(dfa->initial, 0);
  // The tables only: planning reads no obligations.
  EXPECT_TRUE(dfa->obligations.empty());
  const std::vector<ltl::Formula> obligations =
      ReadableObligations(Parse("F(a & F(b & F c)) & G !d"), *dfa);
  ASSERT_EQ(obligations.size(), 5u);
  EXPECT_EQ(obligations[0], Parse("F(a & F(b & F c)) & G !d"));
  int sinks = 0;
  for (StateId q = 0; q < dfa->num_states; ++q) {
    if (dfa->IsSink(q)) {
      ++sinks;
      EXPECT_EQ(obligations[q], ltl::Formula::False());
    }
  }
  EXPECT_EQ(sinks, 1);
}

TEST(PlanningDfa, EquivalentFormulasGiveIdenticalAutomata) {
  // Canonical states and BFS numbering: the same language yields the same tables.
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"F F a", "F a"},
      {"a U (a U b)", "a U b"},
      {"!(a | b)", "!a & !b"},
      {"G F a", "F G a"},  // differ as LTL but agree on every stutter-ended word
      {"F(a & F b) | F(b & a)", "F(a & F b)"}};
  for (const auto& [x, y] : pairs) {
    std::vector<ltl::Letter> letters = {{}, {"a"}, {"b"}, {"a", "b"}};
    auto dx = BuildPlanningDfa(Parse(x), letters);
    auto dy = BuildPlanningDfa(Parse(y), letters);
    ASSERT_TRUE(dx.ok() && dy.ok());
    EXPECT_EQ(dx->num_states, dy->num_states) << x << " vs " << y;
    EXPECT_EQ(dx->next, dy->next) << x << " vs " << y;
    EXPECT_EQ(dx->stop_accepts, dy->stop_accepts) << x << " vs " << y;
  }
}

TEST(PlanningDfa, ErrorsAreStatusesNotHangs) {
  EXPECT_EQ(BuildPlanningDfa(Parse("F a"), {}).status().code(), absl::StatusCode::kInvalidArgument);
  // 17 propositions: the full alphabet is refused.
  std::string big = "p0";
  for (int i = 1; i < 17; ++i) big += " & F p" + std::to_string(i);
  EXPECT_EQ(BuildPlanningDfaFullAlphabet(Parse(big)).status().code(),
            absl::StatusCode::kInvalidArgument);
  // ... but over a map's few letters it is cheap.
  EXPECT_TRUE(BuildPlanningDfa(Parse(big), {{"p0"}, {"p1", "p2"}}).ok());
  // State limit.
  DfaLimits tight;
  tight.max_states = 3;
  EXPECT_EQ(BuildPlanningDfaFullAlphabet(Parse("F(a & F(b & F(c & F d)))"), tight).status().code(),
            absl::StatusCode::kResourceExhausted);
  // Cancellation.
  CancelToken cancel;
  cancel.Cancel();
  EXPECT_EQ(BuildPlanningDfaFullAlphabet(Parse("F a"), {}, &cancel).status().code(),
            absl::StatusCode::kCancelled);
  EXPECT_EQ(AcceptsFiniteWord(Parse("F a"), {}).status().code(),
            absl::StatusCode::kInvalidArgument);
}

// Property: for random formulas and random words, the automaton's verdict equals direct
// evaluation of the formula on the stutter-extended word (lasso_eval.h is independent of
// progression). Both the full-alphabet and the lazily built automaton are checked.
TEST(PlanningDfaProperty, VerdictEqualsEvaluationOnStutteredWord) {
  std::mt19937_64 rng(20240611);
  const std::vector<std::string> aps = {"a", "b", "c"};
  int checked = 0;
  for (int i = 0; i < 1500; ++i) {
    const ltl::Formula f = ltl::RandomFormula(rng, aps, 2 + static_cast<int>(rng() % 14));
    auto full = BuildPlanningDfaFullAlphabet(f);
    ASSERT_TRUE(full.ok()) << f.ToString() << ": " << full.status();
    // Lazy: over a random subset of letters with an irrelevant extra label.
    std::vector<ltl::Letter> letters;
    for (int j = 0; j < 3; ++j) {
      ltl::Letter l = testing::RandomLetter(rng, aps);
      if (rng() & 1) l.push_back("noise");
      letters.push_back(l);
    }
    auto lazy = BuildPlanningDfa(f, letters);
    ASSERT_TRUE(lazy.ok()) << f.ToString() << ": " << lazy.status();
    for (int w = 0; w < 8; ++w) {
      auto word = testing::RandomWord(rng, aps, 1, 6);
      const bool expected = ltl::EvaluateOnStutteredWord(f, word);
      ASSERT_EQ(RunDfa(*full, Project(word, f.Propositions())), expected)
          << f.ToString() << " on " << FormatLetters(word);
      std::vector<ltl::Letter> over_map;
      for (int j = 0; j < 5; ++j) over_map.push_back(letters[rng() % letters.size()]);
      // The evaluator sees the word without the label the formula does not mention.
      ASSERT_EQ(RunDfa(*lazy, over_map), ltl::EvaluateOnStutteredWord(f, Project(over_map, aps)))
          << f.ToString() << " on " << FormatLetters(over_map);
      ++checked;
    }
    // Sinks are exactly the states from which no stop is ever accepted (independent BFS),
    // also where several letters share a projection (the lazy automaton's "noise").
    for (const PlanningDfa* dfa : {&*full, &*lazy}) {
      for (StateId q = 0; q < dfa->num_states; ++q) {
        std::vector<bool> seen(dfa->num_states, false);
        std::vector<StateId> stack{q};
        seen[q] = true;
        bool live = false;
        while (!stack.empty() && !live) {
          StateId r = stack.back();
          stack.pop_back();
          for (LetterId a = 0; a < static_cast<LetterId>(dfa->num_letters()); ++a) {
            StateId t = dfa->Next(r, a);
            if (dfa->StopAccepts(t, a)) live = true;
            if (!seen[t]) {
              seen[t] = true;
              stack.push_back(t);
            }
          }
        }
        ASSERT_EQ(dfa->IsSink(q) != 0, !live) << f.ToString() << " state " << q;
      }
    }
  }
  EXPECT_EQ(checked, 1500 * 8);
}

// Property: minimisation keeps every verdict and is idempotent. Random automata (not only
// progression ones) with many equivalent states exercise the refinement.
TEST(MinimizeProperty, KeepsVerdictsOnRandomAutomata) {
  std::mt19937_64 rng(77);
  for (int i = 0; i < 300; ++i) {
    PlanningDfa dfa;
    const int n = 1 + static_cast<int>(rng() % 30), k = 1 + static_cast<int>(rng() % 4);
    dfa.num_states = n;
    dfa.letters.resize(k);
    for (int a = 0; a < k; ++a) dfa.letters[a] = {"l" + std::to_string(a)};
    for (int j = 0; j < n * k; ++j) {
      dfa.next.push_back(static_cast<StateId>(rng() % n));
      dfa.stop_accepts.push_back(rng() % 4 == 0);
    }
    for (int q = 0; q < n; ++q)
      dfa.obligations.push_back(ltl::Formula::Ap("s" + std::to_string(q)));
    dfa.sink = ComputeSinkStates(dfa);
    const PlanningDfa min = MinimizePlanningDfa(dfa);
    ASSERT_LE(min.num_states, n);
    const PlanningDfa again = MinimizePlanningDfa(min);
    EXPECT_EQ(again.num_states, min.num_states);
    EXPECT_EQ(again.next, min.next);
    for (int w = 0; w < 40; ++w) {
      const int len = 1 + static_cast<int>(rng() % 10);
      StateId p = dfa.initial, q = min.initial;
      for (int t = 0; t < len; ++t) {
        const LetterId a = static_cast<LetterId>(rng() % k);
        p = dfa.Next(p, a);
        q = min.Next(q, a);
        ASSERT_EQ(dfa.StopAccepts(p, a), min.StopAccepts(q, a));
      }
    }
  }
}

}  // namespace
}  // namespace ltlcg::automaton

namespace ltlcg::automaton {
namespace {

// The server builds automata from many threads: each build owns its BDD, so concurrent builds
// must give exactly the sequential tables.
TEST(PlanningDfa, ConcurrentBuildsAgreeWithSequentialOnes) {
  std::mt19937_64 rng(8);
  const std::vector<std::string> aps = {"a", "b", "c"};
  std::vector<ltl::Formula> formulas;
  std::vector<PlanningDfa> expected;
  for (int i = 0; i < 64; ++i) {
    formulas.push_back(ltl::RandomFormula(rng, aps, 10));
    expected.push_back(*BuildPlanningDfaFullAlphabet(formulas.back()));
  }
  std::vector<std::uint8_t> same(formulas.size(), 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (std::size_t i = t; i < formulas.size(); i += 4) {
        auto dfa = BuildPlanningDfaFullAlphabet(formulas[i]);
        // Obligations intern formulas, which is shared between threads too.
        same[i] =
            dfa.ok() && dfa->next == expected[i].next &&
            dfa->stop_accepts == expected[i].stop_accepts &&
            ReadableObligations(formulas[i], *dfa) == ReadableObligations(formulas[i], expected[i]);
      }
    });
  }
  for (auto& th : threads) th.join();
  for (std::size_t i = 0; i < formulas.size(); ++i) EXPECT_TRUE(same[i]) << i;
}

}  // namespace
}  // namespace ltlcg::automaton
