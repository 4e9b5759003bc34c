#include "server/grpc/cancel_watcher.h"

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "gtest/gtest.h"

namespace ltlcg::server {
namespace {

using namespace std::chrono_literals;

// Waits (up to 20 s, for sanitizer builds on a busy machine) until the watcher has polled at
// least n times.
bool WaitForPolls(const CancelWatcher& w, std::int64_t n) {
  const auto give_up = std::chrono::steady_clock::now() + 20s;
  while (w.polls() < n) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

TEST(CancelWatcher, BacksOffOnALongCall) {
  CancelWatcher watcher;
  grpc::ServerContext ctx;  // not bound to a call: IsCancelled() is false
  const CancelToken token = watcher.Register(&ctx);
  ASSERT_TRUE(WaitForPolls(watcher, 1)) << "a registered call is polled";
  // After its first poll the intervals double (20, 40, 80, 160, 160 ms): over the next 500 ms
  // five more polls (a few more on a late sleep); the old fixed 10 ms tick made fifty.
  const std::int64_t first = watcher.polls();
  std::this_thread::sleep_for(500ms);
  const std::int64_t more = watcher.polls() - first;
  EXPECT_LE(more, 8);
  EXPECT_GE(more, 0);
  EXPECT_TRUE(token.Check().ok()) << "nobody cancelled it";
  watcher.Unregister(&ctx);
  // Nothing registered: the watcher sleeps and polls nothing.
  const std::int64_t idle = watcher.polls();
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(watcher.polls(), idle);
}

// A call that registers and finishes before the idle watcher runs leaves it nothing to poll;
// the next call's registration must still wake it. (It did not: the first registration had
// moved the watcher's wake-up time, the second one saw that time, earlier than its own first
// poll, and did not notify, so the watcher slept on and a translation waiting on the LLM was
// never polled: its client's cancel went unnoticed until the LLM replied.)
TEST(CancelWatcher, ACallRightAfterOneThatFinishedAtOnceIsPolled) {
  CancelWatcher watcher;
  for (int i = 0; i < 20; ++i) {
    {
      grpc::ServerContext brief;
      watcher.Register(&brief);
      watcher.Unregister(&brief);
    }
    // The watcher wakes to the first registration now and finds nothing to poll.
    std::this_thread::sleep_for(2ms);
    grpc::ServerContext ctx;
    const std::int64_t before = watcher.polls();
    watcher.Register(&ctx);
    ASSERT_TRUE(WaitForPolls(watcher, before + 1)) << "round " << i << ": never polled";
    watcher.Unregister(&ctx);
    // Let the watcher find the call gone and go idle again.
    std::this_thread::sleep_for(50ms);
  }
}

TEST(CancelWatcher, CancelAllReachesEveryRegisteredToken) {
  CancelWatcher watcher;
  grpc::ServerContext a, b;
  const CancelToken ta = watcher.Register(&a);
  const CancelToken tb = watcher.Register(&b);
  watcher.CancelAll();
  EXPECT_EQ(ta.Check().code(), absl::StatusCode::kCancelled);
  EXPECT_EQ(tb.Check().code(), absl::StatusCode::kCancelled);
  watcher.Unregister(&a);
  watcher.Unregister(&b);
}

TEST(CancelWatcher, CarriesTheCallsDeadline) {
  CancelWatcher watcher;
  grpc::ServerContext ctx;
  const CancelToken token = watcher.Register(&ctx);
  // No deadline on an unbound context: the token never expires by itself.
  EXPECT_EQ(token.deadline(), CancelToken::Clock::time_point::max());
  watcher.Unregister(&ctx);
}

// Calls come and go while the watcher polls outside its lock: each context lives on its
// handler's stack and dies right after Unregister, so a poll racing with the end of its call
// would be a use after free (AddressSanitizer) or a data race (ThreadSanitizer).
TEST(CancelWatcher, UnregisterWaitsForAPollOfItsOwnCall) {
  CancelWatcher watcher;
  std::atomic<bool> stop{false};
  std::vector<std::thread> handlers;
  for (int t = 0; t < 4; ++t) {
    handlers.emplace_back([&, t] {
      while (!stop.load()) {
        grpc::ServerContext ctx;
        watcher.Register(&ctx);
        std::this_thread::sleep_for(std::chrono::microseconds(9500 + 500 * (t % 3)));
        watcher.Unregister(&ctx);
      }
    });
  }
  ASSERT_TRUE(WaitForPolls(watcher, 20));
  stop = true;
  for (std::thread& h : handlers) h.join();
}

}  // namespace
}  // namespace ltlcg::server
