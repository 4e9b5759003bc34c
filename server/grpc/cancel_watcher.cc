#include "server/grpc/cancel_watcher.h"

#include <chrono>

namespace ltlcg::server {

CancelWatcher::CancelWatcher() : thread_([this] { Loop(); }) {}

CancelWatcher::~CancelWatcher() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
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
  std::lock_guard<std::mutex> lock(mu_);
  calls_[ctx] = token;
  return token;
}

void CancelWatcher::Unregister(grpc::ServerContext* ctx) {
  std::lock_guard<std::mutex> lock(mu_);
  calls_.erase(ctx);
}

void CancelWatcher::CancelAll() {
  std::lock_guard<std::mutex> lock(mu_);
  for (auto& [ctx, token] : calls_) token.Cancel();
}

void CancelWatcher::Loop() {
  std::unique_lock<std::mutex> lock(mu_);
  while (!stop_) {
    cv_.wait_for(lock, std::chrono::milliseconds(10));
    for (auto& [ctx, token] : calls_) {
      if (ctx->IsCancelled()) token.Cancel();
    }
  }
}

}  // namespace ltlcg::server
