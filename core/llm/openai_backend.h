// An LlmBackend for any OpenAI-compatible chat-completions endpoint (OpenAI, Azure OpenAI,
// vLLM, llama.cpp's server, Ollama, ltlcg-mock-llm) over libcurl.
//
// One call = up to retry.max_attempts HTTP attempts. Retried: HTTP 429, 5xx and 408, timeouts,
// connection errors, and 2xx bodies that are not a chat completion. The sleep between attempts
// is full-jitter exponential back-off, at least the server's Retry-After (or retry-after-ms).
// The call's deadline is the earlier of the CancelToken's deadline and now + total_timeout:
// an attempt is cut at it, and a sleep that would end past it is not started. Cancellation is
// noticed within ~20 ms, also mid-transfer and mid-sleep. Final statuses: see backend.h
// (429 exhausted -> RESOURCE_EXHAUSTED; other retryable causes exhausted -> UNAVAILABLE).
// An attempt cut by the deadline ends in DEADLINE_EXCEEDED; when the deadline leaves no room
// for the next back-off, the call ends at once with the last cause's status instead.
//
// The API key is sent only in a header and is scrubbed from every error message.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "core/llm/backend.h"
#include "core/llm/observer.h"
#include "core/llm/retry_policy.h"

namespace ltlcg::llm {

struct OpenAiConfig {
  // Up to and including the version segment: requests go to {base_url}/chat/completions.
  // e.g. https://api.openai.com/v1, http://127.0.0.1:8000/v1 (vLLM), http://127.0.0.1:8080/v1
  // (llama.cpp), http://127.0.0.1:11434/v1 (Ollama). Azure: https://RESOURCE.openai.azure.com.
  std::string base_url = "https://api.openai.com/v1";
  std::string model = "gpt-4o-mini";  // Azure: the deployment name
  // Override the request's temperature / max_tokens when set.
  std::optional<double> temperature;
  std::optional<int> max_tokens;

  // Key lookup order: api_key, then the first line of api_key_file, then the environment
  // variable api_key_env. No key is fine for local servers (no Authorization header is sent).
  std::string api_key;
  std::string api_key_file;
  std::string api_key_env = "OPENAI_API_KEY";

  // Azure OpenAI: POST {base_url}/openai/deployments/{model}/chat/completions?api-version=V
  // with an `api-key` header instead of `Authorization: Bearer`.
  bool azure = false;
  std::string azure_api_version = "2024-02-01";

  std::chrono::milliseconds connect_timeout{5000};
  std::chrono::milliseconds attempt_timeout{60000};  // one HTTP attempt
  std::chrono::milliseconds total_timeout{180000};   // the whole call, back-off included
  RetryPolicy retry;
  std::size_t max_response_bytes = 8 << 20;  // larger bodies count as malformed

  std::shared_ptr<LlmObserver> observer;  // optional
  std::uint64_t jitter_seed = 0;          // 0: seeded from std::random_device
};

// INVALID_ARGUMENT for a bad URL/config, NOT_FOUND / PERMISSION_DENIED for an unreadable key
// file. Never contacts the endpoint.
absl::StatusOr<std::unique_ptr<LlmBackend>> CreateOpenAiBackend(OpenAiConfig config);

// The URL a config posts to (without secrets); exposed for logs and tests.
std::string ChatCompletionsUrl(const OpenAiConfig& config);

}  // namespace ltlcg::llm
