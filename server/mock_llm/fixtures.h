// The fixture logic of ltlcg-mock-llm, a TEST / OFFLINE-DEMO stand-in for an OpenAI-compatible
// chat-completions server (no model behind it: it replays canned replies).
//
// A fixture file is JSON lines: {"match":["substring",...],"responses":[...]}. A request
// matches a line when every substring occurs in its conversation (the message contents joined
// by '\n'); the first matching line in file order wins; the n-th request matching that line
// gets responses[n] (the last one repeats). A response is a string (the assistant's content)
// or an object: {"status":500}, {"status":429,"retry_after":1}, {"delay_ms":3000,"content":".."},
// {"malformed":true} (keys may be combined, e.g. a delayed 500). Blank lines are ignored.
// Matching is O(lines x total substring length x conversation length) in the worst case.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"

namespace ltlcg::mock_llm {

struct FixtureResponse {
  int status = 200;
  std::string content;                // the assistant's reply when status is 2xx
  std::optional<double> retry_after;  // seconds, sent as a Retry-After header
  int delay_ms = 0;                   // wait before answering
  bool malformed = false;             // answer 200 with a truncated, unparsable body
};

struct FixtureMatch {
  int line_number = 0;     // 1-based line in the fixture file
  int request_index = 0;   // 0-based: how many earlier requests matched this line
  int response_index = 0;  // which entry of "responses" answers (the last one repeats)
  FixtureResponse response;
};

class FixtureSet {
 public:
  // INVALID_ARGUMENT naming the line for malformed fixtures (unknown keys included, so that a
  // typo does not silently turn into a different reply).
  static absl::StatusOr<FixtureSet> Parse(std::string_view jsonl);
  static absl::StatusOr<FixtureSet> Load(const std::string& path);

  // The reply for a conversation, advancing that line's counter; nullopt when no line
  // matches. Thread-safe.
  std::optional<FixtureMatch> Match(std::string_view conversation);
  std::size_t size() const { return lines_.size(); }

 private:
  struct Line {
    int line_number;
    std::vector<std::string> match;
    std::vector<FixtureResponse> responses;
  };
  std::vector<Line> lines_;
  std::vector<int> hits_;  // per line, guarded by *mu_
  std::unique_ptr<std::mutex> mu_ = std::make_unique<std::mutex>();
};

// The text fixtures match against: every message's content (string, or the text parts of a
// content array) joined by '\n'. INVALID_ARGUMENT when `request` has no "messages" array.
absl::StatusOr<std::string> ConversationText(const nlohmann::json& request);

// Response bodies in the OpenAI format. Token usage is estimated from text length.
std::string CompletionBody(const std::string& content, const std::string& model,
                           std::string_view conversation, std::uint64_t id);
std::string ErrorBody(const std::string& message, const std::string& type);
std::string MalformedBody();

}  // namespace ltlcg::mock_llm
