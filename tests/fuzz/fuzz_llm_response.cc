// Fuzzes the chat-completions response decoder, where bytes from an LLM endpoint (possibly a
// hostile proxy) first enter the process: it must never crash, throw or hang, and a decoded
// completion must survive the request encoder (which re-serialises model text).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/llm/chat_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view body(reinterpret_cast<const char*>(data), size);
  auto decoded = ltlcg::llm::DecodeChatCompletion(body);
  if (decoded.ok()) {
    if (decoded->prompt_tokens < 0 || decoded->completion_tokens < 0) __builtin_trap();
    ltlcg::llm::ChatRequest echo{.messages = {{"assistant", decoded->text}}};
    (void)ltlcg::llm::EncodeChatRequest("fuzz", echo);
  }
  (void)ltlcg::llm::ErrorBodyMessage(body, 64);
  return 0;
}
