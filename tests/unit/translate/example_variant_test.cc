#include "core/translate/example_variant.h"

#include "gtest/gtest.h"

namespace ltlcg::translate {
namespace {

constexpr char kCode[] =
    "def example_1():\n"
    "    \"\"\"\n"
    "    Go to object_1 # not a comment.\n"
    "    \"\"\"\n"
    "    # explanation of the instruction:\n"
    "    # object_1 is reached.\n"
    "    a = ap(\"object_1\")  # at(object_1)\n"
    "    # a standalone line comment\n"
    "    s = \"#hash\"  # keeps the string\n"
    "    return ltl_eventually(a)\n";

TEST(ApplyVariant, FullIsUnchanged) { EXPECT_EQ(ApplyVariant(kCode, PromptVariant::kFull), kCode); }

TEST(ApplyVariant, NoExplanationDropsOnlyTheExplanationBlock) {
  EXPECT_EQ(ApplyVariant(kCode, PromptVariant::kNoExplanation),
            "def example_1():\n"
            "    \"\"\"\n"
            "    Go to object_1 # not a comment.\n"
            "    \"\"\"\n"
            "    a = ap(\"object_1\")  # at(object_1)\n"
            "    # a standalone line comment\n"
            "    s = \"#hash\"  # keeps the string\n"
            "    return ltl_eventually(a)\n");
}

TEST(ApplyVariant, NoCommentDropsLineCommentsButKeepsTheExplanation) {
  EXPECT_EQ(ApplyVariant(kCode, PromptVariant::kNoComment),
            "def example_1():\n"
            "    \"\"\"\n"
            "    Go to object_1 # not a comment.\n"
            "    \"\"\"\n"
            "    # explanation of the instruction:\n"
            "    # object_1 is reached.\n"
            "    a = ap(\"object_1\")\n"
            "    s = \"#hash\"\n"
            "    return ltl_eventually(a)\n");
}

}  // namespace
}  // namespace ltlcg::translate
