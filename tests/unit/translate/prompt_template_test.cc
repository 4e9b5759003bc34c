#include "core/translate/prompt_template.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ltlcg::translate {
namespace {

using ::testing::HasSubstr;

TEST(PromptTemplate, RendersPlaceholdersAndEscapedBraces) {
  auto t = PromptTemplate::Parse("t", "a {x} b {{literal}} {y}{x}", {"x", "y"});
  ASSERT_TRUE(t.ok()) << t.status();
  EXPECT_EQ(t->Render({{"x", "1"}, {"y", "22"}}), "a 1 b {literal} 221");
  EXPECT_EQ(t->Render({{"x", "1"}}), "a 1 b {literal} 1");  // a missing value renders empty
}

TEST(PromptTemplate, UnknownPlaceholderIsALoadError) {
  auto t =
      PromptTemplate::Parse("codegen.txt", "line\n{instruction} {intruction}", {"instruction"});
  ASSERT_FALSE(t.ok());
  EXPECT_THAT(t.status().message(), HasSubstr("codegen.txt line 2"));
  EXPECT_THAT(t.status().message(), HasSubstr("unknown placeholder {intruction}"));
}

TEST(PromptTemplate, MissingPlaceholderIsALoadError) {
  auto t = PromptTemplate::Parse("t", "{instruction}", {"instruction", "failure_reason"});
  ASSERT_FALSE(t.ok());
  EXPECT_THAT(t.status().message(), HasSubstr("{failure_reason} is missing"));
}

TEST(PromptTemplate, UnbalancedBracesAreErrors) {
  EXPECT_FALSE(PromptTemplate::Parse("t", "a } b", {}).ok());
  EXPECT_FALSE(PromptTemplate::Parse("t", "a { b", {}).ok());
  EXPECT_FALSE(PromptTemplate::Parse("t", "a {} b", {}).ok());
  EXPECT_FALSE(PromptTemplate::Parse("t", "a {x", {"x"}).ok());
}

}  // namespace
}  // namespace ltlcg::translate
