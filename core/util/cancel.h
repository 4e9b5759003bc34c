// Cooperative cancellation with an optional deadline, shared by the long-running kernels
// (LLM calls, product search) so that a gRPC deadline or a client cancel reaches them.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>

#include "absl/status/status.h"

namespace ltlcg {

class CancelToken {
 public:
  using Clock = std::chrono::steady_clock;

  CancelToken() : state_(std::make_shared<State>()) {}
  static CancelToken WithDeadline(Clock::time_point deadline) {
    CancelToken t;
    t.state_->deadline = deadline;
    return t;
  }

  void Cancel() const { state_->cancelled.store(true, std::memory_order_relaxed); }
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
  };
  std::shared_ptr<State> state_;  // copies share one state, so a copy can cancel the original
};

}  // namespace ltlcg
