#include "core/ltl/printer.h"

#include <string>
#include <vector>

#include "core/ltl/parser.h"
#include "gtest/gtest.h"

namespace ltlcg::ltl {
namespace {

Formula A(std::string_view n) { return Formula::Ap(n); }

Formula Spot(std::string_view text) {
  absl::StatusOr<Formula> f = ParseFormula(text, Syntax::kSpot);
  EXPECT_TRUE(f.ok()) << text << ": " << f.status();
  return f.ok() ? *f : Formula::False();
}

TEST(ToSpot, MinimalParentheses) {
  const std::pair<const char*, const char*> cases[] = {
      {"a", "a"},
      {"!a U b", "!a U b"},
      {"!(a U b)", "!(a U b)"},
      {"F(a & F(b))", "F(a & F b)"},
      {"(a U b) U c", "(a U b) U c"},
      {"a U (b U c)", "a U b U c"},
      {"a -> (b -> c)", "a -> b -> c"},
      {"(a -> b) -> c", "(a -> b) -> c"},
      {"a & (b | c)", "a & (b | c)"},
      {"(a & b) | c", "a & b | c"},
      {"a & (b U c)", "a & b U c"},
      {"(a & b) U c", "(a & b) U c"},
      {"G F a", "G F a"},
      {"! F a", "!F a"},
      {"X (a | b)", "X(a | b)"},
      {"F !a", "F !a"},
      {"(a <-> b) <-> c", "(a <-> b) <-> c"},
      {"a <-> (b | c)", "a <-> b | c"},
      {"(a | b) -> c & d", "a | b -> c & d"},
      {"true & X b", "X b"},
      {"a W (b R c)", "a W b R c"},
      {"!(a -> b)", "!(a -> b)"},
  };
  for (const auto& [in, out] : cases) EXPECT_EQ(ToSpot(Spot(in)), out) << in;
}

TEST(ToSpot, ConstantsAndToString) {
  EXPECT_EQ(ToSpot(Formula::True()), "true");
  EXPECT_EQ(ToSpot(Formula::False()), "false");
  const Formula f = Formula::Finally(A("a"));
  EXPECT_EQ(f.ToString(), ToSpot(f));
}

TEST(ToSpot, QuotesNamesThatAreNotPlainIdentifiers) {
  for (const char* name : {"X", "F", "G", "U", "R", "W", "true", "false", "GF", "XXX", "a b", "1",
                           "", "q\"x", "back\\slash", "-x"}) {
    const Formula f = Formula::Finally(A(name));
    const std::string text = ToSpot(f);
    EXPECT_EQ(Spot(text), f) << name << " printed as " << text;
    EXPECT_NE(text.find('"'), std::string::npos) << text;
  }
  for (const char* name : {"a", "Fa", "Xray", "landmark_1", "T", "i", "e", "t", "f", "V"}) {
    EXPECT_EQ(ToSpot(A(name)), name);
  }
}

TEST(ToLbt, PrefixForms) {
  EXPECT_EQ(ToLbt(Spot("F(a & F b)")), "F & a F b");
  EXPECT_EQ(ToLbt(Spot("!a U b")), "U ! a b");
  EXPECT_EQ(ToLbt(Spot("a & b & c")), "& a & b c");  // balanced: log2(n) pending operators
  EXPECT_EQ(ToLbt(Spot("(a | b | c | d)")), "| | a b | c d");
  EXPECT_EQ(ToLbt(Spot("a -> b <-> c")), "i a e b c");
  EXPECT_EQ(ToLbt(Spot("a R b W X c")), "R a W b X c");
  EXPECT_EQ(ToLbt(Formula::True()), "t");
  EXPECT_EQ(ToLbt(Formula::False()), "f");
  EXPECT_EQ(ToLbt(Formula::And(A("X"), A("t"))), "& \"X\" \"t\"");
  EXPECT_EQ(ToLbt(A("R")), "\"R\"");
  EXPECT_EQ(ToLbt(A("true")), "true");
}

// A flat conjunction of many more operands than the default depth limit (depth 2) prints, in
// both syntaxes, to text that parses back under the default limits: the LBT form nests its
// binary operators as a balanced tree (found by fuzz_ltl_parser: a 20-operand conjunction
// printed as 19 leading `&` exceeded the formula's own depth + 16).
TEST(Printers, WideConjunctionRoundTripsWithDefaultLimits) {
  std::vector<Formula> atoms;
  for (int i = 0; i < 5000; ++i) atoms.push_back(A("p" + std::to_string(i)));
  const Formula wide = Formula::And(atoms);
  ASSERT_EQ(wide.depth(), 2u);
  ParseOptions lbt;
  lbt.syntax = Syntax::kLbt;
  absl::StatusOr<Formula> back = ParseFormula(ToLbt(wide), lbt);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(*back, wide);
  ParseOptions tight = lbt;  // log2(5000) < 13 pending operators
  tight.limits.max_depth = 16;
  EXPECT_TRUE(ParseFormula(ToLbt(wide), tight).ok());
  ParseOptions spot;
  spot.syntax = Syntax::kSpot;
  back = ParseFormula(ToSpot(wide), spot);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(*back, wide);
}

// A formula exactly at the default depth limit prints to text that parses back under the
// default limits; one level more is rejected.
TEST(Printers, DepthLimitFormulasRoundTripWithDefaultLimits) {
  for (int shape = 0; shape < 4; ++shape) {
    Formula f = A("a");
    while (f.depth() < 1000) {
      const Formula b = A(f.depth() % 2 ? "b" : "c");
      switch ((shape + f.depth()) % 4) {
        case 0:
          f = Formula::Finally(f);
          break;
        case 1:
          f = Formula::And(b, f);
          break;
        case 2:
          f = Formula::Until(f, b);
          break;
        default:
          f = Formula::Or(f, Formula::Not(b));
          break;
      }
    }
    ASSERT_EQ(f.depth(), 1000u);
    absl::StatusOr<Formula> s = ParseFormula(ToSpot(f), Syntax::kSpot);
    absl::StatusOr<Formula> l = ParseFormula(ToLbt(f), Syntax::kLbt);
    ASSERT_TRUE(s.ok()) << s.status();
    ASSERT_TRUE(l.ok()) << l.status();
    EXPECT_EQ(*s, f);
    EXPECT_EQ(*l, f);
    const Formula deeper = Formula::Next(f);
    EXPECT_FALSE(ParseFormula(ToSpot(deeper), Syntax::kSpot).ok());
    EXPECT_FALSE(ParseFormula(ToLbt(deeper), Syntax::kLbt).ok());
  }
}

TEST(Printers, DeepFormulasDoNotRecurse) {
  // Depth 100000 is far beyond the parser's limits; the printers must still cope.
  Formula f = A("a");
  for (int i = 0; i < 100000; ++i) f = i % 2 ? Formula::Next(f) : Formula::Until(A("b"), f);
  const std::string spot = ToSpot(f);
  const std::string lbt = ToLbt(f);
  EXPECT_EQ(spot.substr(0, 8), "X(b U X(");
  EXPECT_EQ(lbt.substr(0, 10), "X U b X U ");
  ParseOptions big;
  big.limits.max_depth = 200000;
  big.limits.max_nodes = 1000000;
  big.syntax = Syntax::kSpot;
  EXPECT_EQ(*ParseFormula(spot, big), f);
  big.syntax = Syntax::kLbt;
  EXPECT_EQ(*ParseFormula(lbt, big), f);
}

}  // namespace
}  // namespace ltlcg::ltl
