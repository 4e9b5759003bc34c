// JSON, DOT and HOA writers of the planning automaton.
#include "core/automaton/dfa_io.h"

#include "absl/strings/match.h"
#include "absl/strings/str_split.h"
#include "core/automaton/build_planning_dfa.h"
#include "core/automaton/readable_obligations.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/unit/automaton/test_util.h"

namespace ltlcg::automaton {
namespace {

using testing::Parse;

TEST(DfaIo, JsonHasEveryTableAndMatchesTheAutomaton) {
  auto dfa = BuildPlanningDfaFullAlphabet(Parse("F(a & F b) & G !c"));
  ASSERT_TRUE(dfa.ok());
  EXPECT_FALSE(nlohmann::json::parse(DfaToJson(*dfa)).contains("obligations"));
  dfa->obligations = ReadableObligations(Parse("F(a & F b) & G !c"), *dfa);
  const auto j = nlohmann::json::parse(DfaToJson(*dfa));
  for (const char* key : {"states", "initial", "letters", "transitions", "stop_accepts", "sink",
                          "obligations", "propositions", "num_states"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  ASSERT_EQ(j["num_states"].get<int>(), dfa->num_states);
  EXPECT_EQ(j["letters"].size(), 8u);
  EXPECT_EQ(j["obligations"][0].get<std::string>(), "F(a & F b) & G !c");
  for (StateId q = 0; q < dfa->num_states; ++q) {
    EXPECT_EQ(j["sink"][q].get<bool>(), dfa->IsSink(q) != 0);
    for (LetterId a = 0; a < 8; ++a) {
      EXPECT_EQ(j["transitions"][q][a].get<int>(), dfa->Next(q, a));
      EXPECT_EQ(j["stop_accepts"][q][a].get<bool>(), dfa->StopAccepts(q, a) != 0);
    }
  }
}

TEST(DfaIo, HoaIsDeterministicBuchiWithOneEdgePerLetter) {
  auto dfa = BuildPlanningDfaFullAlphabet(Parse("F a & G !b"));
  ASSERT_TRUE(dfa.ok());
  const std::string hoa = DfaToHoa(*dfa, "F a & G !b");
  EXPECT_TRUE(absl::StartsWith(hoa, "HOA: v1\n"));
  EXPECT_TRUE(absl::StrContains(hoa, "States: 3\n"));
  EXPECT_TRUE(absl::StrContains(hoa, "AP: 2 \"a\" \"b\"\n"));
  EXPECT_TRUE(absl::StrContains(hoa, "Acceptance: 1 Inf(0)\n"));
  EXPECT_TRUE(absl::StrContains(hoa, "deterministic complete"));
  EXPECT_TRUE(absl::EndsWith(hoa, "--END--\n"));
  int edges = 0, marked = 0;
  for (absl::string_view line : absl::StrSplit(hoa, '\n')) {
    if (absl::StartsWith(line, "[")) ++edges;
    if (absl::StartsWith(line, "[") && absl::EndsWith(line, "{0}")) ++marked;
  }
  EXPECT_EQ(edges, 3 * 4);
  // Stopping accepted: after {a} from the start and after any {} or {a} once a was seen.
  EXPECT_EQ(marked, 1 + 2);
}

TEST(DfaIo, HoaOverMapLettersMergesLettersWithTheSameProjection) {
  auto dfa = BuildPlanningDfa(Parse("F a"), {{}, {"door"}, {"a"}, {"a", "door"}});
  ASSERT_TRUE(dfa.ok());
  const std::string hoa = DfaToHoa(*dfa);
  int edges = 0;
  for (absl::string_view line : absl::StrSplit(hoa, '\n')) edges += absl::StartsWith(line, "[");
  EXPECT_EQ(edges, 2 * 2);
}

TEST(DfaIo, DotQuotesNamesAndMarksSinks) {
  auto dfa = BuildPlanningDfaFullAlphabet(Parse("\"x \\\"y\" U a"));
  ASSERT_TRUE(dfa.ok()) << dfa.status();
  dfa->obligations = ReadableObligations(Parse("\"x \\\"y\" U a"), *dfa);
  const std::string dot = DfaToDot(*dfa);
  EXPECT_TRUE(absl::StartsWith(dot, "digraph planning_dfa {"));
  EXPECT_TRUE(absl::StrContains(dot, "\\\\\\\"y")) << dot;  // \" inside the name, escaped again
  EXPECT_TRUE(absl::StrContains(dot, "dashed"));            // the false sink
  EXPECT_TRUE(absl::StrContains(dot, "darkgreen"));
}

}  // namespace
}  // namespace ltlcg::automaton
