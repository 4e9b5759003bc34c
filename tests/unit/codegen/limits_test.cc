// Hostile and runaway code: every limit ends in an error (never a crash, hang or stack
// overflow), and nothing in the sandbox reaches the file system or the host.
#include <random>

#include "absl/status/status.h"
#include "absl/strings/match.h"
#include "codegen_test_util.h"
#include "core/codegen/extract.h"
#include "gtest/gtest.h"

namespace ltlcg::codegen {
namespace {

using testing::FailureOf;
using testing::RunReply;

std::string Repeat(std::string_view s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

TEST(SandboxLimits, DeepRecursionIsARecursionError) {
  EXPECT_EQ(FailureOf("def f(n):\n    return f(n + 1)\ndef question():\n    return f(0)\n"),
            "RecursionError: maximum recursion depth exceeded in f() (line 2)");
  // Mutual recursion through builtins and comprehensions also ends.
  std::string msg = FailureOf(
      "def f(n):\n    return ltl_and([f(n + 1) for _ in range(1)] + [ap('a')])\n"
      "def question():\n    return f(0)\n");
  EXPECT_TRUE(absl::StartsWith(msg, "RecursionError: maximum recursion depth exceeded")) << msg;
}

TEST(SandboxLimits, EndlessLoopsRunOutOfSteps) {
  EXPECT_EQ(FailureOf("def question():\n    for i in range(10**9):\n        pass\n"),
            "TimeoutError: the code ran for more than 200000 steps; loops must be small and "
            "finite (line 3)");
  // Appending to the list being iterated: Python would loop forever; the copy semantics and
  // the list limit stop it here.
  std::string msg =
      FailureOf("def question():\n    xs = [1]\n    for _ in range(100):\n        xs = xs + xs\n");
  EXPECT_TRUE(absl::StartsWith(msg, "MemoryError: list longer than 100000 elements (line 4)"))
      << msg;
  SandboxLimits small;
  small.max_steps = 50;
  EXPECT_TRUE(absl::StartsWith(
      FailureOf("def question():\n    for i in range(100):\n        x = i\n", small),
      "TimeoutError: the code ran for more than 50 steps"));
}

TEST(SandboxLimits, HugeStringsAndListsAreMemoryErrors) {
  EXPECT_EQ(FailureOf("def question():\n    s = 'x' * 10**9\n"),
            "MemoryError: string longer than 100000 characters (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    s = [0] * 10**9\n"),
            "MemoryError: list longer than 100000 elements (line 2)");
  EXPECT_EQ(
      FailureOf("def question():\n    s = 'ab'\n    for _ in range(40):\n        s = s + s\n"),
      "MemoryError: string longer than 100000 characters (line 4)");
  EXPECT_EQ(FailureOf("def question():\n    return list(range(10**9))\n"),
            "MemoryError: list longer than 100000 elements (line 2)");
  EXPECT_EQ(FailureOf("def question():\n    x = 2 ** 64\n"),
            "OverflowError: integer result too large (line 2)");
}

TEST(SandboxLimits, ExponentialFormulaIsTooLarge) {
  // Hash-consing keeps the DAG linear, but the tree (what printers and automata see) doubles.
  const std::string reply =
      "def question():\n"
      "    f = ap('a')\n"
      "    for i in range(64):\n"
      "        f = ltl_or(ltl_next(f), ltl_and(f, ap(f'p{i}')))\n"
      "    return f\n";
  EXPECT_EQ(FailureOf(reply),
            "MemoryError: LTL formula too large (more than 10000 nodes) (line 4)");
  EXPECT_EQ(FailureOf("def question():\n    f = ap('a')\n    for i in range(500):\n"
                      "        f = ltl_next(f)\n    return f\n"),
            "MemoryError: LTL formula nested too deeply (more than 200 levels) (line 4)");
}

TEST(SandboxLimits, DeepSourceNestingIsRejectedByTheParser) {
  const std::string parens =
      "def question():\n    return " + Repeat("(", 5000) + "1" + Repeat(")", 5000) + "\n";
  EXPECT_EQ(FailureOf(parens), "RecursionError: too many nested parentheses (line 2)");
  const std::string nots = "def question():\n    return " + Repeat("not ", 5000) + "1\n";
  EXPECT_EQ(FailureOf(nots), "RecursionError: expression too deeply nested (line 2)");
  const std::string minus = "def question():\n    return " + Repeat("-", 5000) + "1\n";
  EXPECT_EQ(FailureOf(minus), "RecursionError: expression too deeply nested (line 2)");
  const std::string chain = "def question():\n    return 1" + Repeat(" + 1", 5000) + "\n";
  EXPECT_EQ(FailureOf(chain), "RecursionError: expression too deeply nested (line 2)");
  const std::string calls = "def question():\n    return ap" + Repeat("()", 5000) + "\n";
  EXPECT_EQ(FailureOf(calls), "RecursionError: expression too deeply nested (line 2)");
  std::string blocks = "def question():\n";
  for (int i = 1; i < 200; ++i) blocks += std::string(i, ' ') + "if True:\n";
  blocks += std::string(200, ' ') + "pass\n";
  EXPECT_TRUE(absl::StartsWith(FailureOf(blocks), "RecursionError: too many nested blocks"));
}

TEST(SandboxLimits, ReplyAndCodeSizes) {
  SandboxLimits limits;
  limits.max_reply_bytes = 100;
  EXPECT_EQ(FailureOf(std::string(200, ' '), limits),
            "MemoryError: the reply is longer than 100 bytes");
  auto status = RunGeneratedCode(std::string(200, ' '), limits).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kResourceExhausted);
}

TEST(SandboxLimits, CyclicListsDoNotHangOrCrash) {
  EXPECT_EQ(RunReply("def question():\n    a = []\n    a.append(a)\n"
                     "    return ap('same' if a == a else 'no')\n"),
            "same");
  EXPECT_EQ(RunReply("def question():\n    a = []\n    a.append(a)\n"
                     "    return ap(str(len(str(a))))\n"),
            "\"47\"");  // 21 levels of [ then [...]
  EXPECT_TRUE(absl::StartsWith(
      FailureOf("def question():\n    a = []\n    a.append(a)\n    b = []\n    b.append(b)\n"
                "    return a == b\n"),
      "RecursionError: maximum recursion depth exceeded in comparison"));
}

// The sandbox has no names for the host: no open, no eval, no __import__, no object graph.
TEST(SandboxLimits, NoWayToReachTheFileSystemOrTheHost) {
  for (const char* name :
       {"open", "exec",         "eval",       "compile",  "__import__", "globals", "locals",
        "vars", "getattr",      "setattr",    "input",    "breakpoint", "exit",    "quit",
        "help", "dir",          "type",       "object",   "os",         "sys",     "subprocess",
        "file", "__builtins__", "__loader__", "__spec__", "memoryview"}) {
    const std::string code = std::string("def question():\n    x = ") + name + "\n";
    std::string msg = FailureOf(code);
    EXPECT_TRUE(absl::StartsWith(msg, std::string("NameError: name '") + name + "'")) << msg;
  }
  for (const char* expr : {"ap.__globals__", "''.__class__", "[].__class__", "ap('a').__dict__",
                           "question.__code__", "(1).__class__", "len.__self__"}) {
    std::string msg = FailureOf(std::string("def question():\n    x = ") + expr + "\n");
    EXPECT_TRUE(absl::StartsWith(msg, "AttributeError: ")) << expr << ": " << msg;
  }
  for (const char* imp :
       {"import os", "import sys", "from os import system", "from subprocess import run",
        "import ltl_operators", "from builtins import open", "from . import x"}) {
    std::string msg = FailureOf(std::string(imp) + "\ndef question():\n    return ap('a')\n");
    EXPECT_TRUE(absl::StartsWith(msg, "ImportError: ") || absl::StartsWith(msg, "SyntaxError: "))
        << imp << ": " << msg;
  }
  // Attribute assignment is syntax the sandbox does not have at all.
  EXPECT_EQ(FailureOf("def question():\n    ap.x = 1\n"),
            "SyntaxError: assignment to attributes is not supported (line 2)");
}

// Mutated realistic replies (fixed seed): whatever the bytes, the sandbox answers with a
// formula or an error and stays within its budgets.
TEST(SandboxLimits, RandomMutationsNeverCrash) {
  const std::string base = R"(```python
from ltl_operators import ap, ltl_and, ltl_eventually, ltl_not, ltl_until
def seq(objs):
    f = None
    for o in reversed(objs):
        f = ltl_eventually(ap(o) if f is None else ltl_and(ap(o), f))
    return f

def question():
    """Visit a, b, c in order; avoid d."""
    objs = [f"object_{i}" for i in range(1, 4)]
    return ltl_and(seq(objs), ltl_until(ltl_not(ap('object_2')), ap('object_1')))
```)";
  ASSERT_FALSE(absl::StartsWith(RunReply(base), "ERROR")) << RunReply(base);
  std::mt19937_64 rng(20261213);
  const std::string alphabet = "()[]{}:,.=+-*/'\"\\\n\t #fabcdefrxyz_0123456789";
  int ok = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string reply = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      std::size_t pos = rng() % reply.size();
      switch (rng() % 3) {
        case 0:
          reply[pos] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          reply.insert(pos, 1, alphabet[rng() % alphabet.size()]);
          break;
        default:
          reply.erase(pos, 1 + rng() % 8);
          break;
      }
    }
    auto out = RunGeneratedCode(reply);
    if (out.ok()) {
      ++ok;
      EXPECT_LE(out->formula.tree_size(), SandboxLimits{}.max_formula_size);
    } else {
      EXPECT_FALSE(out.status().message().empty());
    }
  }
  // Many single-byte edits land in comments, prose or strings and still run.
  EXPECT_GT(ok, 100);
}

}  // namespace
}  // namespace ltlcg::codegen

namespace ltlcg::codegen {
namespace {

TEST(SandboxLimits, DegenerateSizesStayCheap) {
  using testing::FailureOf;
  using testing::RunReply;
  // Repeating an empty sequence a huge number of times is instant (and empty).
  EXPECT_EQ(RunReply("def question():\n    return ap('a' + '' * 10**18 + str(len([] * 10**18)))\n"),
            "a0");
  // A slice of a huge range fails on its size before allocating anything.
  EXPECT_EQ(FailureOf("def question():\n    x = range(2**40)[::1]\n"),
            "MemoryError: list longer than 100000 elements (line 2)");
  std::string comp = "def question():\n    return [1";
  for (int i = 0; i < 5000; ++i) comp += " for a in [1]";
  comp += "]\n";
  EXPECT_EQ(FailureOf(comp),
            "RecursionError: too many 'for' clauses in one comprehension (line 2)");
}

}  // namespace
}  // namespace ltlcg::codegen
