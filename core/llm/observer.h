// Per-attempt outcomes of LLM calls, reported to an observer so the server can export metrics
// (retries and failures by cause) without core/llm knowing about Prometheus.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

#include "absl/status/status.h"

namespace ltlcg::llm {

// Why one HTTP attempt ended. Names (OutcomeName) are stable metric label values.
enum class AttemptOutcome {
  kOk,         // "ok": a well-formed completion
  kHttp429,    // "http_429": rate limited
  kHttp5xx,    // "http_5xx": server error
  kHttp4xx,    // "http_4xx": any other non-2xx status (bad request, auth, not found); final
  kTimeout,    // "timeout": per-attempt timeout, or the caller's deadline cut the attempt
  kConnect,    // "connect": DNS, refused, reset, TLS, ... (no HTTP response)
  kMalformed,  // "malformed": 2xx whose body is not a chat completion
  kCancelled,  // "cancelled": the caller cancelled mid-attempt
};
std::string_view OutcomeName(AttemptOutcome outcome);

struct AttemptReport {
  std::string model;
  int attempt = 1;  // 1-based
  AttemptOutcome outcome = AttemptOutcome::kOk;
  int http_status = 0;  // 0 when no response arrived
  double latency_ms = 0;
  bool will_retry = false;
  std::chrono::milliseconds backoff{0};  // sleep before the next attempt (when will_retry)
};

struct CallReport {
  std::string model;
  absl::Status status;  // final status of Complete()
  int attempts = 0;
  double latency_ms = 0;
  int prompt_tokens = 0, completion_tokens = 0;
};

// Called synchronously from the calling thread; implementations must be thread-safe and cheap.
class LlmObserver {
 public:
  virtual ~LlmObserver();
  virtual void OnAttempt(const AttemptReport& report) = 0;
  virtual void OnCall(const CallReport& report) { (void)report; }
};

}  // namespace ltlcg::llm
