// The LLM seam: chat messages in, completion text and token usage out. Translators depend only
// on this interface, so the OpenAI-compatible HTTP backend (openai_backend.h), the scripted
// backend of the unit tests (scripted_backend.h) and any future backend are interchangeable.
//
// Status codes a backend returns (callers map them to their own statuses):
//   UNAVAILABLE         endpoint unreachable, or 5xx / timeouts / malformed bodies after the
//                       bounded retries
//   RESOURCE_EXHAUSTED  still rate limited (HTTP 429) after the bounded retries
//   DEADLINE_EXCEEDED   the CancelToken's deadline passed (checked before, during and between
//                       attempts; never slept past)
//   CANCELLED           the CancelToken was cancelled
//   UNAUTHENTICATED     HTTP 401;  PERMISSION_DENIED: HTTP 403
//   NOT_FOUND           HTTP 404 (unknown model or route; the mock's "no fixture matched")
//   INVALID_ARGUMENT    any other 4xx (the request itself is wrong; not retried)
#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/util/cancel.h"

namespace ltlcg::llm {

struct ChatMessage {
  std::string role;  // "system" | "user" | "assistant"
  std::string content;
};

struct ChatRequest {
  std::vector<ChatMessage> messages;
  double temperature = 0;
  int max_tokens = 1024;
};

struct Completion {
  std::string text;  // the assistant message content of choice 0
  int prompt_tokens = 0, completion_tokens = 0;
  double latency_ms = 0;  // wall time of the whole call, retries and back-off included
  int attempts = 1;       // HTTP attempts made (1 = no retry)
};

class LlmBackend {
 public:
  virtual ~LlmBackend();
  // Thread-safe: one backend instance serves many concurrent calls.
  virtual absl::StatusOr<Completion> Complete(const ChatRequest& request,
                                              const CancelToken& cancel) = 0;
  virtual std::string model() const = 0;
};

}  // namespace ltlcg::llm
