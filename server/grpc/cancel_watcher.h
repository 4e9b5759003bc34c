// Bridges gRPC cancellation to core's CancelToken. The sync server API offers no callback when
// a client cancels, so one watcher thread polls ServerContext::IsCancelled() of the registered
// calls and cancels their tokens; deadlines need no polling (the token carries the call's
// deadline).
//
// Polling is not free: in gRPC's sync server IsCancelled() plucks the call's completion queue
// (a zero-timeout poll of the pollset, with its futex hand-offs), tens of microseconds each.
// At a fixed 10 ms tick, 100 translations waiting on the LLM cost a third of the server's CPU and
// held the watcher's mutex, which every Plan registering its token waits for, for milliseconds. So:
//  - each call is polled on its own schedule, 10 ms after it registered, then at doubling
//    intervals up to kMaxInterval: short calls still see a cancel within milliseconds, a call
//    waiting on the LLM for seconds costs a few polls per second;
//  - the polls run outside the mutex; Unregister waits only if its own call is being polled
//    (the ServerContext must outlive the poll).
// Cost: O(registered calls) per wake-up of the watcher, plus the polls that are due.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <unordered_map>

#include "core/util/cancel.h"
#include "grpcpp/server_context.h"

namespace ltlcg::server {

class CancelWatcher {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr Clock::duration kFirstInterval = std::chrono::milliseconds(10);
  static constexpr Clock::duration kMaxInterval = std::chrono::milliseconds(160);
  static constexpr Clock::duration kCoalesce = std::chrono::milliseconds(5);

  CancelWatcher();
  ~CancelWatcher();

  // Token with the call's deadline, cancelled when the client cancels or CancelAll() runs.
  CancelToken Register(grpc::ServerContext* ctx);
  // After it returns the watcher no longer touches ctx.
  void Unregister(grpc::ServerContext* ctx);
  // Shutdown past its grace period: cancel every registered call.
  void CancelAll();
  // The server has begun to shut down: calls cancelled from now on are cancelled by it (its
  // grace period ended), and RpcCall reports them as UNAVAILABLE instead of blaming the client.
  void BeginShutdown() { shutting_down_.store(true, std::memory_order_relaxed); }
  bool shutting_down() const { return shutting_down_.load(std::memory_order_relaxed); }

  // IsCancelled() polls made so far (for tests and benchmarks).
  std::int64_t polls() const;

 private:
  struct Watched {
    CancelToken token;
    Clock::time_point next_poll;
    Clock::duration interval;
  };
  void Loop();

  mutable std::mutex mu_;
  std::condition_variable wake_;       // the watcher: a call registered earlier than its plan
  std::condition_variable poll_done_;  // Unregister waiting for a poll of its call
  bool stop_ = false;
  std::unordered_map<grpc::ServerContext*, Watched> calls_;
  grpc::ServerContext* polling_ = nullptr;  // the call being polled (outside mu_), if any
  Clock::time_point wake_at_ = Clock::time_point::max();
  std::int64_t polls_ = 0;
  std::atomic<bool> shutting_down_{false};
  std::thread thread_;
};

}  // namespace ltlcg::server
