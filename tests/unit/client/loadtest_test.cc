// The pure parts of `ltlcg loadtest`: mix parsing and drawing, the loopback check, percentiles,
// and the promise of the sample workload (every sample formula is feasible on every variant).
#include "client/ltlcg/loadtest.h"

#include <gtest/gtest.h>

#include <memory>

#include "core/ltl/parser.h"
#include "core/map/map_json.h"
#include "core/plan/task_planner.h"

namespace ltlcg::loadtest {
namespace {

TEST(ParseMix, ReadsWeightsByName) {
  auto mix = ParseMix("plan:70,translate:20,upload:10");
  ASSERT_TRUE(mix.ok()) << mix.status();
  EXPECT_EQ((*mix)[static_cast<int>(Op::kPlan)], 70);
  EXPECT_EQ((*mix)[static_cast<int>(Op::kTranslate)], 20);
  EXPECT_EQ((*mix)[static_cast<int>(Op::kUpload)], 10);
  EXPECT_EQ((*mix)[static_cast<int>(Op::kSession)], 0);
  EXPECT_EQ(TotalWeight(*mix), 100);
}

TEST(ParseMix, WeightsAreRelativeAndSpacesAllowed) {
  auto mix = ParseMix(" session:3 , plan:1 ");
  ASSERT_TRUE(mix.ok()) << mix.status();
  EXPECT_EQ((*mix)[static_cast<int>(Op::kSession)], 3);
  EXPECT_EQ((*mix)[static_cast<int>(Op::kPlan)], 1);
  EXPECT_EQ(TotalWeight(*mix), 4);
}

TEST(ParseMix, RejectsBadInputNamingThePart) {
  for (const char* bad :
       {"", "plan", "plan:", "plan:x", "plan:-1", "plan:1,plan:2", "fly:10", "plan:0,translate:0",
        "plan:10,,upload:1", "plan:1:2", "plan:99999999999"}) {
    auto mix = ParseMix(bad);
    EXPECT_FALSE(mix.ok()) << "'" << bad << "' was accepted";
    if (!mix.ok()) {
      EXPECT_EQ(mix.status().code(), absl::StatusCode::kInvalidArgument) << bad;
    }
  }
  EXPECT_NE(ParseMix("fly:10").status().message().find("fly"), std::string::npos);
  EXPECT_NE(ParseMix("plan:1,plan:2").status().message().find("twice"), std::string::npos);
}

TEST(PickOp, FollowsTheWeightsExactly) {
  auto mix = ParseMix("plan:70,translate:20,upload:10");
  ASSERT_TRUE(mix.ok());
  std::array<int, kNumOps> counts{};
  for (int u = 0; u < 100; ++u) ++counts[static_cast<int>(PickOp(*mix, u))];
  EXPECT_EQ(counts[static_cast<int>(Op::kPlan)], 70);
  EXPECT_EQ(counts[static_cast<int>(Op::kTranslate)], 20);
  EXPECT_EQ(counts[static_cast<int>(Op::kUpload)], 10);
  EXPECT_EQ(counts[static_cast<int>(Op::kSession)], 0);
  // A zero weight in the middle is never drawn.
  auto gap = ParseMix("plan:1,translate:0,upload:1");
  ASSERT_TRUE(gap.ok());
  EXPECT_EQ(PickOp(*gap, 0), Op::kPlan);
  EXPECT_EQ(PickOp(*gap, 1), Op::kUpload);
}

TEST(IsLoopbackTarget, AcceptsThisMachineOnly) {
  for (const char* ok :
       {"127.0.0.1:50051", "localhost:50051", "LOCALHOST:1", "127.1.2.3:80", "[::1]:50051", "::1",
        "dns:///localhost:50051", "dns:localhost:1", "ipv4:127.0.0.1:50051",
        "ipv4:127.0.0.1:1,127.0.0.2:2", "ipv6:[::1]:50051", "unix:/tmp/ltlcg.sock",
        "unix-abstract:ltlcg", "localhost", "[::ffff:127.0.0.1]:5"}) {
    EXPECT_TRUE(IsLoopbackTarget(ok)) << ok;
  }
  for (const char* bad : {"10.0.0.1:50051", "0.0.0.0:50051", "example.com:443", "myhost:50051",
                          "128.0.0.1:1", "127.0.0:1", "127.0.0.256:1", "localhost.example.com:1",
                          "dns://8.8.8.8/localhost:1", "ipv4:127.0.0.1:1,10.0.0.1:2", "[::2]:1", "",
                          ":50051", "[::1", "127.0.0.1.evil.com:1", "ipv6:[2001:db8::1]:1"}) {
    EXPECT_FALSE(IsLoopbackTarget(bad)) << bad;
  }
}

TEST(Percentile, NearestRank) {
  std::vector<double> empty;
  EXPECT_EQ(Percentile(empty, 50), 0);
  std::vector<double> one = {7};
  EXPECT_EQ(Percentile(one, 1), 7);
  EXPECT_EQ(Percentile(one, 99), 7);
  // 1..100 shuffled: the p-th percentile is p.
  std::vector<double> hundred;
  for (int i = 100; i >= 1; --i) hundred.push_back((i * 37) % 101);
  EXPECT_EQ(Percentile(hundred, 50), 50);
  EXPECT_EQ(Percentile(hundred, 95), 95);
  EXPECT_EQ(Percentile(hundred, 99), 99);
  EXPECT_EQ(Percentile(hundred, 100), 100);
  // Four samples: p50 is the 2nd, p95 and p99 the 4th (ceil(0.95 * 4) = 4).
  std::vector<double> four = {40, 10, 30, 20};
  EXPECT_EQ(Percentile(four, 50), 20);
  EXPECT_EQ(Percentile(four, 75), 30);
  EXPECT_EQ(Percentile(four, 95), 40);
  EXPECT_EQ(Percentile(four, 99), 40);
}

TEST(SampleWorkload, EveryFormulaIsFeasibleOnEveryVariant) {
  const auto start = SampleStart();
  for (std::uint32_t variant = 0; variant < 40; ++variant) {
    auto grid = map::ParseMapJson(SampleMapJson(variant));
    ASSERT_TRUE(grid.ok()) << grid.status();
    auto prepared =
        plan::PrepareMap(std::make_shared<const map::SemanticGrid>(*std::move(grid)), 0.25);
    ASSERT_TRUE(prepared.ok()) << prepared.status();
    EXPECT_EQ((*prepared)->labels.propositions,
              (std::vector<std::string>{"chair", "table", "tv", "sofa", "kitchen", "bed"}));
    for (const std::string& text : SampleFormulas()) {
      auto formula = ltl::ParseFormula(text);
      ASSERT_TRUE(formula.ok()) << text;
      plan::PlanRequest req;
      req.formula = *formula;
      req.start = {start[0], start[1]};
      auto result = plan::PlanTask(**prepared, req);
      ASSERT_TRUE(result.ok()) << text << ": " << result.status();
      EXPECT_EQ(result->status, plan::PlanStatus::kOk)
          << "variant " << variant << ", " << text << ": " << result->diagnosis;
    }
  }
}

TEST(SampleWorkload, VariantsDifferAndRepeat) {
  EXPECT_EQ(SampleMapJson(3), SampleMapJson(3));
  int distinct = 0;
  for (std::uint32_t v = 1; v < 10; ++v) distinct += SampleMapJson(v) != SampleMapJson(0);
  EXPECT_GE(distinct, 5);
}

}  // namespace
}  // namespace ltlcg::loadtest
