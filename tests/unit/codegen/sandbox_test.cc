// RunGeneratedCode on realistic LLM replies and on each supported Python feature.
#include "core/codegen/sandbox.h"

#include <thread>
#include <vector>

#include "codegen_test_util.h"
#include "gtest/gtest.h"

namespace ltlcg::codegen {
namespace {

using testing::FailureOf;
using testing::RunReply;
using testing::Spot;

ltl::Formula FormulaOf(std::string_view reply) {
  auto out = RunGeneratedCode(reply);
  EXPECT_TRUE(out.ok()) << out.status();
  return out.ok() ? out->formula : ltl::Formula::False();
}

// The paper's Code IV.4 style: explanation comments, per-line comments, docstring, fences.
TEST(Sandbox, PaperStyleReplyWithExplanationComments) {
  const std::string reply = R"(Here is the completed function.

```python
from ltl_operators import ap # ap(obj)
from ltl_operators import ltl_and, ltl_or, ltl_not, ltl_until, ltl_eventually, ltl_always, ltl_imply

def question():
    """
    Go to object_1, then object_2, and never visit object_3.
    """
    # explanation of the instruction:
    # object_1 is reached first and object_2 afterwards; object_2 must not be
    # reached before object_1. object_3 must be avoided at all times.
    # create atomic propositions for objects
    reach_obj_1 = ap("object_1") # reach(object_1)
    reach_obj_2 = ap("object_2") # reach(object_2)
    reach_obj_3 = ap("object_3") # reach(object_3)
    # describe the constraints in the instruction
    c1 = ltl_until(ltl_not(reach_obj_2), reach_obj_1) # not object_2 until object_1
    c2 = ltl_eventually(reach_obj_2) # ... then object_2
    c3 = ltl_always(ltl_not(reach_obj_3)) # never object_3
    c4 = ltl_and(c1, c2, c3)
    return c4
```

The formula requires object_1 before object_2 while avoiding object_3.)";
  auto out = RunGeneratedCode(reply);
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(out->formula, Spot("(!object_2 U object_1) & F object_2 & G !object_3"));
  EXPECT_EQ(out->code.rfind("from ltl_operators import ap # ap(obj)\n", 0), 0u);
  EXPECT_EQ(ltl::ToLbt(out->formula), "& U ! object_2 object_1 & F object_2 G ! object_3");
}

TEST(Sandbox, ReversedLoopBuildsNestedSequence) {
  const std::string reply = R"(```python
def question():
    """Visit object_1, object_2 and object_3 in this order."""
    objects = ["object_1", "object_2", "object_3"]
    formula = None
    for obj in reversed(objects):
        if formula is None:
            formula = ltl_eventually(ap(obj))
        else:
            formula = ltl_eventually(ltl_and(ap(obj), formula))
    return formula
```)";
  EXPECT_EQ(FormulaOf(reply), Spot("F(object_1 & F(object_2 & F object_3))"));
}

TEST(Sandbox, HelperFunctionsWithDefaultsAndRecursion) {
  const std::string reply = R"(
def sequence(props, strict=False):
    # F(p1 & F(p2 & ...)), optionally forbidding p_{i+1} before p_i
    if len(props) == 1:
        return ltl_eventually(props[0])
    rest = sequence(props[1:], strict)
    step = ltl_eventually(ltl_and(props[0], rest))
    if strict:
        return ltl_and(ltl_until(ltl_not(props[1]), props[0]), step)
    return step

def question():
    props = [ap(f"object_{i}") for i in range(1, 4)]
    return sequence(props, strict=True)
)";
  EXPECT_EQ(FormulaOf(reply), Spot("(!object_2 U object_1) & F(object_1 & (!object_3 U object_2) & "
                                   "F(object_2 & F object_3))"));
}

TEST(Sandbox, ComprehensionsAndStarArguments) {
  const std::string reply = R"(
def question():
    names = ["chair", "table", "tv"]
    visits = [ltl_eventually(ap(n)) for n in names if n != "table"]
    avoid = ltl_always(ltl_not(ap("table")))
    return ltl_and(*visits, avoid)
)";
  EXPECT_EQ(FormulaOf(reply), Spot("F chair & F tv & G !table"));
  EXPECT_EQ(FormulaOf("def question():\n"
                      "    return ltl_or([ap(x) for x in ['a', 'b', 'c']])\n"),
            Spot("a | b | c"));
  EXPECT_EQ(FormulaOf("def question():\n"
                      "    return ltl_and(ltl_eventually(ap(x)) for x in ('a', 'b'))\n"),
            Spot("F a & F b"));
  EXPECT_EQ(FormulaOf("def question():\n"
                      "    return ltl_or([ap('a')])\n"),
            Spot("a"));
  EXPECT_EQ(FormulaOf("def question():\n"
                      "    pairs = [(a, b) for a in ['x', 'y'] for b in ['p', 'q'] if a != 'y']\n"
                      "    return ltl_and([ltl_imply(ap(a), ap(b)) for a, b in pairs])\n"),
            Spot("(x -> p) & (x -> q)"));
}

TEST(Sandbox, AllLtlOperatorsAndKeywordArguments) {
  const std::string reply = R"(
def question():
    a, b = ap("a"), ap(action="reach", obj="b")
    return ltl_and(ltl_next(a), ltl_imply(a, b), ltl_equiv(b, a), ltl_or(a, b, ltl_not(a)),
                   ltl_until(a=a, b=b), ltl_always(ltl_eventually(b)))
)";
  EXPECT_EQ(FormulaOf(reply), Spot("X a & (a -> b) & (b <-> a) & (a | b | !a) & (a U b) & G F b"));
  EXPECT_EQ(FormulaOf("def question():\n    return ap('pick', 'object_2')\n"), Spot("object_2"));
  EXPECT_EQ(FormulaOf("def question():\n    return ap(obj='object_2')\n"), Spot("object_2"));
}

TEST(Sandbox, BoolsAreConstantFormulas) {
  EXPECT_EQ(FormulaOf("def question():\n    return ltl_and(True, ap('a'))\n"), Spot("a"));
  EXPECT_EQ(FormulaOf("def question():\n"
                      "    f = True\n"
                      "    for o in ['a', 'b']:\n"
                      "        f = ltl_and(f, ltl_eventually(ap(o)))\n"
                      "    return f\n"),
            Spot("F a & F b"));
  EXPECT_EQ(FormulaOf("def question():\n    return ltl_or(False, False)\n"), Spot("false"));
}

TEST(Sandbox, LoopsWithEnumerateZipRangeBreakContinue) {
  const std::string reply = R"(
def question():
    objs = ["o1", "o2", "o3", "o4", "o5"]
    parts = []
    for i, o in enumerate(objs):
        if i == 1:
            continue
        if i >= 3:
            break
        parts.append(ltl_eventually(ap(o)))
    for o, p in zip(objs[3:], ["x", "y", "z"]):
        parts += [ltl_imply(ap(o), ap(p))]
    for k in range(3, 0, -1):
        parts.extend([ap(f"r{k}")])
    return ltl_and(parts)
)";
  EXPECT_EQ(FormulaOf(reply), Spot("F o1 & F o3 & (o4 -> x) & (o5 -> y) & r3 & r2 & r1"));
}

TEST(Sandbox, IndexingSlicingAndSequences) {
  const std::string reply = R"(
def question():
    objs = ['a', 'b', 'c', 'd', 'e']
    picked = objs[-1] + objs[0]              # 'ea'
    evens = objs[::2]                        # a c e
    back = objs[3:0:-1]                      # d c b
    name = "xyz"[1:]                          # 'yz'
    t = (1, 2) + (3,)
    n = len(t) * 2 - t[-1] // 2 % 5 ** 1     # 6 - 1 = 5
    assert_ok = objs.index('c') == 2 and objs.count('a') == 1
    return ltl_and([ap(picked), ap(name), ap(f"n{n}")] + [ap(x) for x in evens + back] +
                   [ap("ok" if assert_ok else "bad")])
)";
  EXPECT_EQ(FormulaOf(reply), Spot("ea & yz & n5 & a & c & e & d & b & ok"));
}

TEST(Sandbox, ConditionalsAndBooleanOperators) {
  const std::string reply = R"(
def pick(kind):
    if kind == "avoid":
        return ltl_always(ltl_not(ap("x")))
    elif kind in ("reach", "visit"):
        return ltl_eventually(ap("x"))
    else:
        return ap("x") if not kind else ltl_next(ap("x"))

def question():
    a = pick("avoid")
    b = pick("visit")
    c = pick("")
    d = pick("other")
    e = None or b          # `or` returns an operand
    f = 0 and a            # short-circuit: 0
    g = 1 < 2 <= 2 != 3    # chained comparison
    return ltl_and(a, e, c, d, ap(f"f{f}"), ap(f"g{g!r}"))
)";
  EXPECT_EQ(FormulaOf(reply), Spot("G !x & F x & x & X x & f0 & gTrue"));
}

TEST(Sandbox, StringsEscapesFStringsAndMethods) {
  const std::string reply = R"(
def question():
    a = 'obj\x5f1'                       # obj_1
    b = "{}_{}".format("obj", 2)         # obj_2
    c = f"{'OBJ'.lower()}_{1 + 2}"        # obj_3
    d = """obj_4"""
    e = "_".join(["obj", "5"])
    f = "  OBJ_6 ".strip().lower().replace("obj", "o")
    g = r'raw\n'.replace("\\n", "") + "ok" if "bj" in a else "no"
    h = "obj" + \
        "_8"
    i = "a b  c".split()[2] + "".join("x|y".split("|"))
    return ltl_and([ap(x) for x in [a, b, c, d, e, f, g, h, i]]); pass
)";
  EXPECT_EQ(FormulaOf(reply),
            Spot("obj_1 & obj_2 & obj_3 & obj_4 & obj_5 & o_6 & rawok & obj_8 & cxy"));
}

TEST(Sandbox, NestedFunctionsSeeEnclosingScope) {
  const std::string reply = R"(
def question():
    target = ap("goal")
    def reach(x=None):
        return ltl_eventually(target if x is None else x)
    def both():
        return ltl_and(reach(), reach(ap("other")))
    return both()
)";
  EXPECT_EQ(FormulaOf(reply), Spot("F goal & F other"));
}

TEST(Sandbox, ImportsAliasesStarPrefixPrintAndMainGuard) {
  const std::string reply = R"(
from ltl_operators import ap, ltl_eventually as F, ltl_and as AND
from ltl_operators import *
from ltl_operators import (ltl_not,
                           ltl_always)
prefix = False

def question():
    print("building the formula", ap("a"))
    return AND(F(ap("a")), ltl_always(ltl_not(ap("b"))))

if __name__ == "__main__":
    print(question())
)";
  EXPECT_EQ(FormulaOf(reply), Spot("F a & G !b"));
}

TEST(Sandbox, AugmentedAssignmentAndItemAssignment) {
  const std::string reply = R"(
def question():
    count = 1
    count += 2
    count *= 3       # 9
    count -= 1       # 8
    count //= 3      # 2
    xs = [0, 0, 0]
    xs[1] = 5
    xs[-1] += 7
    names = ["p"] * 2
    names[0] += "q"
    return ltl_and(ap(f"c{count}"), ap(f"x{xs[1]}{xs[2]}"), ap(names[0]), ap("s" * 3))
)";
  EXPECT_EQ(FormulaOf(reply), Spot("c2 & x57 & pq & sss"));
}

TEST(Sandbox, TabsAndAnnotationsAndLaterDefinitionWins) {
  const std::string reply =
      "def question() -> str:\n"
      "\treturn ap('old')\n"
      "\n"
      "def question() -> str:\n"
      "\tx: list = [ap('new')]\n"
      "\tif True: return x[0]\n";
  EXPECT_EQ(FormulaOf(reply), Spot("new"));
}

TEST(Sandbox, ReturnsTheCodeThatRan) {
  auto out = RunGeneratedCode("Answer:\n```python\ndef question():\n    return ap('a')\n```\n");
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(out->code, "def question():\n    return ap('a')\n");
}

TEST(Sandbox, RunsAreIndependent) {
  // Nothing leaks from one run into the next (globals, definitions, lists).
  EXPECT_EQ(RunReply("shared = [ap('a')]\ndef question():\n    return shared[0]\n"), "a");
  EXPECT_EQ(RunReply("def question():\n    return shared[0]\n"),
            "ERROR: NameError: name 'shared' is not defined (line 2)");
}

TEST(Sandbox, DeepInlineNestingOfRealisticSize) {
  // Twelve objects in sequence written as one nested expression, as some models do.
  std::string expr = "ap('o12')";
  std::string expected = "o12";
  for (int i = 11; i >= 1; --i) {
    expr = "ltl_and(ap('o" + std::to_string(i) + "'), ltl_eventually(" + expr + "))";
    expected = "o" + std::to_string(i) + " & F(" + expected + ")";
  }
  EXPECT_EQ(FormulaOf("def question():\n    return ltl_eventually(" + expr + ")\n"),
            Spot("F(" + expected + ")"));
}

TEST(Sandbox, ConcurrentRunsAgree) {
  const std::string reply =
      "def question():\n"
      "    return ltl_and([ltl_eventually(ap(f'o{i}')) for i in range(20)])\n";
  const ltl::Formula expected = FormulaOf(reply);
  std::vector<std::thread> threads;
  std::vector<int> good(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 50; ++k) {
        auto out = RunGeneratedCode(reply);
        good[t] += out.ok() && out->formula == expected;
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(good, std::vector<int>(4, 50));
}

}  // namespace
}  // namespace ltlcg::codegen
