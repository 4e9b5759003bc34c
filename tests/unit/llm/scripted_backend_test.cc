#include "core/llm/scripted_backend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <thread>

namespace ltlcg::llm {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

ChatRequest User(std::string text) { return ChatRequest{.messages = {{"user", std::move(text)}}}; }

TEST(ScriptedBackend, PlaysTheScriptInOrderAndRecordsRequests) {
  ScriptedBackend b("m1");
  b.Reply("first").Fail(absl::UnavailableError("down")).Reply("third");
  EXPECT_EQ(b.model(), "m1");
  EXPECT_EQ(b.remaining(), 3u);

  auto r1 = b.Complete(User("q1"), {});
  ASSERT_TRUE(r1.ok());
  EXPECT_EQ(r1->text, "first");
  EXPECT_EQ(r1->prompt_tokens, 1);  // "q1" -> 1 estimated token
  EXPECT_EQ(r1->completion_tokens, 2);
  auto r2 = b.Complete(User("q2"), {});
  EXPECT_EQ(r2.status().code(), absl::StatusCode::kUnavailable);
  EXPECT_EQ(r2.status().message(), "down");
  auto r3 = b.Complete(User("q3"), {});
  ASSERT_TRUE(r3.ok());
  EXPECT_EQ(r3->text, "third");

  auto r4 = b.Complete(User("q4"), {});
  EXPECT_EQ(r4.status().code(), absl::StatusCode::kFailedPrecondition);

  const auto reqs = b.requests();
  ASSERT_EQ(reqs.size(), 4u);
  EXPECT_EQ(b.calls(), 4);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(reqs[i].messages[0].content, "q" + std::to_string(i + 1));
}

TEST(ScriptedBackend, ResponderAnswersOnceTheScriptIsEmpty) {
  ScriptedBackend b;
  b.Reply("scripted").SetResponder([](const ChatRequest& r) -> absl::StatusOr<std::string> {
    if (r.messages.empty()) return absl::InvalidArgumentError("no messages");
    return "echo: " + r.messages.back().content;
  });
  EXPECT_EQ(b.Complete(User("a"), {})->text, "scripted");
  EXPECT_EQ(b.Complete(User("b"), {})->text, "echo: b");
  EXPECT_EQ(b.Complete(ChatRequest{}, {}).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(ScriptedBackend, FailWithOkBecomesAnError) {
  ScriptedBackend b;
  b.Fail(absl::OkStatus());
  EXPECT_FALSE(b.Complete(User("x"), {}).ok());
}

TEST(ScriptedBackend, DelayIsCutByCancellation) {
  ScriptedBackend b;
  b.Reply("late", milliseconds(10000));
  CancelToken cancel;
  std::thread canceller([cancel] {
    std::this_thread::sleep_for(milliseconds(50));
    cancel.Cancel();
  });
  const auto start = Clock::now();
  auto r = b.Complete(User("x"), cancel);
  canceller.join();
  EXPECT_EQ(r.status().code(), absl::StatusCode::kCancelled);
  EXPECT_LT(Clock::now() - start, milliseconds(5000));  // far from the 10 s delay
  EXPECT_EQ(b.remaining(), 0u);                         // the step was consumed
}

TEST(ScriptedBackend, DelayIsCutByTheDeadline) {
  ScriptedBackend b;
  b.Reply("late", milliseconds(10000));
  const auto start = Clock::now();
  auto r = b.Complete(User("x"), CancelToken::WithDeadline(start + milliseconds(50)));
  EXPECT_EQ(r.status().code(), absl::StatusCode::kDeadlineExceeded);
  EXPECT_GE(Clock::now() - start, milliseconds(50));
  EXPECT_LT(Clock::now() - start, milliseconds(5000));
}

TEST(ScriptedBackend, ShortDelayWithinTheDeadlineSucceeds) {
  ScriptedBackend b;
  b.Reply("on time", milliseconds(20));
  const auto start = Clock::now();
  auto r = b.Complete(User("x"), CancelToken::WithDeadline(start + std::chrono::seconds(30)));
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_GE(Clock::now() - start, milliseconds(20));
  EXPECT_GE(r->latency_ms, 20.0);
}

TEST(ScriptedBackend, AlreadyCancelledTokenFailsImmediately) {
  ScriptedBackend b;
  b.Reply("x");
  CancelToken cancel;
  cancel.Cancel();
  EXPECT_EQ(b.Complete(User("x"), cancel).status().code(), absl::StatusCode::kCancelled);
}

TEST(ScriptedBackend, ConcurrentCallsConsumeEachStepExactlyOnce) {
  ScriptedBackend b;
  constexpr int kSteps = 400;
  for (int i = 0; i < kSteps; ++i) b.Reply(std::to_string(i));
  std::vector<std::vector<std::string>> got(8);
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < kSteps / 8; ++i) got[t].push_back(b.Complete(User("q"), {})->text);
    });
  }
  for (auto& t : threads) t.join();
  std::set<std::string> all;
  for (const auto& g : got) all.insert(g.begin(), g.end());
  EXPECT_EQ(all.size(), static_cast<std::size_t>(kSteps));
  EXPECT_EQ(b.calls(), kSteps);
  EXPECT_EQ(b.remaining(), 0u);
}

}  // namespace
}  // namespace ltlcg::llm
