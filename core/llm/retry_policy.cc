#include "core/llm/retry_policy.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <string>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"

namespace ltlcg::llm {

using std::chrono::milliseconds;

milliseconds BackoffCeiling(const RetryPolicy& policy, int retry) {
  const double base =
      static_cast<double>(std::max<std::int64_t>(0, policy.initial_backoff.count()));
  const double cap = static_cast<double>(std::max<std::int64_t>(0, policy.max_backoff.count()));
  const double growth = std::pow(std::max(1.0, policy.multiplier), std::max(0, retry - 1));
  // std::min before the cast: base * growth overflows int64 long before pow overflows double.
  return milliseconds(static_cast<std::int64_t>(std::min(cap, base * growth)));
}

milliseconds RetryDelay(const RetryPolicy& policy, int retry, double uniform01,
                        std::optional<milliseconds> retry_after) {
  const double u = std::clamp(uniform01, 0.0, 1.0);
  const milliseconds jittered(
      static_cast<std::int64_t>(static_cast<double>(BackoffCeiling(policy, retry).count()) * u));
  if (retry_after) return std::max(jittered, *retry_after);
  return jittered;
}

std::optional<milliseconds> ParseRetryAfter(std::string_view raw,
                                            std::chrono::system_clock::time_point now) {
  // Debian's absl has its own string_view type.
  const absl::string_view value =
      absl::StripAsciiWhitespace(absl::string_view(raw.data(), raw.size()));
  if (value.empty()) return std::nullopt;
  if (absl::ascii_isdigit(static_cast<unsigned char>(value.front()))) {
    double seconds = 0;
    if (!absl::SimpleAtod(value, &seconds) || !std::isfinite(seconds) || seconds < 0) {
      return std::nullopt;
    }
    seconds = std::min(seconds, 365.0 * 24 * 3600);  // keeps the conversion finite
    return milliseconds(static_cast<std::int64_t>(std::ceil(seconds * 1000)));
  }
  // IMF-fixdate, always GMT.
  std::tm tm{};
  const std::string text(value);
  const char* end = strptime(text.c_str(), "%a, %d %b %Y %H:%M:%S GMT", &tm);
  if (end == nullptr || *end != '\0') return std::nullopt;
  const std::time_t at = timegm(&tm);
  if (at == static_cast<std::time_t>(-1)) return std::nullopt;
  const auto delta = std::chrono::system_clock::from_time_t(at) - now;
  return std::max(milliseconds(0), std::chrono::ceil<milliseconds>(delta));
}

}  // namespace ltlcg::llm
