#include "core/llm/observer.h"

namespace ltlcg::llm {

LlmObserver::~LlmObserver() = default;

std::string_view OutcomeName(AttemptOutcome outcome) {
  switch (outcome) {
    case AttemptOutcome::kOk:
      return "ok";
    case AttemptOutcome::kHttp429:
      return "http_429";
    case AttemptOutcome::kHttp5xx:
      return "http_5xx";
    case AttemptOutcome::kHttp4xx:
      return "http_4xx";
    case AttemptOutcome::kTimeout:
      return "timeout";
    case AttemptOutcome::kConnect:
      return "connect";
    case AttemptOutcome::kMalformed:
      return "malformed";
    case AttemptOutcome::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

}  // namespace ltlcg::llm
