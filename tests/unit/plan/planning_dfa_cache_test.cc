// PlanningDfaCache: hits share one automaton equal to a fresh build, the byte budget holds with
// the least recently used out first, errors and oversized automata are not kept, concurrent
// callers agree, the observer hears every hit and miss; and PlanTask plans the same with a
// given automaton as with its own.
#include "core/plan/planning_dfa_cache.h"

#include <algorithm>
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "core/automaton/build_planning_dfa.h"
#include "core/ltl/parser.h"
#include "gtest/gtest.h"
#include "tests/unit/plan/plan_test_util.h"

namespace ltlcg::plan {
namespace {

using testing::Prepare;

ltl::Formula F(const std::string& text) {
  auto f = ltl::ParseFormula(text);
  EXPECT_TRUE(f.ok()) << f.status();
  return *f;
}

std::shared_ptr<const PreparedMap> Map() {
  return Prepare({"a...#...b", "....#....", "c.......d", "....#..e."});
}

const std::vector<std::string> kFormulas = {"F a",
                                            "F (a & F b)",
                                            "F (a & F (b & F c))",
                                            "!c U d",
                                            "G !e & F (b & F d)",
                                            "F a | F e",
                                            "F (c & F (d & F (e & F a)))"};

TEST(PlanningDfaCache, AHitIsTheSameAutomatonAsAFreshBuild) {
  const auto map = Map();
  std::vector<bool> heard;  // the observer's calls: hit or miss, in order
  PlanningDfaCache cache(PlanningDfaCache::kDefaultMaxBytes,
                         [&heard](bool hit) { heard.push_back(hit); });
  auto first = cache.Get(F("F (a & F b) & G !c"), map->labels);
  ASSERT_TRUE(first.ok()) << first.status();
  auto again = cache.Get(F("F (a & F b) & G !c"), map->labels);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(first->get(), again->get()) << "one shared automaton";
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_EQ(cache.misses(), 1);
  EXPECT_EQ(heard, (std::vector<bool>{false, true}));
  // A lookup with another map's labels is refused before it is a hit or a miss.
  const auto other = Map();
  EXPECT_EQ(cache.Get(F("F a"), other->labels).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(heard.size(), 2u);
  EXPECT_EQ(cache.bytes(), PlanningDfaCache::BytesOf(**first));

  auto fresh = automaton::BuildPlanningDfa(F("F (a & F b) & G !c"), map->labels.LetterNames());
  ASSERT_TRUE(fresh.ok());
  EXPECT_EQ((*first)->num_states, fresh->num_states);
  EXPECT_EQ((*first)->initial, fresh->initial);
  EXPECT_EQ((*first)->next, fresh->next);
  EXPECT_EQ((*first)->stop_accepts, fresh->stop_accepts);
  EXPECT_EQ((*first)->sink, fresh->sink);
}

TEST(PlanningDfaCache, StaysWithinItsBytesDroppingTheLeastRecentlyUsed) {
  const auto map = Map();
  std::vector<std::size_t> sizes;
  for (const auto& text : kFormulas) {
    auto dfa = automaton::BuildPlanningDfa(F(text), map->labels.LetterNames());
    ASSERT_TRUE(dfa.ok()) << text;
    sizes.push_back(PlanningDfaCache::BytesOf(*dfa));
  }
  // Every automaton is cacheable (at most a quarter of the budget), but not all fit at once.
  const std::size_t budget = 4 * *std::max_element(sizes.begin(), sizes.end());
  std::size_t total = 0;
  for (std::size_t s : sizes) total += s;
  ASSERT_GT(total, budget) << "the test needs an eviction";

  PlanningDfaCache cache(budget);
  const std::string& kept = kFormulas[0];
  for (std::size_t i = 1; i < kFormulas.size(); ++i) {
    ASSERT_TRUE(cache.Get(F(kept), map->labels).ok());  // always the most recently used
    ASSERT_TRUE(cache.Get(F(kFormulas[i]), map->labels).ok());
    EXPECT_LE(cache.bytes(), budget);
  }
  const std::int64_t misses = cache.misses();
  ASSERT_TRUE(cache.Get(F(kept), map->labels).ok());
  EXPECT_EQ(cache.misses(), misses) << "the most recently used automaton was kept";
  ASSERT_TRUE(cache.Get(F(kFormulas[1]), map->labels).ok());
  EXPECT_EQ(cache.misses(), misses + 1) << "the least recently used one was dropped";
}

TEST(PlanningDfaCache, KeepsNeitherErrorsNorAutomataAboveAQuarterOfItsBudget) {
  const auto map = Map();
  PlanningDfaCache tiny(16);
  auto a = tiny.Get(F("F (a & F b)"), map->labels);
  auto b = tiny.Get(F("F (a & F b)"), map->labels);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(a->get(), b->get()) << "built each time, not kept";
  EXPECT_EQ(tiny.bytes(), 0u);
  EXPECT_EQ(tiny.misses(), 2);

  PlanningDfaCache cache;
  CancelToken cancelled;
  cancelled.Cancel();
  auto failed = cache.Get(F("F (a & F b)"), map->labels, cancelled);
  EXPECT_EQ(failed.status().code(), absl::StatusCode::kCancelled);
  EXPECT_EQ(cache.bytes(), 0u);
  EXPECT_TRUE(cache.Get(F("F (a & F b)"), map->labels).ok()) << "a later call builds it";
}

TEST(PlanningDfaCache, ConcurrentCallersGetOneAutomatonPerFormula) {
  const auto map = Map();
  std::atomic<std::int64_t> heard_hits{0}, heard_misses{0};
  PlanningDfaCache cache(PlanningDfaCache::kDefaultMaxBytes,
                         [&](bool hit) { ++(hit ? heard_hits : heard_misses); });
  std::vector<std::vector<const automaton::PlanningDfa*>> seen(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 50; ++round) {
        for (const auto& text : kFormulas) {
          auto dfa = cache.Get(F(text), map->labels);
          seen[t].push_back(dfa.ok() ? dfa->get() : nullptr);
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  // In the last round every call of a formula is a hit on the one copy kept.
  const std::size_t last_round = seen[0].size() - kFormulas.size();
  for (std::size_t i = 0; i < kFormulas.size(); ++i) {
    const automaton::PlanningDfa* kept = seen[0][last_round + i];
    ASSERT_NE(kept, nullptr) << kFormulas[i];
    for (int t = 1; t < 4; ++t) EXPECT_EQ(seen[t][last_round + i], kept) << kFormulas[i];
  }
  EXPECT_EQ(cache.hits() + cache.misses(), 4 * 50 * static_cast<std::int64_t>(kFormulas.size()));
  EXPECT_LE(cache.misses(), 4 * static_cast<std::int64_t>(kFormulas.size()));
  // The observer heard every lookup, from all threads.
  EXPECT_EQ(heard_hits.load(), cache.hits());
  EXPECT_EQ(heard_misses.load(), cache.misses());
}

TEST(PlanningDfaCache, PlanTaskPlansTheSameWithAGivenAutomaton) {
  const auto map = Map();
  PlanningDfaCache cache;
  for (const auto& text : kFormulas) {
    PlanRequest own;
    own.formula = F(text);
    own.start = {2, 1};
    auto planned = PlanTask(*map, own);
    ASSERT_TRUE(planned.ok()) << planned.status();

    PlanRequest given = own;
    auto dfa = cache.Get(own.formula, map->labels);
    ASSERT_TRUE(dfa.ok());
    given.dfa = *dfa;
    auto with_dfa = PlanTask(*map, given);
    ASSERT_TRUE(with_dfa.ok()) << with_dfa.status();
    EXPECT_EQ(with_dfa->status, planned->status) << text;
    EXPECT_EQ(with_dfa->cost, planned->cost) << text;
    EXPECT_EQ(with_dfa->cells, planned->cells) << text;
    EXPECT_EQ(with_dfa->states, planned->states) << text;
    EXPECT_EQ(with_dfa->dfa.get(), dfa->get()) << "the result carries the given automaton";
  }
  // An automaton over another map's letters is refused, not misread.
  const auto other = Prepare({"a.b"});
  EXPECT_EQ(cache.Get(F("F a"), other->labels).status().code(), absl::StatusCode::kInvalidArgument)
      << "a cache serves one map";
  PlanningDfaCache other_cache;
  auto foreign = other_cache.Get(F("F a"), other->labels);
  ASSERT_TRUE(foreign.ok());
  PlanRequest wrong;
  wrong.formula = F("F a");
  wrong.start = {2, 1};
  wrong.dfa = *foreign;
  EXPECT_EQ(PlanTask(*map, wrong).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace ltlcg::plan
