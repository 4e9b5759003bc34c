#include "core/util/cancel.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "gtest/gtest.h"

namespace ltlcg {
namespace {

using namespace std::chrono_literals;

TEST(CancelToken, CopiesShareOneState) {
  CancelToken a;
  const CancelToken b = a;
  EXPECT_TRUE(a.Check().ok());
  b.Cancel();
  EXPECT_EQ(a.Check().code(), absl::StatusCode::kCancelled);
  EXPECT_TRUE(a.cancelled());
}

TEST(CancelToken, DeadlineExpires) {
  const CancelToken t = CancelToken::WithDeadline(CancelToken::Clock::now() - 1ms);
  EXPECT_EQ(t.Check().code(), absl::StatusCode::kDeadlineExceeded);
  EXPECT_FALSE(t.cancelled());
}

TEST(CancelToken, SubscriptionRunsOnCancelOnce) {
  CancelToken t;
  int woken = 0;
  {
    const CancelToken::Subscription s(t, [&] { ++woken; });
    EXPECT_EQ(woken, 0);
    t.Cancel();
    EXPECT_EQ(woken, 1);
    t.Cancel();  // already cancelled: the callbacks do not run again
    EXPECT_EQ(woken, 1);
  }
  const CancelToken::Subscription late(t, [&] { ++woken; });
  EXPECT_EQ(woken, 2) << "subscribing to a cancelled token wakes at once";
}

TEST(CancelToken, EndedSubscriptionIsNotCalled) {
  CancelToken t;
  int woken = 0;
  {
    const CancelToken::Subscription s(t, [&] { ++woken; });
  }
  t.Cancel();
  EXPECT_EQ(woken, 0);
}

// The use it exists for: a thread sleeping far longer than the test would wait is woken by a
// cancel from another thread.
TEST(CancelToken, WakesABlockedWaiter) {
  CancelToken t;
  std::mutex mu;
  std::condition_variable cv;
  bool woken = false;
  std::thread waiter([&] {
    const CancelToken::Subscription s(t, [&] {
      std::lock_guard<std::mutex> lock(mu);
      woken = true;
      cv.notify_all();
    });
    std::unique_lock<std::mutex> lock(mu);
    cv.wait_for(lock, 600s, [&] { return woken; });
  });
  std::this_thread::sleep_for(10ms);
  t.Cancel();
  waiter.join();  // the test's timeout, not 600 s, if the wake were lost
  EXPECT_TRUE(woken);
}

TEST(CancelToken, SleepUntilEndsAtTheTimeOrAtACancel) {
  CancelToken t;
  EXPECT_TRUE(t.SleepUntil(CancelToken::Clock::now() + 5ms)) << "not cancelled";
  std::thread canceller([t] {
    std::this_thread::sleep_for(10ms);
    t.Cancel();
  });
  EXPECT_FALSE(t.SleepUntil(CancelToken::Clock::now() + 600s));  // the test's timeout if lost
  canceller.join();
  EXPECT_FALSE(t.SleepUntil(CancelToken::Clock::now() + 600s)) << "already cancelled: at once";
}

}  // namespace
}  // namespace ltlcg
