// GameTraversalBenchmark runner (core/eval/gtb.h): formulas, scoring, quirks, and the real
// data set end to end.
#include "core/eval/gtb.h"

#include <fstream>
#include <sstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ltlcg::eval {
namespace {

using ::testing::HasSubstr;

TEST(Gtb, InstructionAndReferenceFormulas) {
  const std::vector<std::string> o = {"objective_1", "objective_2", "objective_3"};
  EXPECT_EQ(GtbInstruction(o),
            "Complete objective_1, then complete objective_2, and then objective_3.");
  EXPECT_EQ(SequenceFormula(o, Sequencing::kLoose).ToString(),
            "F(objective_1 & F(objective_2 & F objective_3))");
  EXPECT_EQ(SequenceFormula(o, Sequencing::kStrict).ToString(),
            "F(objective_1 & F(objective_2 & F objective_3)) & !objective_2 U objective_1 & "
            "!objective_3 U objective_2");
}

// Row 1 is a corridor with the start '@' at col 1. m0: near then far (fine). m1: far then
// near -- the near one lies on the only route to the far one, so "then" forbids every path.
// m2: one objective on a wall, one out of range.
constexpr char kMaps[] = R"([
 {"experiment_id":"m0","environment":"#####\n#@..#\n#####","walkable_tiles":"['.']",
  "objectives":{"near":[".",1,2],"far":[".",1,3]},"path_length":2},
 {"experiment_id":"m1","environment":"######\n#@...#\n######","walkable_tiles":"['.']",
  "objectives":{"far":[".",1,4],"near":[".",1,2]},"path_length":5},
 {"experiment_id":"m2","environment":"#####\n#@..#\n#####","walkable_tiles":"['.']",
  "objectives":{"ok":[".",1,3],"wall":["#",0,2],"away":[".",9,9]},"path_length":2}
])";

TEST(Gtb, ScoresQuirksAndSequencingConflicts) {
  auto maps = ParseGtb(kMaps);
  ASSERT_TRUE(maps.ok()) << maps.status();
  ASSERT_EQ(maps->size(), 3u);
  GtbOptions options;
  options.first_map = 0;
  auto strict = RunGtb(*maps, ReferenceTranslator(Sequencing::kStrict), options);
  ASSERT_TRUE(strict.ok()) << strict.status();
  ASSERT_EQ(strict->maps.size(), 3u);
  EXPECT_EQ(strict->maps[0].status, "OK");
  EXPECT_EQ(strict->maps[0].path_length, 2);
  EXPECT_EQ(strict->maps[0].reached, 2);
  // m1: reaching col 4 passes col 2 (objective_2) first: a sequencing conflict.
  EXPECT_EQ(strict->maps[1].status, "INFEASIBLE");
  EXPECT_THAT(strict->maps[1].explanation, HasSubstr("sequencing conflict"));
  EXPECT_EQ(strict->maps[1].reached, 0);
  // m2: one objective on a wall, one out of range; the reachable one is planned.
  EXPECT_EQ(strict->maps[2].status, "PARTIAL");
  EXPECT_EQ(strict->maps[2].reached, 1);
  EXPECT_EQ(strict->maps[2].quirks.size(), 2u);
  EXPECT_EQ(strict->objectives, 7);
  EXPECT_EQ(strict->reached, 3);
  EXPECT_EQ(strict->solved_maps, 1);
  auto loose = RunGtb(*maps, ReferenceTranslator(Sequencing::kLoose), options);
  ASSERT_TRUE(loose.ok());
  EXPECT_EQ(loose->maps[1].status, "OK");
  EXPECT_EQ(loose->maps[1].reached, 2);
  EXPECT_EQ(loose->maps[1].path_length, 5);
  EXPECT_EQ(loose->reached, 5);
}

TEST(Gtb, RejectsMalformedData) {
  EXPECT_FALSE(ParseGtb("{").ok());
  EXPECT_FALSE(ParseGtb(R"([{"environment":"@"}])").ok());
  EXPECT_FALSE(ParseGtb(R"([{"environment":"@","objectives":{"x":[1,2]}}])").ok());
}

TEST(Gtb, RealBenchmarkEveryFailureExplained) {
  std::ifstream in(LTLCG_SHARED_DIR "/data/gtb/traversal_benchmark.json");
  if (!in) GTEST_SKIP() << "GTB data not available";
  std::stringstream buf;
  buf << in.rdbuf();
  auto maps = ParseGtb(buf.str());
  ASSERT_TRUE(maps.ok()) << maps.status();
  auto report = RunGtb(*maps, ReferenceTranslator(Sequencing::kStrict));
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_EQ(report->maps.size(), 149u);
  EXPECT_EQ(report->objectives, 903);
  for (const GtbMapResult& m : report->maps) {
    if (m.status == "OK") {
      EXPECT_EQ(m.reached, m.objectives) << m.index;
    } else {
      EXPECT_FALSE(m.explanation.empty()) << m.index;
    }
  }
  // The strict "then" idiom loses the maps whose objectives cannot be visited in order; the
  // plain sequence reaches nearly every objective the maps allow (paper, GPT-4o: 78.91 %).
  auto loose = RunGtb(*maps, ReferenceTranslator(Sequencing::kLoose));
  ASSERT_TRUE(loose.ok());
  EXPECT_GT(report->accuracy, 75.0);
  EXPECT_GT(loose->accuracy, 95.0);
  EXPECT_GE(loose->reached, report->reached);
  for (std::size_t i = 0; i < report->maps.size(); ++i) {
    // Whatever strict solves, loose solves with a path no longer.
    if (report->maps[i].status == "OK") {
      EXPECT_EQ(loose->maps[i].status, "OK");
      EXPECT_LE(loose->maps[i].path_length, report->maps[i].path_length);
    }
  }
}

}  // namespace
}  // namespace ltlcg::eval
