#include "server/mock_llm/fixtures.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/llm/chat_json.h"

namespace ltlcg::mock_llm {
namespace {

using Json = nlohmann::json;

absl::Status LineError(int line, const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat("fixtures line ", line, ": ", what));
}

absl::StatusOr<FixtureResponse> ParseResponse(const Json& j, int line) {
  FixtureResponse r;
  if (j.is_string()) {
    r.content = j.get<std::string>();
    return r;
  }
  if (!j.is_object()) return LineError(line, "a response must be a string or an object");
  bool has_content = false;
  for (const auto& [key, value] : j.items()) {
    if (key == "status") {
      if (!value.is_number_integer() || value.get<std::int64_t>() < 200 ||
          value.get<std::int64_t>() > 599) {
        return LineError(line, "\"status\" must be an HTTP status code (200..599)");
      }
      r.status = value.get<int>();
    } else if (key == "retry_after") {
      if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0) {
        return LineError(line, "\"retry_after\" must be a non-negative number of seconds");
      }
      r.retry_after = value.get<double>();
    } else if (key == "delay_ms") {
      if (!value.is_number_integer() || value.get<std::int64_t>() < 0 ||
          value.get<std::int64_t>() > 3600 * 1000) {
        return LineError(line, "\"delay_ms\" must be an integer in [0, 3600000]");
      }
      r.delay_ms = value.get<int>();
    } else if (key == "content") {
      if (!value.is_string()) return LineError(line, "\"content\" must be a string");
      r.content = value.get<std::string>();
      has_content = true;
    } else if (key == "malformed") {
      if (!value.is_boolean()) return LineError(line, "\"malformed\" must be true or false");
      r.malformed = value.get<bool>();
    } else {
      return LineError(line, absl::StrCat("unknown response key \"", key, "\""));
    }
  }
  if (r.status < 300 && !r.malformed && !has_content) {
    return LineError(line, "a successful response object needs \"content\"");
  }
  return r;
}

std::string Dump(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

}  // namespace

absl::StatusOr<FixtureSet> FixtureSet::Parse(std::string_view jsonl) {
  FixtureSet set;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= jsonl.size()) {
    std::size_t nl = jsonl.find('\n', pos);
    if (nl == std::string_view::npos) nl = jsonl.size();
    const std::string_view text = jsonl.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_number;
    if (text.find_first_not_of(" \t\r") == std::string_view::npos) continue;

    const Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object()) return LineError(line_number, "not a JSON object");
    for (const auto& [key, value] : j.items()) {
      if (key != "match" && key != "responses") {
        return LineError(line_number, absl::StrCat("unknown key \"", key, "\""));
      }
    }
    Line line{line_number, {}, {}};
    auto match = j.find("match");
    if (match == j.end() || !match->is_array()) {
      return LineError(line_number, "\"match\" must be an array of strings");
    }
    for (const auto& m : *match) {
      if (!m.is_string()) return LineError(line_number, "\"match\" must be an array of strings");
      line.match.push_back(m.get<std::string>());
    }
    auto responses = j.find("responses");
    if (responses == j.end() || !responses->is_array() || responses->empty()) {
      return LineError(line_number, "\"responses\" must be a non-empty array");
    }
    for (const auto& r : *responses) {
      auto parsed = ParseResponse(r, line_number);
      if (!parsed.ok()) return parsed.status();
      line.responses.push_back(*std::move(parsed));
    }
    set.lines_.push_back(std::move(line));
  }
  set.hits_.assign(set.lines_.size(), 0);
  return set;
}

absl::StatusOr<FixtureSet> FixtureSet::Load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read fixtures file ", path));
  std::ostringstream text;
  text << in.rdbuf();
  auto set = Parse(text.str());
  if (!set.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": ", set.status().message()));
  }
  return set;
}

std::optional<FixtureMatch> FixtureSet::Match(std::string_view conversation) {
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const Line& line = lines_[i];
    bool all = true;
    for (const auto& m : line.match) all = all && conversation.find(m) != std::string_view::npos;
    if (!all) continue;
    int n;
    {
      std::lock_guard<std::mutex> lock(*mu_);
      n = hits_[i]++;
    }
    FixtureMatch out;
    out.line_number = line.line_number;
    out.request_index = n;
    out.response_index = std::min<int>(n, static_cast<int>(line.responses.size()) - 1);
    out.response = line.responses[out.response_index];
    return out;
  }
  return std::nullopt;
}

absl::StatusOr<std::string> ConversationText(const nlohmann::json& request) {
  if (!request.is_object()) return absl::InvalidArgumentError("request body is not an object");
  auto messages = request.find("messages");
  if (messages == request.end() || !messages->is_array()) {
    return absl::InvalidArgumentError("request has no \"messages\" array");
  }
  std::string text;
  bool first = true;
  for (const auto& m : *messages) {
    if (!m.is_object()) return absl::InvalidArgumentError("a message is not an object");
    auto content = m.find("content");
    if (content == m.end() || content->is_null()) continue;
    if (!first) text += '\n';
    first = false;
    if (content->is_string()) {
      text += content->get<std::string>();
    } else if (content->is_array()) {  // [{"type":"text","text":"..."}, ...]
      for (const auto& part : *content) {
        if (part.is_object() && part.contains("text") && part["text"].is_string()) {
          text += part["text"].get<std::string>();
        }
      }
    } else {
      return absl::InvalidArgumentError("a message content is neither a string nor an array");
    }
  }
  return text;
}

std::string CompletionBody(const std::string& content, const std::string& model,
                           std::string_view conversation, std::uint64_t id) {
  const int prompt = llm::EstimateTokens(conversation);
  const int completion = llm::EstimateTokens(content);
  const auto created = std::chrono::duration_cast<std::chrono::seconds>(
                           std::chrono::system_clock::now().time_since_epoch())
                           .count();
  const Json body = {
      {"id", absl::StrCat("chatcmpl-mock-", id)},
      {"object", "chat.completion"},
      {"created", created},
      {"model", model},
      {"system_fingerprint", "ltlcg-mock-llm"},
      {"choices", Json::array({{{"index", 0},
                                {"message", {{"role", "assistant"}, {"content", content}}},
                                {"logprobs", nullptr},
                                {"finish_reason", "stop"}}})},
      {"usage",
       {{"prompt_tokens", prompt},
        {"completion_tokens", completion},
        {"total_tokens", prompt + completion}}}};
  return Dump(body);
}

std::string ErrorBody(const std::string& message, const std::string& type) {
  return Dump(
      {{"error", {{"message", message}, {"type", type}, {"param", nullptr}, {"code", nullptr}}}});
}

std::string MalformedBody() {
  // A body cut off mid-stream, as a crashing proxy would deliver it.
  return R"({"id":"chatcmpl-mock-malformed","object":"chat.completion","choices":[{"index":0,"mess)";
}

}  // namespace ltlcg::mock_llm
