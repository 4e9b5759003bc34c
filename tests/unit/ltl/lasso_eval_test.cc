#include "core/ltl/lasso_eval.h"

#include "absl/strings/str_split.h"
#include "core/ltl/parser.h"
#include "gtest/gtest.h"
#include "tests/unit/common/semantics_examples.h"

namespace ltlcg::ltl {
namespace {

Formula P(std::string_view text) {
  absl::StatusOr<Formula> f = ParseFormula(text, Syntax::kSpot);
  EXPECT_TRUE(f.ok()) << text << ": " << f.status();
  return f.ok() ? *f : Formula::False();
}

// "a,b;;c" -> {{a,b},{},{c}} (the CLI's word syntax).
std::vector<Letter> Word(std::string_view text) {
  std::vector<Letter> word;
  for (absl::string_view letter :
       absl::StrSplit(absl::string_view(text.data(), text.size()), ';')) {
    Letter l;
    for (absl::string_view ap : absl::StrSplit(letter, ',', absl::SkipEmpty()))
      l.emplace_back(ap.data(), ap.size());
    word.push_back(std::move(l));
  }
  return word;
}

// Every example of ../shared/docs/semantics.md.
TEST(StutteredWord, SemanticsDocumentExamples) {
  using Case = ltlcg::testing::SemanticsExample;
  const auto& cases = ltlcg::testing::kSemanticsExamples;
  for (const Case& c : cases) {
    EXPECT_EQ(EvaluateOnStutteredWord(P(c.formula), Word(c.word)), c.accept)
        << c.formula << " on " << c.word;
  }
}

TEST(Lasso, HandComputedCases) {
  const Letter a{"a"}, b{"b"}, ab{"a", "b"}, none{};
  // Loop a,{} repeats: a infinitely often, but not eventually always.
  EXPECT_TRUE(EvaluateOnLasso(P("G F a"), {}, {a, none}));
  EXPECT_FALSE(EvaluateOnLasso(P("F G a"), {}, {a, none}));
  EXPECT_TRUE(EvaluateOnLasso(P("F G a"), {none, none}, {a}));
  EXPECT_FALSE(EvaluateOnLasso(P("G a"), {a, a, none}, {a}));
  EXPECT_TRUE(EvaluateOnLasso(P("G a"), {a, a}, {a, ab}));
  // X wraps from the last loop letter to the first loop letter, not to position 0.
  // Positions: 0 = b (prefix), 1 = b, 2 = a (loop), then 1 again.
  EXPECT_TRUE(EvaluateOnLasso(P("X X a"), {b}, {b, a}));
  EXPECT_FALSE(EvaluateOnLasso(P("X X X a"), {b}, {b, a}));
  EXPECT_TRUE(EvaluateOnLasso(P("X X X b"), {b}, {b, a}));
  // U needs its right side eventually; W does not.
  EXPECT_FALSE(EvaluateOnLasso(P("a U b"), {}, {a}));
  EXPECT_TRUE(EvaluateOnLasso(P("a W b"), {}, {a}));
  EXPECT_TRUE(EvaluateOnLasso(P("a U b"), {a, a}, {a, b}));
  EXPECT_FALSE(EvaluateOnLasso(P("a U b"), {a, none}, {b}));
  // In the loop, the witness for U may lie "behind" the current position.
  EXPECT_TRUE(EvaluateOnLasso(P("X(a U b)"), {}, {b, a, a}));
  EXPECT_FALSE(EvaluateOnLasso(P("X(a U b)"), {}, {b, a, none}));
  // R: b holds up to and including the first a, or forever.
  EXPECT_TRUE(EvaluateOnLasso(P("a R b"), {}, {b}));
  EXPECT_TRUE(EvaluateOnLasso(P("a R b"), {b, ab}, {none}));
  EXPECT_FALSE(EvaluateOnLasso(P("a R b"), {b, a}, {b}));
  // Propositional operators, constants.
  EXPECT_TRUE(EvaluateOnLasso(P("a -> b"), {}, {b}));
  EXPECT_FALSE(EvaluateOnLasso(P("a -> b"), {}, {a}));
  EXPECT_TRUE(EvaluateOnLasso(P("a <-> b"), {}, {none}));
  EXPECT_FALSE(EvaluateOnLasso(P("a <-> b"), {}, {a}));
  EXPECT_TRUE(EvaluateOnLasso(Formula::True(), {}, {none}));
  EXPECT_FALSE(EvaluateOnLasso(Formula::False(), {}, {a}));
  // An empty loop means nothing holds forever.
  EXPECT_TRUE(EvaluateOnLasso(P("a & X G !a"), {a}, {}));
}

TEST(StutteredWord, EmptyWordIsTheEmptyLetterForever) {
  EXPECT_TRUE(EvaluateOnStutteredWord(P("G !a"), {}));
  EXPECT_FALSE(EvaluateOnStutteredWord(P("F a"), {}));
}

}  // namespace
}  // namespace ltlcg::ltl
