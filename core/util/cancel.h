// Cooperative cancellation with an optional deadline, shared by the long-running kernels
// (LLM calls, product search) so that a gRPC deadline or a client cancel reaches them.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>

#include "absl/status/status.h"

namespace ltlcg {

class CancelToken {
  struct State;

 public:
  using Clock = std::chrono::steady_clock;

  CancelToken() : state_(std::make_shared<State>()) {}
  static CancelToken WithDeadline(Clock::time_point deadline) {
    CancelToken t;
    t.state_->deadline = deadline;
    return t;
  }

  void Cancel() const {
    if (state_->cancelled.exchange(true)) return;
    std::lock_guard<std::mutex> lock(state_->mu);
    for (auto& [id, wake] : state_->on_cancel) wake();
  }

  // For waits that cannot look at the flag cheaply (a thread blocked in poll(2) on a socket):
  // while the subscription lives, Cancel() runs `wake` on the cancelling thread, or the
  // constructor does if the token is already cancelled. `wake` must be quick, must not touch
  // the token, and may run more than once. Destroying the subscription waits for a running
  // `wake`, so what it captures only has to outlive the subscription. Deadlines do not call it:
  // a waiter knows its deadline and sets its own timeout.
  class Subscription {
   public:
    Subscription(const CancelToken& token, std::function<void()> wake);
    ~Subscription();
    Subscription(const Subscription&) = delete;
    Subscription& operator=(const Subscription&) = delete;

   private:
    std::shared_ptr<State> state_;
    std::uint64_t id_ = 0;
  };
  // Sleeps until `wake` or a cancel, whichever comes first (a cancel wakes it at once, from
  // the cancelling thread); true unless cancelled. The deadline does not end the sleep: pass
  // std::min(wake, deadline()) for that.
  bool SleepUntil(Clock::time_point wake) const;

  Clock::time_point deadline() const { return state_->deadline; }
  bool cancelled() const { return state_->cancelled.load(std::memory_order_relaxed); }
  bool expired() const { return Clock::now() >= state_->deadline; }

  // OK while work may go on; CANCELLED or DEADLINE_EXCEEDED otherwise. Cheap enough to call
  // every few thousand loop iterations.
  absl::Status Check() const {
    if (cancelled()) return absl::CancelledError("cancelled by the caller");
    if (expired()) return absl::DeadlineExceededError("deadline exceeded");
    return absl::OkStatus();
  }

 private:
  struct State {
    std::atomic<bool> cancelled{false};
    Clock::time_point deadline = Clock::time_point::max();
    std::mutex mu;  // guards on_cancel, held while the callbacks run
    std::map<std::uint64_t, std::function<void()>> on_cancel;
    std::uint64_t next_id = 0;
  };
  std::shared_ptr<State> state_;  // copies share one state, so a copy can cancel the original
};

inline CancelToken::Subscription::Subscription(const CancelToken& token, std::function<void()> wake)
    : state_(token.state_) {
  std::lock_guard<std::mutex> lock(state_->mu);
  id_ = state_->next_id++;
  std::function<void()>& stored = state_->on_cancel.emplace(id_, std::move(wake)).first->second;
  if (state_->cancelled.load()) stored();
}

inline CancelToken::Subscription::~Subscription() {
  std::lock_guard<std::mutex> lock(state_->mu);
  state_->on_cancel.erase(id_);
}

inline bool CancelToken::SleepUntil(Clock::time_point wake) const {
  std::mutex mu;
  std::condition_variable cv;
  bool woken = false;
  const Subscription wake_on_cancel(*this, [&] {
    std::lock_guard<std::mutex> lock(mu);
    woken = true;
    cv.notify_all();
  });
  std::unique_lock<std::mutex> lock(mu);
  cv.wait_until(lock, wake, [&] { return woken; });
  return !cancelled();
}

}  // namespace ltlcg
