// Every distinct raw_ltl of the eng2ltl data sets (../shared/data/eng2ltl) through the
// automata: equivalent to itself and to its printed round trips, and its planning automaton
// agrees with direct evaluation on random stutter-ended words.
#include <fstream>
#include <random>
#include <set>

#include "core/automaton/build_planning_dfa.h"
#include "core/automaton/equivalence.h"
#include "core/ltl/dialects.h"
#include "core/ltl/lasso_eval.h"
#include "core/ltl/parser.h"
#include "core/ltl/printer.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/unit/automaton/test_util.h"

namespace ltlcg::automaton {
namespace {

struct DatasetFormula {
  std::string domain, raw;
  ltl::Formula formula;
};

std::vector<DatasetFormula> LoadDistinct() {
  std::vector<DatasetFormula> out;
  for (const std::string domain : {"drone", "cleanup", "pick"}) {
    const std::string path =
        std::string(LTLCG_SHARED_DIR) + "/data/eng2ltl/" + domain + "/golden.jsonl";
    std::ifstream in(path);
    EXPECT_TRUE(in.good()) << path;
    auto dialect = ltl::DatasetDialect(domain);
    EXPECT_TRUE(dialect.ok()) << dialect.status();
    std::set<std::string> seen;
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      const std::string raw = nlohmann::json::parse(line).at("raw_ltl").get<std::string>();
      if (!seen.insert(raw).second) continue;
      auto f = ltl::ParseFormula(raw, *dialect);
      EXPECT_TRUE(f.ok()) << domain << ": " << raw << ": " << f.status();
      if (f.ok()) out.push_back({domain, raw, *f});
    }
  }
  return out;
}

TEST(Dataset, EveryFormulaIsEquivalentToItselfAndItsRoundTrips) {
  const auto formulas = LoadDistinct();
  EXPECT_EQ(formulas.size(), 399u);  // ../shared/bench/README.md
  ltl::ParseOptions spot, lbt;
  spot.syntax = ltl::Syntax::kSpot;
  lbt.syntax = ltl::Syntax::kLbt;
  for (const auto& d : formulas) {
    auto self = CheckEquivalence(d.formula, d.formula);
    ASSERT_TRUE(self.ok()) << d.raw << ": " << self.status();
    EXPECT_TRUE(self->equivalent) << d.raw;
    for (const auto& [text, options] :
         {std::pair{ltl::ToSpot(d.formula), spot}, std::pair{ltl::ToLbt(d.formula), lbt}}) {
      auto back = ltl::ParseFormula(text, options);
      ASSERT_TRUE(back.ok()) << text << ": " << back.status();
      auto r = CheckEquivalence(d.formula, *back);
      ASSERT_TRUE(r.ok()) << r.status();
      EXPECT_TRUE(r->equivalent) << d.raw << " vs " << text;
    }
    // A negation is never equivalent, and the witness is real.
    auto neg = CheckEquivalence(d.formula, ltl::Formula::Not(d.formula));
    ASSERT_TRUE(neg.ok());
    ASSERT_FALSE(neg->equivalent) << d.raw;
    EXPECT_NE(ltl::EvaluateOnLasso(d.formula, neg->witness->prefix, neg->witness->loop),
              ltl::EvaluateOnLasso(ltl::Formula::Not(d.formula), neg->witness->prefix,
                                   neg->witness->loop));
  }
}

TEST(Dataset, PlanningAutomataAgreeWithEvaluation) {
  std::mt19937_64 rng(1234);
  for (const auto& d : LoadDistinct()) {
    auto dfa = BuildPlanningDfaFullAlphabet(d.formula);
    ASSERT_TRUE(dfa.ok()) << d.raw << ": " << dfa.status();
    const auto props = d.formula.Propositions();
    for (int w = 0; w < 20; ++w) {
      auto word = testing::RandomWord(rng, props, 1, 8);
      auto verdict = AcceptsFiniteWord(d.formula, word);
      ASSERT_TRUE(verdict.ok());
      ASSERT_EQ(*verdict, ltl::EvaluateOnStutteredWord(d.formula, word)) << d.raw;
    }
  }
}

}  // namespace
}  // namespace ltlcg::automaton
