// When to retry an LLM call and how long to sleep first: capped exponential back-off with
// "full jitter" (AWS architecture blog, 2015: sleep = U(0, min(cap, base * m^k))), which spreads
// the retries of many clients hit by the same outage, and never less than the server's
// Retry-After. All functions are pure and O(1) (ParseRetryAfter: O(length of the value)).
#pragma once

#include <chrono>
#include <optional>
#include <string_view>

namespace ltlcg::llm {

struct RetryPolicy {
  int max_attempts = 4;  // total HTTP attempts including the first; >= 1
  std::chrono::milliseconds initial_backoff{500};
  std::chrono::milliseconds max_backoff{8000};
  double multiplier = 2.0;
};

// Upper end of the jitter window before retry number `retry` (1 = first retry):
// min(max_backoff, initial_backoff * multiplier^(retry-1)).
std::chrono::milliseconds BackoffCeiling(const RetryPolicy& policy, int retry);

// The sleep before retry number `retry`: `uniform01` (in [0,1)) scales the jitter window;
// a Retry-After from the server is a lower bound.
std::chrono::milliseconds RetryDelay(const RetryPolicy& policy, int retry, double uniform01,
                                     std::optional<std::chrono::milliseconds> retry_after);

// Parses an HTTP Retry-After value (RFC 9110 10.2.3): delta-seconds ("2", also a decimal such
// as "1.5" that some proxies send) or an IMF-fixdate ("Sun, 06 Nov 1994 08:49:37 GMT"), which
// is converted relative to `now` (a past date yields 0). Garbage yields nullopt.
std::optional<std::chrono::milliseconds> ParseRetryAfter(std::string_view value,
                                                         std::chrono::system_clock::time_point now);

}  // namespace ltlcg::llm
