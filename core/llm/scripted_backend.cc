#include "core/llm/scripted_backend.h"

#include <algorithm>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/llm/chat_json.h"

namespace ltlcg::llm {

ScriptedBackend::ScriptedBackend(std::string model)
    : model_(std::move(model)), responder_([](const ChatRequest&) -> absl::StatusOr<std::string> {
        return absl::FailedPreconditionError("ScriptedBackend: the script is exhausted");
      }) {}

ScriptedBackend& ScriptedBackend::Reply(std::string text, std::chrono::milliseconds delay) {
  std::lock_guard<std::mutex> lock(mu_);
  script_.push_back({std::move(text), delay});
  return *this;
}

ScriptedBackend& ScriptedBackend::Fail(absl::Status status, std::chrono::milliseconds delay) {
  if (status.ok()) status = absl::InternalError("ScriptedBackend::Fail called with OK");
  std::lock_guard<std::mutex> lock(mu_);
  script_.push_back({std::move(status), delay});
  return *this;
}

ScriptedBackend& ScriptedBackend::SetResponder(Responder responder) {
  std::lock_guard<std::mutex> lock(mu_);
  responder_ = std::move(responder);
  return *this;
}

absl::StatusOr<Completion> ScriptedBackend::Complete(const ChatRequest& request,
                                                     const CancelToken& cancel) {
  const auto start = std::chrono::steady_clock::now();
  Step step{absl::InternalError("unset"), std::chrono::milliseconds(0)};
  Responder responder;
  {
    std::lock_guard<std::mutex> lock(mu_);
    requests_.push_back(request);
    if (!script_.empty()) {
      step = std::move(script_.front());
      script_.pop_front();
    } else {
      responder = responder_;
    }
  }
  if (responder) step.reply = responder(request);  // outside the lock: it may call back in

  // The reply's delay, cut short by a cancel or the deadline.
  cancel.SleepUntil(std::min(start + step.delay, cancel.deadline()));
  if (auto s = cancel.Check(); !s.ok()) return s;
  if (!step.reply.ok()) return step.reply.status();

  Completion c;
  c.text = *std::move(step.reply);
  for (const auto& m : request.messages) c.prompt_tokens += EstimateTokens(m.content);
  c.completion_tokens = EstimateTokens(c.text);
  c.latency_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return c;
}

std::vector<ChatRequest> ScriptedBackend::requests() const {
  std::lock_guard<std::mutex> lock(mu_);
  return requests_;
}

int ScriptedBackend::calls() const {
  std::lock_guard<std::mutex> lock(mu_);
  return static_cast<int>(requests_.size());
}

std::size_t ScriptedBackend::remaining() const {
  std::lock_guard<std::mutex> lock(mu_);
  return script_.size();
}

}  // namespace ltlcg::llm
