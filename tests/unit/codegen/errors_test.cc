// Every error class of the sandbox, with its exact message and line: these strings are the
// failure_reason the translation loop sends back to the LLM.
#include "absl/status/status.h"
#include "codegen_test_util.h"
#include "gtest/gtest.h"

namespace ltlcg::codegen {
namespace {

using testing::FailureOf;

TEST(SandboxErrors, UndefinedOperatorNamesTheLineAndHowToWriteIt) {
  const std::string reply = R"(```python
from ltl_operators import ap, ltl_until
def question():
    """Stay at object_1 until object_2 is reached."""
    # explanation: release written directly
    a = ap("object_1")
    b = ap("object_2")
    c = ltl_release(a, b)
    return c
```)";
  EXPECT_EQ(FailureOf(reply),
            "NameError: name 'ltl_release' is not defined (line 7); there is no release "
            "operator; write 'a R b' as ltl_not(ltl_until(ltl_not(a), ltl_not(b)))");
}

TEST(SandboxErrors, TyposGetDidYouMean) {
  EXPECT_EQ(FailureOf("def question():\n    return ltl_untill(ap('a'), ap('b'))\n"),
            "NameError: name 'ltl_untill' is not defined (line 2); did you mean ltl_until?");
  EXPECT_EQ(FailureOf("def question():\n    return ltl_finally(ap('a'))\n"),
            "NameError: name 'ltl_finally' is not defined (line 2); did you mean ltl_eventually?");
  EXPECT_EQ(FailureOf("def question():\n    return ltl_globally(ap('a'))\n"),
            "NameError: name 'ltl_globally' is not defined (line 2); did you mean ltl_always?");
  EXPECT_EQ(FailureOf("def question():\n    obj_1 = ap('a')\n    return ltl_eventually(obj1)\n"),
            "NameError: name 'obj1' is not defined (line 3); did you mean obj_1?");
  EXPECT_EQ(FailureOf("def question():\n    return ltl_weird(ap('a'))\n"),
            "NameError: name 'ltl_weird' is not defined (line 2); the available functions are "
            "ap, ltl_and, ltl_or, ltl_not, ltl_next, ltl_until, ltl_eventually, ltl_always, "
            "ltl_imply, ltl_equiv");
  EXPECT_EQ(FailureOf("def question():\n    return zzz\n"),
            "NameError: name 'zzz' is not defined (line 2)");
}

TEST(SandboxErrors, WrongArgumentCounts) {
  const std::string reply =
      "def question():\n"
      "    # explanation\n"
      "    a = ap('object_1')\n"
      "    b = ap('object_2')\n"
      "    c = ap('object_3')\n"
      "\n"
      "    # until with three operands\n"
      "    f = ltl_eventually(c)\n"
      "    return ltl_until(a, b, f)\n";
  EXPECT_EQ(FailureOf(reply), "TypeError: ltl_until() takes 2 arguments but 3 were given (line 9)");
  EXPECT_EQ(FailureOf("def question():\n    return ltl_not(ap('a'), ap('b'))\n"),
            "TypeError: ltl_not() takes 1 argument but 2 were given (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    return ltl_and(ap('a'))\n"),
            "TypeError: ltl_and() takes at least 2 arguments (or one list of formulas) but 1 "
            "was given (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    return ap('x', 'y', 'z')\n"),
            "TypeError: ap() takes 1 or 2 arguments but 3 were given (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    return ltl_until(ap('a'), c=ap('b'))\n"),
            "TypeError: ltl_until() got an unexpected keyword argument 'c' (line 2)");
  EXPECT_EQ(FailureOf("def seq(a, b):\n    return ltl_and(a, b)\n"
                      "def question():\n    return seq(ap('a'))\n"),
            "TypeError: seq() missing 1 required argument: 'b' (line 4)");
  EXPECT_EQ(FailureOf("def seq(a, b):\n    return ltl_and(a, b)\n"
                      "def question():\n    return seq(ap('a'), ap('b'), ap('c'))\n"),
            "TypeError: seq() takes 2 arguments but 3 were given (line 4)");
  EXPECT_EQ(FailureOf("def question(x):\n    return x\n"),
            "TypeError: question() missing 1 required argument: 'x' (line 1)");
}

TEST(SandboxErrors, WrongArgumentTypesExplainTheFix) {
  EXPECT_EQ(FailureOf("def question():\n    return ltl_eventually('object_1')\n"),
            "TypeError: ltl_eventually() argument 1 must be an LTL formula, not str 'object_1' "
            "(line 2); use ap('object_1') to make a proposition");
  EXPECT_EQ(FailureOf("def question():\n    return ltl_and(ap('a'), 'F b')\n"),
            "TypeError: ltl_and() argument 2 must be an LTL formula, not str 'F b' (line 2); "
            "build formulas with ap() and the ltl_* functions instead of writing LTL text");
  EXPECT_EQ(FailureOf("def helper():\n    x = ap('a')\n"
                      "def question():\n    return ltl_not(helper())\n"),
            "TypeError: ltl_not() argument 1 must be an LTL formula, not NoneType (line 4); "
            "did a helper function forget to return its formula?");
  EXPECT_EQ(FailureOf("def question():\n    return ltl_always([ap('a')])\n"),
            "TypeError: ltl_always() argument 1 must be an LTL formula, not list (line 2); "
            "combine the elements with ltl_and(...) or ltl_or(...) first");
  EXPECT_EQ(FailureOf("def question():\n    return ap('the chair')\n"),
            "ValueError: ap() expects one object name such as 'object_1', got 'the chair' "
            "(line 2); make one proposition per object and combine them with the ltl_* "
            "functions");
  EXPECT_EQ(FailureOf("def question():\n    return ap(3)\n"),
            "TypeError: ap() argument 'obj' must be str, not int (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    return ltl_or([])\n"),
            "ValueError: ltl_or() got an empty list (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    return ap('a') + ap('b')\n"),
            "TypeError: unsupported operand type(s) for +: 'LTL formula' and 'LTL formula' "
            "(line 2); combine formulas with ltl_and(a, b), ltl_or(a, b), ltl_not(a) and the "
            "other ltl_* functions");
  EXPECT_EQ(FailureOf("def question():\n    return ~ap('a')\n"),
            "TypeError: bad operand type for unary ~: 'LTL formula' (line 2); negate a formula "
            "with ltl_not(f)");
  EXPECT_EQ(FailureOf("def question():\n    return ap('a').negate()\n"),
            "AttributeError: 'LTL formula' object has no attribute 'negate' (line 2); formulas "
            "have no attributes; combine them with the ltl_* functions");
}

TEST(SandboxErrors, WrongReturnValues) {
  EXPECT_EQ(FailureOf("def question():\n    return [ap('a'), ap('b')]\n"),
            "question() returned a list, expected an LTL formula; combine the elements with "
            "ltl_and(...) or ltl_or(...)");
  EXPECT_EQ(FailureOf("def question():\n    f = ap('a')\n"),
            "question() returned None, expected an LTL formula; end question() with 'return "
            "<formula>'");
  EXPECT_EQ(FailureOf("def question():\n    return 'F object_1'\n"),
            "question() returned a str, expected an LTL formula; build the formula with ap() and "
            "the ltl_* functions instead of returning text");
  EXPECT_EQ(FailureOf("def question():\n    return True\n"),
            "question() returned a bool, expected an LTL formula; return a formula built with "
            "ap() and the ltl_* functions");
}

TEST(SandboxErrors, MissingQuestion) {
  EXPECT_EQ(FailureOf("```python\ndef helper():\n    return ap('a')\n```"),
            "no function 'question' found in the reply");
  EXPECT_EQ(FailureOf("The formula is F a."), "no function 'question' found in the reply");
  EXPECT_EQ(FailureOf("def helper():\n    return 1\nquestion = helper()\n"),
            "no function 'question' found in the reply");
}

TEST(SandboxErrors, SyntaxErrorsWithLines) {
  EXPECT_EQ(FailureOf("def question():\n    a = ap('a')\n    b = ap('b')\n    if a == b\n"
                      "        return a\n    return b\n"),
            "SyntaxError: expected ':' (line 4); found the end of the line");
  EXPECT_EQ(FailureOf("def question():\n    return ltl_and(ap('a'), ap('b')\n"),
            "SyntaxError: '(' was never closed (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    return ap('a)\n"),
            "SyntaxError: unterminated string literal (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    \"\"\"docstring\n    return ap('a')\n"),
            "SyntaxError: unterminated triple-quoted string literal (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    return ap('a'))\n"),
            "SyntaxError: unmatched ')' (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    x = = 1\n"),
            "SyntaxError: invalid syntax: unexpected '=' (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    ap('a') = x\n"),
            "SyntaxError: cannot assign to function call (line 2); maybe you meant '==' instead "
            "of '='");
  EXPECT_EQ(FailureOf("def question():\n    return f'{x'\n"),
            "SyntaxError: f-string: expecting '}' (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    return 1.5\n"),
            "SyntaxError: float literals are not supported (LTL formulas need only integers) "
            "(line 2)");
}

TEST(SandboxErrors, IndentationErrors) {
  EXPECT_EQ(FailureOf("def question():\nreturn ap('a')\n"),
            "IndentationError: expected an indented block after function definition on line 1 "
            "(line 2)");
  EXPECT_EQ(FailureOf("def question():\n    a = ap('a')\n        return a\n"),
            "IndentationError: unexpected indent (line 3)");
  EXPECT_EQ(FailureOf("def question():\n    if True:\n        a = ap('a')\n      return a\n"),
            "IndentationError: unindent does not match any outer indentation level (line 4)");
}

TEST(SandboxErrors, UnsupportedConstructsSaySo) {
  EXPECT_EQ(FailureOf("def question():\n    i = 0\n    while i < 3:\n        i += 1\n"
                      "    return ap('a')\n"),
            "SyntaxError: 'while' loops are not supported (line 3); use a for loop over a list "
            "or range()");
  EXPECT_EQ(FailureOf("def question():\n    f = lambda x: x\n    return f(ap('a'))\n"),
            "SyntaxError: lambda is not supported (line 2); define a helper function with def");
  EXPECT_EQ(FailureOf("def question():\n    d = {'a': 1}\n"),
            "SyntaxError: dict and set literals are not supported (line 2); use lists, or "
            "separate variables");
  EXPECT_EQ(FailureOf("```python\nclass Task:\n    pass\ndef question():\n    pass\n```"),
            "SyntaxError: 'class' is not supported in this sandbox (line 1); define plain "
            "functions instead");
  EXPECT_EQ(FailureOf("def question():\n    try:\n        pass\n"),
            "SyntaxError: 'try' is not supported in this sandbox (line 2); the code must not "
            "need exceptions");
  EXPECT_EQ(FailureOf("def question(*args):\n    pass\n"),
            "SyntaxError: *args and **kwargs are not supported (line 1)");
}

TEST(SandboxErrors, ImportsAreChecked) {
  EXPECT_EQ(FailureOf("from ltl_operators import ap, ltl_release\n"
                      "def question():\n    return ap('a')\n"),
            "ImportError: cannot import name 'ltl_release' from 'ltl_operators' (line 1); there "
            "is no release operator; write 'a R b' as ltl_not(ltl_until(ltl_not(a), ltl_not(b)))");
  EXPECT_EQ(FailureOf("from ltl_operators import ap, ltl_untl\n"
                      "def question():\n    return ap('a')\n"),
            "ImportError: cannot import name 'ltl_untl' from 'ltl_operators' (line 1); did you "
            "mean ltl_until?");
  EXPECT_EQ(FailureOf("import os\ndef question():\n    return ap('a')\n"),
            "ImportError: import of 'os' is not allowed in the sandbox (line 1); only 'from "
            "ltl_operators import ...' is available");
  EXPECT_EQ(FailureOf("from typing import List\ndef question():\n    return ap('a')\n"),
            "ImportError: import from 'typing' is not allowed in the sandbox (line 1); only "
            "'from ltl_operators import ...' is available");
}

TEST(SandboxErrors, RuntimeErrorsInsideHelpersReportTheHelpersLine) {
  const std::string reply =
      "def nth(objs, i):\n"
      "    return ap(objs[i])\n"
      "\n"
      "def question():\n"
      "    return nth(['a', 'b'], 5)\n";
  EXPECT_EQ(FailureOf(reply), "IndexError: list index out of range (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    a, b = [ap('x')]\n"),
            "ValueError: not enough values to unpack (expected 2, got 1) (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    return ap('a')[0]\n"),
            "TypeError: 'LTL formula' object is not subscriptable (line 2); formulas are built "
            "with the ltl_* functions and cannot be taken apart");
  EXPECT_EQ(FailureOf("def question():\n    x = 1 // 0\n"),
            "ZeroDivisionError: integer division or modulo by zero (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    for x in ap('a'):\n        pass\n"),
            "TypeError: 'LTL formula' object is not iterable (line 2); only lists, tuples, "
            "strings and range() are iterable");
}

TEST(SandboxErrors, CodesTellWrongCodeFromBrokenLimits) {
  auto wrong = RunGeneratedCode("def question():\n    return nope\n");
  EXPECT_EQ(wrong.status().code(), absl::StatusCode::kInvalidArgument);
  auto runaway = RunGeneratedCode("def question():\n    for i in range(10**9):\n        pass\n");
  EXPECT_EQ(runaway.status().code(), absl::StatusCode::kResourceExhausted);
}

}  // namespace
}  // namespace ltlcg::codegen
