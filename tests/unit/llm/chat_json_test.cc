#include "core/llm/chat_json.h"

#include <gtest/gtest.h>

#include "nlohmann/json.hpp"

namespace ltlcg::llm {
namespace {

using Json = nlohmann::json;

TEST(EncodeChatRequest, CarriesModelMessagesAndSampling) {
  ChatRequest r{.messages = {{"system", "be brief"}, {"user", "say \"hi\"\n\t\xC3\xA9"}},
                .temperature = 0.7,
                .max_tokens = 64};
  const Json j = Json::parse(EncodeChatRequest("gpt-x", r));
  EXPECT_EQ(j["model"], "gpt-x");
  EXPECT_DOUBLE_EQ(j["temperature"].get<double>(), 0.7);
  EXPECT_EQ(j["max_tokens"], 64);
  ASSERT_EQ(j["messages"].size(), 2u);
  EXPECT_EQ(j["messages"][0]["role"], "system");
  EXPECT_EQ(j["messages"][1]["content"], "say \"hi\"\n\t\xC3\xA9");
}

TEST(EncodeChatRequest, InvalidUtf8DoesNotThrow) {
  ChatRequest r{.messages = {{"user", std::string("bad \xFF\xFE byte")}}};
  const std::string body = EncodeChatRequest("m", r);
  EXPECT_FALSE(Json::parse(body, nullptr, false).is_discarded());
}

TEST(DecodeChatCompletion, ReadsContentFinishReasonAndUsage) {
  auto d = DecodeChatCompletion(R"({"id":"x","choices":[{"index":0,"message":{"role":
      "assistant","content":"F chair"},"finish_reason":"stop"}],"usage":{"prompt_tokens":12,
      "completion_tokens":3,"total_tokens":15}})");
  ASSERT_TRUE(d.ok()) << d.status();
  EXPECT_EQ(d->text, "F chair");
  EXPECT_EQ(d->finish_reason, "stop");
  EXPECT_EQ(d->prompt_tokens, 12);
  EXPECT_EQ(d->completion_tokens, 3);
}

TEST(DecodeChatCompletion, UsageIsOptionalAndSanitised) {
  auto d = DecodeChatCompletion(R"({"choices":[{"message":{"content":""}}]})");
  ASSERT_TRUE(d.ok()) << d.status();
  EXPECT_EQ(d->text, "");
  EXPECT_EQ(d->prompt_tokens, 0);
  auto neg = DecodeChatCompletion(
      R"({"choices":[{"message":{"content":"a"}}],"usage":{"prompt_tokens":-5,
          "completion_tokens":"7"}})");
  ASSERT_TRUE(neg.ok());
  EXPECT_EQ(neg->prompt_tokens, 0);
  EXPECT_EQ(neg->completion_tokens, 0);
}

TEST(DecodeChatCompletion, RejectsBodiesThatAreNotCompletions) {
  for (const char* bad :
       {"", "not json", "[]", "42", R"({"choices":[]})", R"({"choices":{}})", R"({"choices":[1]})",
        R"({"choices":[{}]})", R"({"choices":[{"message":"hi"}]})",
        R"({"choices":[{"message":{"content":null}}]})",
        R"({"choices":[{"message":{"content":["a"]}}]})",
        R"({"choices":[{"message":{"content":"cut)"}) {
    auto d = DecodeChatCompletion(bad);
    EXPECT_FALSE(d.ok()) << bad;
    EXPECT_EQ(d.status().code(), absl::StatusCode::kInvalidArgument) << bad;
  }
}

TEST(ErrorBodyMessage, PrefersTheOpenAiEnvelope) {
  EXPECT_EQ(ErrorBodyMessage(R"({"error":{"message":"Rate limit reached","type":"x"}})"),
            "Rate limit reached");
  EXPECT_EQ(ErrorBodyMessage(R"({"error":"model not loaded"})"), "model not loaded");
  EXPECT_EQ(ErrorBodyMessage("<html>Bad Gateway</html>"), "<html>Bad Gateway</html>");
  EXPECT_EQ(ErrorBodyMessage(std::string(1000, 'x'), 10), "xxxxxxxxxx...");
}

TEST(EstimateTokens, RoughlyFourBytesPerToken) {
  EXPECT_EQ(EstimateTokens(""), 0);
  EXPECT_EQ(EstimateTokens("abc"), 1);
  EXPECT_EQ(EstimateTokens("abcd"), 1);
  EXPECT_EQ(EstimateTokens("abcde"), 2);
  EXPECT_EQ(EstimateTokens(std::string(400, 'a')), 100);
}

}  // namespace
}  // namespace ltlcg::llm
