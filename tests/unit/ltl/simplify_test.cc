#include "core/ltl/simplify.h"

#include "core/ltl/parser.h"
#include "core/ltl/printer.h"
#include "gtest/gtest.h"

namespace ltlcg::ltl {
namespace {

Formula P(std::string_view text) {
  absl::StatusOr<Formula> f = ParseFormula(text, Syntax::kSpot);
  EXPECT_TRUE(f.ok()) << text << ": " << f.status();
  return f.ok() ? *f : Formula::False();
}

TEST(ToNnf, PushesNegationsToPropositions) {
  const std::pair<const char*, const char*> cases[] = {
      {"!(a & b)", "!a | !b"},
      {"!(a | b)", "!a & !b"},
      {"a -> b", "!a | b"},
      {"!(a -> b)", "a & !b"},
      {"a <-> b", "a & b | !a & !b"},
      {"!(a <-> b)", "a & !b | !a & b"},
      {"!X a", "X !a"},
      {"!F a", "G !a"},
      {"!G a", "F !a"},
      {"!(a U b)", "!a R !b"},
      {"!(a R b)", "!a U !b"},
      {"!(a W b)", "!b U (!a & !b)"},
      {"!G(a -> F b)", "F(a & G !b)"},
      {"F a", "F a"},
  };
  for (const auto& [in, out] : cases) EXPECT_EQ(ToNnf(P(in)), P(out)) << in;
}

TEST(Simplify, Rules) {
  const std::pair<const char*, const char*> cases[] = {
      {"F F a", "F a"},
      {"G G a", "G a"},
      {"F(a U b)", "F b"},
      {"G(a R b)", "G b"},
      {"a U F b", "F b"},
      {"a R G b", "G b"},
      {"true U b", "F b"},
      {"false R b", "G b"},
      {"a W false", "G a"},
      {"true W b", "true"},
      {"X G F a", "G F a"},
      {"F G F a", "G F a"},
      {"G F G a", "F G a"},
      {"X F G a", "F G a"},
      {"G F X a", "G F a"},
      {"F G X a", "F G a"},
      {"F a | F b | c", "F(a | b) | c"},
      {"G a & c & G b", "G(a & b) & c"},
      {"X a & X b", "X(a & b)"},
      {"X a | X b", "X(a | b)"},
      {"a & !a", "false"},
      {"b | a | !a", "true"},
      {"G a & G !a", "false"},
      {"F(F a | F b)", "F(a | b)"},
      // Absorption by syntactic implication: what progression of F(h & F g) leaves after h.
      {"F g | F(h & F g)", "F g"},
      {"F(h & F g) | F g", "F g"},
      {"a | (a & b)", "a"},
      {"(a | b) & a", "a"},
      {"G a & a", "G a"},
      {"F a | a", "F a"},
      {"X a | G a", "X a"},
      {"a U b | b", "a U b"},
      {"G a & F a", "G a"},
      {"F(a U b) | F b", "F b"},
      {"G(a & b) & G a", "G(a & b)"},
      // Neither implies the other: only the F-merge applies.
      {"F a | F(b & F c)", "F(a | (b & F c))"},
      // Not rewritten: X F a is not F a, F X a stays, F G a is not G F a.
      {"X F a", "X F a"},
      {"F X a", "F X a"},
      {"F G a", "F G a"},
      {"G a | G b", "G a | G b"},
      {"F a & F b", "F a & F b"},
  };
  for (const auto& [in, out] : cases) {
    EXPECT_EQ(ToSpot(Simplify(P(in))), ToSpot(P(out))) << in;
  }
}

}  // namespace
}  // namespace ltlcg::ltl
