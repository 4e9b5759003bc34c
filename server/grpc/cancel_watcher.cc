#include "server/grpc/cancel_watcher.h"

#include <algorithm>
#include <vector>

namespace ltlcg::server {

CancelWatcher::CancelWatcher() : thread_([this] { Loop(); }) {}

CancelWatcher::~CancelWatcher() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

CancelToken CancelWatcher::Register(grpc::ServerContext* ctx) {
  // gRPC deadlines are system_clock; CancelToken uses steady_clock.
  CancelToken token;
  const auto deadline = ctx->deadline();
  if (deadline != std::chrono::system_clock::time_point::max()) {
    const auto left = deadline - std::chrono::system_clock::now();
    token = CancelToken::WithDeadline(
        CancelToken::Clock::now() + std::chrono::duration_cast<CancelToken::Clock::duration>(left));
  }
  const Clock::time_point first = Clock::now() + kFirstInterval;
  bool notify = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    calls_[ctx] = Watched{token, first, kFirstInterval};
    notify = first < wake_at_;
    // Read by a watcher that is about to sleep (it polls outside the lock, so a notify alone
    // could come before its wait).
    wake_at_ = std::min(wake_at_, first);
  }
  if (notify) wake_.notify_one();
  return token;
}

void CancelWatcher::Unregister(grpc::ServerContext* ctx) {
  std::unique_lock<std::mutex> lock(mu_);
  poll_done_.wait(lock, [&] { return polling_ != ctx; });
  calls_.erase(ctx);
}

void CancelWatcher::CancelAll() {
  std::lock_guard<std::mutex> lock(mu_);
  for (auto& [ctx, watched] : calls_) watched.token.Cancel();
}

std::int64_t CancelWatcher::polls() const {
  std::lock_guard<std::mutex> lock(mu_);
  return polls_;
}

void CancelWatcher::Loop() {
  std::vector<grpc::ServerContext*> due;
  std::unique_lock<std::mutex> lock(mu_);
  while (!stop_) {
    const Clock::time_point now = Clock::now();
    due.clear();
    wake_at_ = Clock::time_point::max();
    for (auto& [ctx, watched] : calls_) {
      // Polls due within kCoalesce run now, so a hundred calls share a few wake-ups.
      if (watched.next_poll <= now + kCoalesce) {
        due.push_back(ctx);
        watched.interval = std::min(2 * watched.interval, kMaxInterval);
        watched.next_poll = now + watched.interval;
      }
      wake_at_ = std::min(wake_at_, watched.next_poll);
    }
    for (grpc::ServerContext* ctx : due) {
      if (stop_) break;
      if (!calls_.contains(ctx)) continue;  // finished since
      polling_ = ctx;
      lock.unlock();
      const bool cancelled = ctx->IsCancelled();
      lock.lock();
      polling_ = nullptr;
      ++polls_;
      if (cancelled) {
        if (auto it = calls_.find(ctx); it != calls_.end()) it->second.token.Cancel();
      }
      poll_done_.notify_all();
    }
    if (stop_) break;
    if (wake_at_ == Clock::time_point::max()) {
      wake_.wait(lock, [&] {
        if (stop_ || !calls_.empty()) return true;
        // Woken by a call that finished before this thread ran: back to sleep with no wake-up
        // time. Register notifies only when its first poll is earlier than wake_at_, so a time
        // left here by that call would swallow the next call's notify and leave it unpolled.
        wake_at_ = Clock::time_point::max();
        return false;
      });
    } else {
      wake_.wait_until(lock, wake_at_);
    }
  }
}

}  // namespace ltlcg::server
