// An in-process LlmBackend that plays a script, for unit tests of everything above core/llm:
// each call records its request and takes the next step (a reply text or an error status,
// optionally after a delay that honours the CancelToken). Thread-safe.
#pragma once

#include <chrono>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/llm/backend.h"

namespace ltlcg::llm {

class ScriptedBackend final : public LlmBackend {
 public:
  // Answers calls that find the script empty; the default fails with FAILED_PRECONDITION.
  using Responder = std::function<absl::StatusOr<std::string>(const ChatRequest&)>;

  explicit ScriptedBackend(std::string model = "scripted-model");

  // Append a step. Returns *this so scripts read as a chain.
  ScriptedBackend& Reply(std::string text,
                         std::chrono::milliseconds delay = std::chrono::milliseconds(0));
  ScriptedBackend& Fail(absl::Status status,
                        std::chrono::milliseconds delay = std::chrono::milliseconds(0));
  ScriptedBackend& SetResponder(Responder responder);

  // Takes the next step. During a delay, cancellation yields CANCELLED and the token's
  // deadline DEADLINE_EXCEEDED as soon as they happen (the step is consumed either way).
  // Token counts are estimated from text length (EstimateTokens).
  absl::StatusOr<Completion> Complete(const ChatRequest& request,
                                      const CancelToken& cancel) override;
  std::string model() const override { return model_; }

  std::vector<ChatRequest> requests() const;  // every request received, in order
  int calls() const;
  std::size_t remaining() const;  // steps not yet played

 private:
  struct Step {
    absl::StatusOr<std::string> reply;
    std::chrono::milliseconds delay;
  };
  const std::string model_;
  mutable std::mutex mu_;
  std::deque<Step> script_;
  Responder responder_;
  std::vector<ChatRequest> requests_;
};

}  // namespace ltlcg::llm
