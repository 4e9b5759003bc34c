#include "core/ltl/parser.h"

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ltlcg::ltl {
namespace {

using ::testing::HasSubstr;

Formula A(std::string_view n) { return Formula::Ap(n); }

Formula Parse(std::string_view text, Syntax syntax = Syntax::kSpot) {
  ParseOptions o;
  o.syntax = syntax;
  absl::StatusOr<Formula> f = ParseFormula(text, o);
  EXPECT_TRUE(f.ok()) << text << ": " << f.status();
  return f.ok() ? *f : Formula::False();
}

std::string Error(std::string_view text, Syntax syntax = Syntax::kSpot, ParseLimits limits = {}) {
  ParseOptions o;
  o.syntax = syntax;
  o.limits = limits;
  absl::StatusOr<Formula> f = ParseFormula(text, o);
  EXPECT_FALSE(f.ok()) << text << " parsed as " << (f.ok() ? f->ToString() : "");
  if (f.ok()) return "";
  EXPECT_EQ(f.status().code(), absl::StatusCode::kInvalidArgument);
  return std::string(f.status().message());
}

TEST(SpotParser, AtomsAndConstants) {
  EXPECT_EQ(Parse("a"), A("a"));
  EXPECT_EQ(Parse("  red_room.2  "), A("red_room.2"));
  EXPECT_EQ(Parse("_x9"), A("_x9"));
  EXPECT_EQ(Parse("true"), Formula::True());
  EXPECT_EQ(Parse("1"), Formula::True());
  EXPECT_EQ(Parse("false"), Formula::False());
  EXPECT_EQ(Parse("0"), Formula::False());
  EXPECT_EQ(Parse("\"X\""), A("X"));
  EXPECT_EQ(Parse("\"a b\""), A("a b"));
  EXPECT_EQ(Parse("\"q\\\"x\\\\\""), A("q\"x\\"));
  EXPECT_EQ(Parse("\"\""), A(""));
}

TEST(SpotParser, OperatorSpellings) {
  const Formula a = A("a"), b = A("b");
  EXPECT_EQ(Parse("!a"), Formula::Not(a));
  EXPECT_EQ(Parse("~a"), Formula::Not(a));
  EXPECT_EQ(Parse("a & b"), Formula::And(a, b));
  EXPECT_EQ(Parse("a && b"), Formula::And(a, b));
  EXPECT_EQ(Parse("a | b"), Formula::Or(a, b));
  EXPECT_EQ(Parse("a || b"), Formula::Or(a, b));
  EXPECT_EQ(Parse("a -> b"), Formula::Implies(a, b));
  EXPECT_EQ(Parse("a => b"), Formula::Implies(a, b));
  EXPECT_EQ(Parse("a <-> b"), Formula::Equiv(a, b));
  EXPECT_EQ(Parse("a <=> b"), Formula::Equiv(a, b));
  EXPECT_EQ(Parse("a U b"), Formula::Until(a, b));
  EXPECT_EQ(Parse("a R b"), Formula::Release(a, b));
  EXPECT_EQ(Parse("a W b"), Formula::WeakUntil(a, b));
  EXPECT_EQ(Parse("X a"), Formula::Next(a));
  EXPECT_EQ(Parse("F a"), Formula::Finally(a));
  EXPECT_EQ(Parse("<> a"), Formula::Finally(a));
  EXPECT_EQ(Parse("G a"), Formula::Globally(a));
  EXPECT_EQ(Parse("[] a"), Formula::Globally(a));
  EXPECT_EQ(Parse("[]<>a"), Formula::Globally(Formula::Finally(a)));
  EXPECT_EQ(Parse("X(a)"), Formula::Next(a));
  EXPECT_EQ(Parse("a&b|!a"), Formula::Or(Formula::And(a, b), Formula::Not(a)));
}

TEST(SpotParser, PrecedenceAndAssociativity) {
  const Formula a = A("a"), b = A("b"), c = A("c");
  // Unary binds tightest: !a U b = (!a) U b, F a U b = (F a) U b.
  EXPECT_EQ(Parse("!a U b"), Formula::Until(Formula::Not(a), b));
  EXPECT_EQ(Parse("F a U b"), Formula::Until(Formula::Finally(a), b));
  // U binds tighter than &, & tighter than |, | tighter than ->.
  EXPECT_EQ(Parse("a & b U c"), Formula::And(a, Formula::Until(b, c)));
  EXPECT_EQ(Parse("a | b & c"), Formula::Or(a, Formula::And(b, c)));
  EXPECT_EQ(Parse("a -> b | c"), Formula::Implies(a, Formula::Or(b, c)));
  EXPECT_EQ(Parse("a | b -> c"), Formula::Implies(Formula::Or(a, b), c));
  // Right associative: U R W, -> <->.
  EXPECT_EQ(Parse("a U b U c"), Formula::Until(a, Formula::Until(b, c)));
  EXPECT_EQ(Parse("a U b R c"), Formula::Until(a, Formula::Release(b, c)));
  EXPECT_EQ(Parse("(a U b) U c"), Formula::Until(Formula::Until(a, b), c));
  EXPECT_EQ(Parse("a -> b -> c"), Formula::Implies(a, Formula::Implies(b, c)));
  EXPECT_EQ(Parse("a <-> b -> c"), Formula::Equiv(a, Formula::Implies(b, c)));
  // n-ary: one flat node, operand order kept.
  Formula abc = Parse("a & b & c");
  ASSERT_EQ(abc.op(), Op::kAnd);
  EXPECT_EQ(abc.num_children(), 3u);
  EXPECT_EQ(abc, Formula::And({a, b, c}));
  EXPECT_EQ(Parse("a & (b & c)"), abc);
  EXPECT_EQ(Parse("(a & b) & c"), abc);
}

TEST(SpotParser, FgxRunsAreOperatorsOtherWordsAreNames) {
  const Formula a = A("a");
  EXPECT_EQ(Parse("GF a"), Formula::Globally(Formula::Finally(a)));
  EXPECT_EQ(Parse("XXa"), A("XXa"));
  EXPECT_EQ(Parse("XX a"), Formula::Next(Formula::Next(a)));
  EXPECT_EQ(Parse("Fa"), A("Fa"));
  EXPECT_EQ(Parse("Xray"), A("Xray"));
  EXPECT_EQ(Parse("Until"), A("Until"));
}

TEST(SpotParser, DroneDatasetSyntax) {
  EXPECT_EQ(Parse("~ ( purple_room ) U ( third_floor )"),
            Formula::Until(Formula::Not(A("purple_room")), A("third_floor")));
  EXPECT_EQ(Parse("F ( red_room & F ( landmark_3 ) )"),
            Formula::Finally(Formula::And(A("red_room"), Formula::Finally(A("landmark_3")))));
}

TEST(SpotParser, ErrorsNameColumnAndExpectation) {
  EXPECT_EQ(Error("F (a & b"),
            "column 9: expected ')' to close '(' at column 3, found end of input");
  EXPECT_EQ(Error("a &"), "column 4: expected a formula after '&' at column 3, found end of input");
  EXPECT_EQ(Error(""), "column 1: expected a formula, found end of input");
  EXPECT_EQ(Error("a b"), "column 3: expected a binary operator or end of input, found name 'b'");
  EXPECT_EQ(Error("(a b)"),
            "column 4: expected a binary operator or ')' to close '(' at column 1, found name 'b'");
  EXPECT_EQ(Error("a)"), "column 2: found ')' without a matching '('");
  EXPECT_EQ(Error("()"), "column 2: expected a formula after '(' at column 1, found ')'");
  EXPECT_EQ(Error("a U U b"), "column 5: expected a formula after 'U' at column 3, found 'U'");
  EXPECT_EQ(Error("a $ b"), "column 3: unexpected '$'");
  EXPECT_EQ(Error("a - b"), "column 3: unexpected '-'");
  EXPECT_THAT(Error("F 12"), HasSubstr("column 3: unexpected '12'"));
  EXPECT_EQ(Error("\"abc"),
            "column 5: expected '\"' to close the name quoted at column 1, found end of input");
  EXPECT_EQ(Error("X"), "column 2: expected a formula after 'X' at column 1, found end of input");
  EXPECT_THAT(Error("a\x01"), HasSubstr("character 0x01"));
}

TEST(SpotParser, LimitsTurnHostileInputIntoErrors) {
  ParseLimits small;
  small.max_length = 10;
  EXPECT_THAT(Error("a & b & c & d", Syntax::kSpot, small), HasSubstr("max_length"));
  small = {};
  small.max_depth = 5;
  EXPECT_THAT(Error("(((((((((((a)))))))))))", Syntax::kSpot, small), HasSubstr("max_depth"));
  EXPECT_TRUE(ParseFormula("((((((a))))))", ParseOptions{Syntax::kSpot, {}, small}).ok());
  EXPECT_THAT(Error("!X!X!X!X a", Syntax::kSpot, small), HasSubstr("max_depth"));
  // Left-leaning mixed chains keep the stack short but still build a deep tree.
  small.max_depth = 3;
  EXPECT_THAT(Error("a U b & c | d", Syntax::kSpot, small), HasSubstr("max_depth"));
  EXPECT_TRUE(ParseFormula("a U b & c", ParseOptions{Syntax::kSpot, {}, small}).ok());
  small = {};
  small.max_nodes = 4;
  EXPECT_THAT(Error("a & b & c", Syntax::kSpot, small), HasSubstr("max_nodes"));

  // Default limits: a million opening parentheses is an error, not a stack overflow.
  std::string deep(1'000'000, '(');
  EXPECT_THAT(Error(deep), HasSubstr("max_depth"));
  std::string nots(500'000, '!');
  nots += "a";
  EXPECT_THAT(Error(nots), HasSubstr("max_depth"));
  // Long flat formulas are fine.
  std::string wide = "a0";
  for (int i = 1; i < 5000; ++i) wide += " & a" + std::to_string(i);
  EXPECT_EQ(Parse(wide).num_children(), 5000u);
}

TEST(LbtParser, Operators) {
  const Formula a = A("a"), b = A("b");
  EXPECT_EQ(Parse("& a b", Syntax::kLbt), Formula::And(a, b));
  EXPECT_EQ(Parse("| a b", Syntax::kLbt), Formula::Or(a, b));
  EXPECT_EQ(Parse("! a", Syntax::kLbt), Formula::Not(a));
  EXPECT_EQ(Parse("!a", Syntax::kLbt), Formula::Not(a));
  EXPECT_EQ(Parse("i a b", Syntax::kLbt), Formula::Implies(a, b));
  EXPECT_EQ(Parse("e a b", Syntax::kLbt), Formula::Equiv(a, b));
  EXPECT_EQ(Parse("U a b", Syntax::kLbt), Formula::Until(a, b));
  EXPECT_EQ(Parse("R a b", Syntax::kLbt), Formula::Release(a, b));
  EXPECT_EQ(Parse("V a b", Syntax::kLbt), Formula::Release(a, b));
  EXPECT_EQ(Parse("W a b", Syntax::kLbt), Formula::WeakUntil(a, b));
  EXPECT_EQ(Parse("X a", Syntax::kLbt), Formula::Next(a));
  EXPECT_EQ(Parse("F a", Syntax::kLbt), Formula::Finally(a));
  EXPECT_EQ(Parse("G a", Syntax::kLbt), Formula::Globally(a));
  EXPECT_EQ(Parse("t", Syntax::kLbt), Formula::True());
  EXPECT_EQ(Parse("f", Syntax::kLbt), Formula::False());
  EXPECT_EQ(Parse("\"X\"", Syntax::kLbt), A("X"));
  EXPECT_EQ(Parse("& & a b c", Syntax::kLbt), Formula::And({a, b, A("c")}));
  EXPECT_EQ(Parse("U ! a & b F c", Syntax::kLbt),
            Formula::Until(Formula::Not(a), Formula::And(b, Formula::Finally(A("c")))));
}

TEST(LbtParser, PrefixLetterApsMakeOperatorsPropositions) {
  ParseOptions o;
  o.syntax = Syntax::kLbt;
  o.prefix_letter_aps = {"X", "R"};
  EXPECT_EQ(*ParseFormula("G ! X", o), Formula::Globally(Formula::Not(A("X"))));
  EXPECT_EQ(*ParseFormula("F & R F X", o),
            Formula::Finally(Formula::And(A("R"), Formula::Finally(A("X")))));
  // U is still until.
  EXPECT_EQ(*ParseFormula("U R X", o), Formula::Until(A("R"), A("X")));
}

TEST(LbtParser, Errors) {
  EXPECT_EQ(Error("& a", Syntax::kLbt),
            "column 4: expected operand 2 of '&' at column 1, found end of input");
  EXPECT_EQ(Error("& a b c", Syntax::kLbt),
            "column 7: expected end of input after a complete formula, found name 'c'");
  EXPECT_EQ(Error("", Syntax::kLbt), "column 1: expected a formula, found end of input");
  EXPECT_EQ(Error("& a (b)", Syntax::kLbt),
            "column 5: expected an LBT operator or a name, found '('");
  ParseLimits small;
  small.max_depth = 3;
  EXPECT_THAT(Error("! ! ! ! a", Syntax::kLbt, small), HasSubstr("max_depth"));
  std::string deep;
  for (int i = 0; i < 200000; ++i) deep += "& ";
  EXPECT_THAT(Error(deep, Syntax::kLbt), HasSubstr("max_depth"));
}

TEST(AutoSyntax, TriesInfixThenPrefix) {
  const Formula a = A("a"), b = A("b");
  EXPECT_EQ(Parse("a & b", Syntax::kAuto), Formula::And(a, b));
  EXPECT_EQ(Parse("& a b", Syntax::kAuto), Formula::And(a, b));
  EXPECT_EQ(Parse("U a b", Syntax::kAuto), Formula::Until(a, b));
  EXPECT_EQ(Parse("i a b", Syntax::kAuto), Formula::Implies(a, b));
  // Valid in both: infix wins, so t is a proposition.
  EXPECT_EQ(Parse("t", Syntax::kAuto), A("t"));
  EXPECT_EQ(Parse("F a", Syntax::kAuto), Formula::Finally(a));
  // Error of the syntax the input looks like.
  EXPECT_THAT(Error("& a", Syntax::kAuto), HasSubstr("operand 2 of '&'"));
  EXPECT_THAT(Error("(a", Syntax::kAuto), HasSubstr("expected ')'"));
}

TEST(SyntaxName, Parses) {
  EXPECT_EQ(*ParseSyntaxName("auto"), Syntax::kAuto);
  EXPECT_EQ(*ParseSyntaxName("spot"), Syntax::kSpot);
  EXPECT_EQ(*ParseSyntaxName("lbt"), Syntax::kLbt);
  EXPECT_FALSE(ParseSyntaxName("ltl2ba").ok());
}

}  // namespace
}  // namespace ltlcg::ltl
