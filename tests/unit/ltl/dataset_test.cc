// Every raw_ltl of the three eng2ltl data sets parses with its dialect and round-trips
// exactly through both printers.
#include <fstream>
#include <set>
#include <string>

#include "core/ltl/dialects.h"
#include "core/ltl/parser.h"
#include "core/ltl/printer.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"

namespace ltlcg::ltl {
namespace {

std::set<std::string> DistinctRawLtl(const std::string& domain) {
  std::ifstream in(std::string(LTLCG_SHARED_DIR) + "/data/eng2ltl/" + domain + "/golden.jsonl");
  EXPECT_TRUE(in.good()) << "missing data set " << domain;
  std::set<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    out.insert(nlohmann::json::parse(line).at("raw_ltl").get<std::string>());
  }
  return out;
}

class DatasetTest : public ::testing::TestWithParam<const char*> {};

TEST_P(DatasetTest, EveryFormulaParsesAndRoundTrips) {
  const std::string domain = GetParam();
  absl::StatusOr<ParseOptions> dialect = DatasetDialect(domain);
  ASSERT_TRUE(dialect.ok()) << dialect.status();
  const std::vector<std::string> props = *DatasetPropositions(domain);
  const std::set<std::string> formulas = DistinctRawLtl(domain);
  ASSERT_GT(formulas.size(), 4u);
  ParseOptions spot, lbt;
  spot.syntax = Syntax::kSpot;
  lbt.syntax = Syntax::kLbt;
  for (const std::string& raw : formulas) {
    absl::StatusOr<Formula> f = ParseFormula(raw, *dialect);
    ASSERT_TRUE(f.ok()) << domain << ": " << raw << ": " << f.status();
    for (const std::string& p : f->Propositions()) {
      EXPECT_NE(std::find(props.begin(), props.end(), p), props.end())
          << raw << " has unknown proposition " << p;
    }
    const std::string s = ToSpot(*f), l = ToLbt(*f);
    absl::StatusOr<Formula> back_spot = ParseFormula(s, spot);
    absl::StatusOr<Formula> back_lbt = ParseFormula(l, lbt);
    ASSERT_TRUE(back_spot.ok()) << s << ": " << back_spot.status();
    ASSERT_TRUE(back_lbt.ok()) << l << ": " << back_lbt.status();
    EXPECT_EQ(*back_spot, *f) << raw << " -> " << s;
    EXPECT_EQ(*back_lbt, *f) << raw << " -> " << l;
  }
}

INSTANTIATE_TEST_SUITE_P(Eng2Ltl, DatasetTest, ::testing::Values("drone", "cleanup", "pick"));

TEST(Dialects, LettersArePropositionsInPrefixDialects) {
  ParseOptions cleanup = *DatasetDialect("cleanup");
  EXPECT_EQ(*ParseFormula("G ! X", cleanup), Formula::Globally(Formula::Not(Formula::Ap("X"))));
  EXPECT_EQ(*ParseFormula("& F B G ! R", cleanup),
            Formula::And(Formula::Finally(Formula::Ap("B")),
                         Formula::Globally(Formula::Not(Formula::Ap("R")))));
  ParseOptions pick = *DatasetDialect("pick");
  EXPECT_EQ(*ParseFormula("G & U S ! R F R", pick),
            Formula::Globally(
                Formula::And(Formula::Until(Formula::Ap("S"), Formula::Not(Formula::Ap("R"))),
                             Formula::Finally(Formula::Ap("R")))));
  ParseOptions drone = *DatasetDialect("drone");
  EXPECT_EQ(*ParseFormula("~ ( purple_room ) U ( third_floor )", drone),
            Formula::Until(Formula::Not(Formula::Ap("purple_room")), Formula::Ap("third_floor")));
  EXPECT_FALSE(DatasetDialect("kitchen").ok());
  EXPECT_FALSE(DatasetPropositions("").ok());
  EXPECT_EQ(DatasetPropositions("drone")->size(), 12u);
}

}  // namespace
}  // namespace ltlcg::ltl
