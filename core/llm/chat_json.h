// The OpenAI chat-completions wire format: request body encoding and response body decoding.
// The decoder is the boundary where outside data enters, so it accepts any bytes (fuzzed by
// tests/fuzz/fuzz_llm_response.cc) and reports anything unexpected as INVALID_ARGUMENT, never
// by throwing. Both are O(size of the body).
#pragma once

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/llm/backend.h"

namespace ltlcg::llm {

// {"model":..., "messages":[{"role","content"}...], "temperature":..., "max_tokens":...}.
std::string EncodeChatRequest(std::string_view model, const ChatRequest& request);

struct DecodedCompletion {
  std::string text;                              // choices[0].message.content
  std::string finish_reason;                     // choices[0].finish_reason, "" when absent
  int prompt_tokens = 0, completion_tokens = 0;  // usage; 0 when the server omits it
};

// Decodes a 2xx chat-completions body. Fails when it is not JSON, has no choices, or
// choices[0].message.content is not a string.
absl::StatusOr<DecodedCompletion> DecodeChatCompletion(std::string_view body);

// A rough token count for servers that do not report usage and for fakes: ceil(bytes / 4),
// the usual rule of thumb for English text with BPE tokenizers.
int EstimateTokens(std::string_view text);

// A short human-readable reason from an error body: error.message of the OpenAI error
// envelope ({"error":{"message":...}}), else the body itself, truncated to `max_chars`.
std::string ErrorBodyMessage(std::string_view body, std::size_t max_chars = 300);

}  // namespace ltlcg::llm
