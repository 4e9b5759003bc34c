#include "core/llm/chat_json.h"

#include <limits>

#include "absl/strings/str_cat.h"
#include "nlohmann/json.hpp"

namespace ltlcg::llm {
namespace {

using Json = nlohmann::json;

// Invalid UTF-8 in a model reply must not make dump() throw: replace it instead.
std::string Dump(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

int TokenCount(const Json& usage, const char* key) {
  auto it = usage.find(key);
  if (it == usage.end() || !it->is_number_integer()) return 0;
  const auto v = it->get<std::int64_t>();
  if (v < 0) return 0;
  return v > std::numeric_limits<int>::max() ? std::numeric_limits<int>::max()
                                             : static_cast<int>(v);
}

std::string Truncate(std::string_view s, std::size_t max_chars) {
  if (s.size() <= max_chars) return std::string(s);
  return std::string(s.substr(0, max_chars)) + "...";
}

}  // namespace

std::string EncodeChatRequest(std::string_view model, const ChatRequest& request) {
  Json messages = Json::array();
  for (const auto& m : request.messages) {
    messages.push_back({{"role", m.role}, {"content", m.content}});
  }
  Json body = {{"model", std::string(model)},
               {"messages", std::move(messages)},
               {"temperature", request.temperature},
               {"max_tokens", request.max_tokens}};
  return Dump(body);
}

absl::StatusOr<DecodedCompletion> DecodeChatCompletion(std::string_view body) {
  const Json j = Json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    return absl::InvalidArgumentError(
        absl::StrCat("response body is not JSON: ", Truncate(body, 120)));
  }
  if (!j.is_object()) return absl::InvalidArgumentError("response body is not a JSON object");
  auto choices = j.find("choices");
  if (choices == j.end() || !choices->is_array() || choices->empty()) {
    return absl::InvalidArgumentError("response has no choices");
  }
  const Json& choice = (*choices)[0];
  if (!choice.is_object()) return absl::InvalidArgumentError("choices[0] is not an object");
  auto message = choice.find("message");
  if (message == choice.end() || !message->is_object()) {
    return absl::InvalidArgumentError("choices[0] has no message object");
  }
  auto content = message->find("content");
  if (content == message->end() || !content->is_string()) {
    return absl::InvalidArgumentError("choices[0].message.content is not a string");
  }
  DecodedCompletion out;
  out.text = content->get<std::string>();
  auto finish = choice.find("finish_reason");
  if (finish != choice.end() && finish->is_string()) out.finish_reason = finish->get<std::string>();
  auto usage = j.find("usage");
  if (usage != j.end() && usage->is_object()) {
    out.prompt_tokens = TokenCount(*usage, "prompt_tokens");
    out.completion_tokens = TokenCount(*usage, "completion_tokens");
  }
  return out;
}

int EstimateTokens(std::string_view text) {
  const std::size_t tokens = (text.size() + 3) / 4;
  return tokens > static_cast<std::size_t>(std::numeric_limits<int>::max())
             ? std::numeric_limits<int>::max()
             : static_cast<int>(tokens);
}

std::string ErrorBodyMessage(std::string_view body, std::size_t max_chars) {
  const Json j = Json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (j.is_object()) {
    auto error = j.find("error");
    if (error != j.end()) {
      if (error->is_string()) return Truncate(error->get<std::string>(), max_chars);
      if (error->is_object()) {
        auto message = error->find("message");
        if (message != error->end() && message->is_string()) {
          return Truncate(message->get<std::string>(), max_chars);
        }
      }
    }
  }
  return Truncate(body, max_chars);
}

}  // namespace ltlcg::llm
