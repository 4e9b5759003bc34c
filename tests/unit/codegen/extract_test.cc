// ExtractCode: fences, prose, several blocks, no blocks, <think>, CRLF, indentation.
#include "core/codegen/extract.h"

#include "gtest/gtest.h"

namespace ltlcg::codegen {
namespace {

TEST(ExtractCode, PythonFenceWithProseAround) {
  const std::string reply =
      "Sure! Here is the code for the instruction:\n"
      "\n"
      "```python\n"
      "def question():\n"
      "    return ltl_eventually(ap(\"object_1\"))\n"
      "```\n"
      "\n"
      "This returns F object_1, which means the robot eventually reaches object_1.\n";
  auto code = ExtractCode(reply);
  ASSERT_TRUE(code.ok()) << code.status();
  EXPECT_EQ(*code, "def question():\n    return ltl_eventually(ap(\"object_1\"))\n");
}

TEST(ExtractCode, TildeFenceAndBareFence) {
  EXPECT_EQ(*ExtractCode("~~~\ndef question():\n    return x\n~~~\n"),
            "def question():\n    return x\n");
  EXPECT_EQ(*ExtractCode("```\ndef question():\n    return x\n```"),
            "def question():\n    return x\n");
  EXPECT_EQ(*ExtractCode("```Python3\ndef question():\n    return x\n```"),
            "def question():\n    return x\n");
}

TEST(ExtractCode, SeveralBlocksJoinInOrderAndSkipNonPython) {
  const std::string reply =
      "First a helper:\n"
      "```python\n"
      "def seq(a, b):\n"
      "    return ltl_eventually(ltl_and(a, ltl_eventually(b)))\n"
      "```\n"
      "The formula will be:\n"
      "```text\n"
      "F(a & F b)\n"
      "```\n"
      "And the main function:\n"
      "```py\n"
      "def question():\n"
      "    return seq(ap('a'), ap('b'))\n"
      "```\n";
  auto code = ExtractCode(reply);
  ASSERT_TRUE(code.ok()) << code.status();
  EXPECT_EQ(*code,
            "def seq(a, b):\n"
            "    return ltl_eventually(ltl_and(a, ltl_eventually(b)))\n"
            "\n"
            "def question():\n"
            "    return seq(ap('a'), ap('b'))\n");
}

TEST(ExtractCode, ImportBlockWithoutDefIsKept) {
  const std::string reply =
      "```python\nfrom ltl_operators import ap, ltl_and\n```\n"
      "```python\ndef question():\n    return ap('a')\n```\n";
  EXPECT_EQ(*ExtractCode(reply),
            "from ltl_operators import ap, ltl_and\n\ndef question():\n    return ap('a')\n");
}

TEST(ExtractCode, UnfencedCodeBetweenProse) {
  const std::string reply =
      "Here is my answer.\n"
      "from ltl_operators import ap, ltl_eventually\n"
      "prefix = True\n"
      "def question():\n"
      "    \"\"\"\n"
      "Go to the chair.\n"
      "    \"\"\"\n"
      "    # explanation: reach the chair at some point\n"
      "    chair = ap(\"object_1\")\n"
      "\n"
      "    return ltl_eventually(\n"
      "chair)\n"
      "This code returns the formula F object_1.\n"
      "Hope it helps!\n";
  auto code = ExtractCode(reply);
  ASSERT_TRUE(code.ok()) << code.status();
  EXPECT_EQ(*code,
            "from ltl_operators import ap, ltl_eventually\n"
            "prefix = True\n"
            "def question():\n"
            "    \"\"\"\n"
            "Go to the chair.\n"
            "    \"\"\"\n"
            "    # explanation: reach the chair at some point\n"
            "    chair = ap(\"object_1\")\n"
            "\n"
            "    return ltl_eventually(\n"
            "chair)\n");
}

TEST(ExtractCode, UnfencedKeepsTopLevelPythonLines) {
  const std::string reply =
      "def question():\n"
      "    return ap('a')\n"
      "\n"
      "result = question()\n"
      "print(result)\n"
      "Explanation: the robot reaches a.\n";
  EXPECT_EQ(*ExtractCode(reply),
            "def question():\n    return ap('a')\n\nresult = question()\nprint(result)\n");
}

TEST(ExtractCode, ThinkSectionsAndCrlfAndIndentedFence) {
  const std::string reply =
      "<think>Maybe ```python\r\ndef question(): return 1\r\n``` no.</think>\r\n"
      "1. The code:\r\n"
      "   ```python\r\n"
      "   def question():\r\n"
      "       return ap('b')\r\n"
      "   ```\r\n";
  EXPECT_EQ(*ExtractCode(reply), "def question():\n    return ap('b')\n");
}

TEST(ExtractCode, CommonIndentationIsRemoved) {
  EXPECT_EQ(*ExtractCode("```python\n    def question():\n        return x\n```\n"),
            "def question():\n    return x\n");
}

TEST(ExtractCode, UnclosedFenceRunsToTheEnd) {
  EXPECT_EQ(*ExtractCode("```python\ndef question():\n    return x"),
            "def question():\n    return x\n");
}

TEST(ExtractCode, NoCodeIsAnError) {
  for (const char* reply : {"", "I cannot help with that.", "```text\nF a\n```",
                            "The answer is F(object_1 & F object_2)."}) {
    auto code = ExtractCode(reply);
    ASSERT_FALSE(code.ok()) << reply;
    EXPECT_EQ(code.status().message(), "no function 'question' found in the reply");
  }
}

TEST(ExtractCode, ProseStartingWithFromIsNotAnImport) {
  const std::string reply =
      "From the instruction, the robot must reach a.\n"
      "def question():\n"
      "    return ap('a')\n";
  EXPECT_EQ(*ExtractCode(reply), "def question():\n    return ap('a')\n");
}

}  // namespace
}  // namespace ltlcg::codegen

namespace ltlcg::codegen {
namespace {

TEST(ExtractCode, UnfencedModuleConstantsAndFormulaLinesInProse) {
  const std::string reply =
      "OBJECTS = ['a', 'b']\n"
      "def question():\n"
      "    return ltl_and([ap(o) for o in OBJECTS])\n"
      "The result is:\n"
      "F(a & F(b))\n"
      "Note: x = 1 is not code.\n";
  EXPECT_EQ(
      *ExtractCode(reply),
      "OBJECTS = ['a', 'b']\ndef question():\n    return ltl_and([ap(o) for o in OBJECTS])\n");
}

}  // namespace
}  // namespace ltlcg::codegen
