#include "server/mock_llm/fixtures.h"

#include <gtest/gtest.h>

#include <set>
#include <thread>

#include "core/llm/chat_json.h"

namespace ltlcg::mock_llm {
namespace {

using Json = nlohmann::json;

FixtureSet MustParse(std::string_view text) {
  auto s = FixtureSet::Parse(text);
  EXPECT_TRUE(s.ok()) << s.status();
  return *std::move(s);
}

TEST(Fixtures, ParsesStringsAndFaultObjects) {
  FixtureSet set = MustParse(
      R"({"match":["a"],"responses":["plain",{"status":500},{"status":429,"retry_after":1},)"
      R"({"delay_ms":3000,"content":"slow"},{"malformed":true}]})");
  EXPECT_EQ(set.size(), 1u);
  std::vector<FixtureResponse> seen;
  for (int i = 0; i < 5; ++i) seen.push_back(set.Match("a")->response);
  EXPECT_EQ(seen[0].status, 200);
  EXPECT_EQ(seen[0].content, "plain");
  EXPECT_EQ(seen[1].status, 500);
  EXPECT_EQ(seen[2].status, 429);
  ASSERT_TRUE(seen[2].retry_after.has_value());
  EXPECT_DOUBLE_EQ(*seen[2].retry_after, 1.0);
  EXPECT_EQ(seen[3].delay_ms, 3000);
  EXPECT_EQ(seen[3].content, "slow");
  EXPECT_TRUE(seen[4].malformed);
}

TEST(Fixtures, EveryMatchSubstringMustOccur) {
  FixtureSet set = MustParse(R"({"match":["chair","tv"],"responses":["both"]})");
  EXPECT_FALSE(set.Match("go to the chair").has_value());
  EXPECT_FALSE(set.Match("tv only").has_value());
  auto m = set.Match("the tv, then the chair");
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->response.content, "both");
}

TEST(Fixtures, EmptyMatchListMatchesEverything) {
  FixtureSet set = MustParse(R"({"match":[],"responses":["catch-all"]})");
  EXPECT_EQ(set.Match("")->response.content, "catch-all");
  EXPECT_EQ(set.Match("anything")->response.content, "catch-all");
}

TEST(Fixtures, FirstMatchingLineInFileOrderWins) {
  FixtureSet set = MustParse(
      "{\"match\":[\"chair\"],\"responses\":[\"line1\"]}\n"
      "\n"
      "{\"match\":[\"chair\",\"tv\"],\"responses\":[\"line3\"]}\n"
      "{\"match\":[\"tv\"],\"responses\":[\"line4\"]}\n");
  EXPECT_EQ(set.size(), 3u);
  auto m = set.Match("chair and tv");
  EXPECT_EQ(m->response.content, "line1");
  EXPECT_EQ(m->line_number, 1);
  auto t = set.Match("tv");
  EXPECT_EQ(t->response.content, "line4");
  EXPECT_EQ(t->line_number, 4);  // blank lines still count for line numbers
}

TEST(Fixtures, NthMatchGetsNthResponseAndTheLastRepeats) {
  FixtureSet set = MustParse(
      "{\"match\":[\"a\"],\"responses\":[\"a0\",\"a1\",\"a2\"]}\n"
      "{\"match\":[\"b\"],\"responses\":[\"b0\"]}\n");
  const std::vector<std::string> expected = {"a0", "a1", "a2", "a2", "a2"};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    auto m = set.Match("a");
    EXPECT_EQ(m->response.content, expected[i]);
    EXPECT_EQ(m->request_index, static_cast<int>(i));
    EXPECT_EQ(m->response_index, std::min<int>(i, 2));
    // Counters are per line: b's sequence is independent of a's.
    EXPECT_EQ(set.Match("b")->response.content, "b0");
  }
}

TEST(Fixtures, NoMatchIsNullopt) {
  FixtureSet set = MustParse(R"({"match":["x"],"responses":["y"]})");
  EXPECT_FALSE(set.Match("nothing here").has_value());
}

TEST(Fixtures, RejectsMalformedLinesWithTheirLineNumber) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"not json", "line 1"},
      {"[1,2]", "not a JSON object"},
      {R"({"responses":["x"]})", "\"match\""},
      {R"({"match":"x","responses":["x"]})", "\"match\""},
      {R"({"match":[1],"responses":["x"]})", "\"match\""},
      {R"({"match":["x"]})", "\"responses\""},
      {R"({"match":["x"],"responses":[]})", "non-empty"},
      {R"({"match":["x"],"responses":[3]})", "string or an object"},
      {R"({"match":["x"],"responses":[{"status":99}]})", "HTTP status"},
      {R"({"match":["x"],"responses":[{"status":"500"}]})", "HTTP status"},
      {R"({"match":["x"],"responses":[{"retry_after":-1,"status":429}]})", "retry_after"},
      {R"({"match":["x"],"responses":[{"delay_ms":1.5,"content":"a"}]})", "delay_ms"},
      {R"({"match":["x"],"responses":[{"delay_ms":10}]})", "needs \"content\""},
      {R"({"match":["x"],"responses":[{"contnet":"typo"}]})", "unknown response key"},
      {R"({"match":["x"],"responses":["a"],"extra":1})", "unknown key"},
      {"\n\n{\"match\":[\"x\"],\"responses\":[{\"malformed\":1}]}", "line 3"},
  };
  for (const auto& [text, needle] : bad) {
    auto s = FixtureSet::Parse(text);
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_EQ(s.status().code(), absl::StatusCode::kInvalidArgument) << text;
    EXPECT_NE(s.status().message().find(needle), std::string::npos)
        << text << " -> " << s.status().message();
  }
}

TEST(Fixtures, LoadReportsAMissingFile) {
  auto s = FixtureSet::Load("/nonexistent/fixtures.jsonl");
  EXPECT_EQ(s.status().code(), absl::StatusCode::kNotFound);
}

TEST(Fixtures, ConcurrentMatchesHandOutEachIndexOnce) {
  // One line whose responses are "0".."799": concurrent requests must see each exactly once.
  std::string line = "{\"match\":[\"q\"],\"responses\":[";
  for (int i = 0; i < 800; ++i) line += (i ? ",\"" : "\"") + std::to_string(i) + "\"";
  line += "]}";
  FixtureSet set = MustParse(line);
  std::vector<std::vector<int>> got(8);
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 100; ++i) got[t].push_back(set.Match("q")->request_index);
    });
  }
  for (auto& t : threads) t.join();
  std::set<int> all;
  for (const auto& g : got) all.insert(g.begin(), g.end());
  EXPECT_EQ(all.size(), 800u);
  EXPECT_EQ(*all.begin(), 0);
  EXPECT_EQ(*all.rbegin(), 799);
}

TEST(ConversationText, JoinsStringAndPartContents) {
  const Json req = Json::parse(R"({"messages":[{"role":"system","content":"sys"},
      {"role":"user","content":[{"type":"text","text":"part1"},{"type":"image_url"},
      {"type":"text","text":"part2"}]},{"role":"assistant","content":null},
      {"role":"user","content":"last"}]})");
  auto text = ConversationText(req);
  ASSERT_TRUE(text.ok()) << text.status();
  EXPECT_EQ(*text, "sys\npart1part2\nlast");
}

TEST(ConversationText, RejectsRequestsWithoutMessages) {
  EXPECT_FALSE(ConversationText(Json::parse(R"({"model":"m"})")).ok());
  EXPECT_FALSE(ConversationText(Json::parse(R"({"messages":{}})")).ok());
  EXPECT_FALSE(ConversationText(Json::parse(R"({"messages":[1]})")).ok());
  EXPECT_FALSE(ConversationText(Json::parse(R"({"messages":[{"content":5}]})")).ok());
  EXPECT_FALSE(ConversationText(Json::parse("[]")).ok());
}

TEST(ResponseBodies, CompletionBodyIsARealisticChatCompletion) {
  const std::string body = CompletionBody("F chair", "gpt-test", std::string(40, 'x'), 7);
  const Json j = Json::parse(body);
  EXPECT_EQ(j["id"], "chatcmpl-mock-7");
  EXPECT_EQ(j["object"], "chat.completion");
  EXPECT_EQ(j["model"], "gpt-test");
  EXPECT_EQ(j["choices"][0]["message"]["role"], "assistant");
  EXPECT_EQ(j["usage"]["prompt_tokens"], 10);
  EXPECT_EQ(j["usage"]["completion_tokens"], 2);
  EXPECT_EQ(j["usage"]["total_tokens"], 12);
  // The client's decoder reads it back.
  auto d = llm::DecodeChatCompletion(body);
  ASSERT_TRUE(d.ok()) << d.status();
  EXPECT_EQ(d->text, "F chair");
  EXPECT_EQ(d->prompt_tokens, 10);
}

TEST(ResponseBodies, MalformedBodyDoesNotDecodeAndErrorBodyDoes) {
  EXPECT_FALSE(llm::DecodeChatCompletion(MalformedBody()).ok());
  EXPECT_EQ(llm::ErrorBodyMessage(ErrorBody("boom", "server_error")), "boom");
}

}  // namespace
}  // namespace ltlcg::mock_llm
