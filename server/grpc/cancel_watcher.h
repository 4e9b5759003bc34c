// Bridges gRPC cancellation to core's CancelToken. The sync server API offers no callback when
// a client cancels, so one watcher thread polls the registered ServerContexts every 10 ms and
// cancels their tokens; deadlines need no polling (the token carries the call's deadline).
// Cost: O(registered calls) per tick, only for calls that run long kernels (LLM, search).
#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>
#include <unordered_map>

#include "core/util/cancel.h"
#include "grpcpp/server_context.h"

namespace ltlcg::server {

class CancelWatcher {
 public:
  CancelWatcher();
  ~CancelWatcher();

  // Token with the call's deadline, cancelled when the client cancels or CancelAll() runs.
  CancelToken Register(grpc::ServerContext* ctx);
  void Unregister(grpc::ServerContext* ctx);
  // Shutdown past its grace period: cancel every registered call.
  void CancelAll();

 private:
  void Loop();

  std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::unordered_map<grpc::ServerContext*, CancelToken> calls_;
  std::thread thread_;
};

}  // namespace ltlcg::server
