// The worked examples of ../shared/docs/semantics.md, verbatim: every implementation of the
// planning semantics (the lasso evaluator, the planning automaton) must reproduce them.
#pragma once

namespace ltlcg::testing {

struct SemanticsExample {
  const char* formula;
  const char* word;  // letters separated by ';', propositions by ','
  bool accept;
};

inline constexpr SemanticsExample kSemanticsExamples[] = {
    {"F a", "b;a", true},
    {"F a", "b;b", false},
    {"!b U a", "b;a", false},
    {"!b U a", ";a", true},
    {"F a & G !b", ";a", true},
    {"F a & G !b", ";a;b", false},
    {"F(a & F b)", "b;a", false},
    {"F(a & F b)", "a,b", true},
    {"F(a & F b)", "a;;b", true},
    {"G F a", "b;a", true},
    {"F G a", "a;b", false},
    {"X a", "a", true},
    {"X a", "b;a", true},
    {"X X a", "b;a", true},
    {"a U b", "a;a", false},
    {"G(a -> F b)", "a;b;a", false},
    {"F(a & X b)", "a;b", true},
    {"F(a & X b)", "a", false},
    {"(F a | F b) & G !c", "c;a", false},
    {"b R a", "a;a", true},
};

}  // namespace ltlcg::testing
