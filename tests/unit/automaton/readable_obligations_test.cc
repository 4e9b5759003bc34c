// The states' readable obligations: what a person is shown of a planning automaton.
#include "core/automaton/readable_obligations.h"

#include <random>

#include "core/automaton/build_planning_dfa.h"
#include "core/ltl/random_formula.h"
#include "gtest/gtest.h"
#include "tests/unit/automaton/test_util.h"

namespace ltlcg::automaton {
namespace {

using testing::Parse;

// The state reached from `q` by reading `word`.
StateId StateAfter(const PlanningDfa& dfa, StateId q, const std::vector<LetterId>& word) {
  for (LetterId a : word) q = dfa.Next(q, a);
  return q;
}

TEST(ReadableObligations, NameWhatIsLeftOfASequenceInTheUsersTerms) {
  const ltl::Formula f = Parse("F(a & F b) & G !c");
  // Letters: {}, {a}, {b}, {c}.
  auto dfa = BuildPlanningDfa(f, {{}, {"a"}, {"b"}, {"c"}});
  ASSERT_TRUE(dfa.ok()) << dfa.status();
  const std::vector<ltl::Formula> obligations = ReadableObligations(f, *dfa);
  ASSERT_EQ(obligations.size(), static_cast<std::size_t>(dfa->num_states));
  EXPECT_EQ(obligations[dfa->initial], f);
  // After a, only b is left to do, still avoiding c: the done part is not named again.
  EXPECT_EQ(obligations[StateAfter(*dfa, dfa->initial, {1})], Parse("F b & G !c"));
  EXPECT_EQ(obligations[StateAfter(*dfa, dfa->initial, {1, 2})], Parse("G !c"));
  EXPECT_EQ(obligations[StateAfter(*dfa, dfa->initial, {3})], ltl::Formula::False());
}

// Each state's obligation is the task from there on: its own automaton accepts exactly the
// continuations the state accepts (checked on random words over the same letters).
TEST(ReadableObligations, EachIsTheStatesLanguageOnRandomFormulas) {
  std::mt19937_64 rng(24);
  const std::vector<std::string> aps = {"a", "b", "c"};
  for (int i = 0; i < 200; ++i) {
    const ltl::Formula f = ltl::RandomFormula(rng, aps, 2 + i % 12);
    auto dfa = BuildPlanningDfaFullAlphabet(f);
    ASSERT_TRUE(dfa.ok()) << dfa.status();
    const std::vector<ltl::Formula> obligations = ReadableObligations(f, *dfa);
    ASSERT_EQ(obligations.size(), static_cast<std::size_t>(dfa->num_states));
    for (StateId q = 0; q < dfa->num_states; ++q) {
      if (dfa->IsSink(q) && q != dfa->initial) {
        EXPECT_EQ(obligations[q], ltl::Formula::False());
        continue;
      }
      auto own = BuildPlanningDfa(obligations[q], dfa->letters);
      ASSERT_TRUE(own.ok()) << own.status();
      for (int w = 0; w < 20; ++w) {
        std::vector<LetterId> word(1 + rng() % 6);
        for (LetterId& a : word) a = static_cast<LetterId>(rng() % dfa->num_letters());
        const LetterId last = word.back();
        ASSERT_EQ(dfa->StopAccepts(StateAfter(*dfa, q, word), last),
                  own->StopAccepts(StateAfter(*own, own->initial, word), last))
            << f.ToString() << " state " << q << ": " << obligations[q].ToString();
      }
    }
  }
}

}  // namespace
}  // namespace ltlcg::automaton
