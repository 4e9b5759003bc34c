#include "core/llm/openai_backend.h"

#include <curl/curl.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <mutex>
#include <random>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "core/llm/chat_json.h"

namespace ltlcg::llm {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// A transfer or a back-off sleep sleeps until its data, its deadline or a cancel (which
// wakes it through a CancelToken::Subscription); this bounds each sleep anyway, as a safety
// net. Waking every 20 ms instead cost 100 waiting calls 5,000 poll(2) calls a second.
constexpr milliseconds kMaxSleep{1000};

double MsSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// curl_global_init is not guaranteed thread-safe, so it runs once, before the first handle.
absl::Status EnsureCurlInitialized() {
  static const CURLcode code = curl_global_init(CURL_GLOBAL_ALL);
  if (code != CURLE_OK) {
    return absl::InternalError(absl::StrCat("curl_global_init: ", curl_easy_strerror(code)));
  }
  return absl::OkStatus();
}

// What one HTTP exchange produced, before classification.
struct HttpResult {
  CURLcode curl = CURLE_OK;
  std::string curl_error;
  long status = 0;
  std::string body;
  std::string retry_after, retry_after_ms;  // header values of the final response
  bool body_too_large = false;
  bool cancelled = false;
};

struct Receiver {
  HttpResult* result;
  std::size_t max_bytes;
};

size_t OnBody(char* data, size_t size, size_t nmemb, void* user) {
  auto* r = static_cast<Receiver*>(user);
  const size_t n = size * nmemb;
  if (r->result->body.size() + n > r->max_bytes) {
    r->result->body_too_large = true;
    return 0;  // aborts the transfer with CURLE_WRITE_ERROR
  }
  r->result->body.append(data, n);
  return n;
}

size_t OnHeader(char* data, size_t size, size_t nmemb, void* user) {
  auto* r = static_cast<HttpResult*>(user);
  const size_t n = size * nmemb;
  const absl::string_view line(data, n);  // Debian's absl has its own string_view
  if (absl::StartsWith(line, "HTTP/")) {  // a new response (after 100-continue or a redirect)
    r->retry_after.clear();
    r->retry_after_ms.clear();
    return n;
  }
  const auto colon = line.find(':');
  if (colon == absl::string_view::npos) return n;
  const absl::string_view name = absl::StripAsciiWhitespace(line.substr(0, colon));
  const absl::string_view value = absl::StripAsciiWhitespace(line.substr(colon + 1));
  if (absl::EqualsIgnoreCase(name, "retry-after")) r->retry_after = std::string(value);
  if (absl::EqualsIgnoreCase(name, "retry-after-ms")) r->retry_after_ms = std::string(value);
  return n;
}

// The classification of one attempt.
struct Verdict {
  AttemptOutcome outcome;
  bool retryable;
  absl::Status error;  // non-OK unless outcome == kOk
  std::optional<milliseconds> retry_after;
};

absl::Status HttpStatusError(long status, const std::string& message) {
  switch (status) {
    case 401:
      return absl::UnauthenticatedError(message);
    case 403:
      return absl::PermissionDeniedError(message);
    case 404:
      return absl::NotFoundError(message);
    case 429:
      return absl::ResourceExhaustedError(message);
    default:
      if (status >= 500) return absl::UnavailableError(message);
      return absl::InvalidArgumentError(message);
  }
}

class OpenAiBackend final : public LlmBackend {
 public:
  OpenAiBackend(OpenAiConfig config, std::string url, std::string key)
      : config_(std::move(config)),
        url_(std::move(url)),
        key_(std::move(key)),
        rng_(config_.jitter_seed != 0 ? config_.jitter_seed : std::random_device{}()) {}

  std::string model() const override { return config_.model; }

  absl::StatusOr<Completion> Complete(const ChatRequest& request,
                                      const CancelToken& cancel) override {
    const auto start = Clock::now();
    int attempts = 0;
    auto result = Run(request, cancel, start, &attempts);
    if (config_.observer) {
      CallReport report{.model = config_.model,
                        .status = result.ok() ? absl::OkStatus() : result.status(),
                        .attempts = attempts,
                        .latency_ms = MsSince(start)};
      if (result.ok()) {
        report.prompt_tokens = result->prompt_tokens;
        report.completion_tokens = result->completion_tokens;
      }
      config_.observer->OnCall(report);
    }
    return result;
  }

 private:
  // The retry loop; *attempts counts the HTTP attempts made.
  absl::StatusOr<Completion> Run(const ChatRequest& request, const CancelToken& cancel,
                                 Clock::time_point start, int* attempts) {
    ChatRequest effective = request;
    if (config_.temperature) effective.temperature = *config_.temperature;
    if (config_.max_tokens) effective.max_tokens = *config_.max_tokens;
    const std::string body = EncodeChatRequest(config_.model, effective);
    const auto deadline = std::min(cancel.deadline(), start + config_.total_timeout);
    const int max_attempts = std::max(1, config_.retry.max_attempts);

    absl::Status last_error;
    for (int attempt = 1;; ++attempt) {
      if (cancel.cancelled()) return Redact(absl::CancelledError("LLM call cancelled"));
      const auto now = Clock::now();
      if (now >= deadline) {
        return Redact(absl::DeadlineExceededError(absl::StrCat("LLM call deadline exceeded after ",
                                                               attempt - 1, " attempt(s)",
                                                               LastErrorSuffix(last_error))));
      }
      const milliseconds timeout = std::max(
          milliseconds(1),
          std::min(config_.attempt_timeout, std::chrono::ceil<milliseconds>(deadline - now)));
      *attempts = attempt;
      const auto attempt_start = Clock::now();
      const HttpResult http = Post(body, timeout, cancel);
      const double attempt_ms = MsSince(attempt_start);
      // A curl timeout is the caller's deadline only when that deadline has come (a connect
      // timeout well before it is an ordinary, retryable timeout).
      const bool deadline_reached = Clock::now() + milliseconds(10) >= deadline;
      DecodedCompletion decoded;
      const Verdict verdict = Classify(http, deadline_reached, &decoded);

      AttemptReport report{.model = config_.model,
                           .attempt = attempt,
                           .outcome = verdict.outcome,
                           .http_status = static_cast<int>(http.status),
                           .latency_ms = attempt_ms};
      if (verdict.outcome == AttemptOutcome::kOk) {
        Report(report);
        Completion c;
        c.text = std::move(decoded.text);
        c.prompt_tokens = decoded.prompt_tokens;
        c.completion_tokens = decoded.completion_tokens;
        c.latency_ms = MsSince(start);
        c.attempts = attempt;
        return c;
      }
      last_error = verdict.error;
      if (!verdict.retryable) {
        Report(report);
        return Redact(Annotate(verdict.error, attempt));
      }
      if (attempt >= max_attempts) {
        Report(report);
        return Redact(Exhausted(verdict, attempt, ""));
      }
      const milliseconds delay =
          RetryDelay(config_.retry, attempt, Uniform01(), verdict.retry_after);
      if (Clock::now() + delay >= deadline) {
        Report(report);
        return Redact(Exhausted(verdict, attempt, "; no time left before the deadline to retry"));
      }
      report.will_retry = true;
      report.backoff = delay;
      Report(report);
      if (!cancel.SleepUntil(Clock::now() + delay)) {
        return Redact(absl::CancelledError("LLM call cancelled during retry back-off"));
      }
    }
  }

  HttpResult Post(const std::string& body, milliseconds timeout, const CancelToken& cancel) const {
    HttpResult result;
    Receiver receiver{&result, config_.max_response_bytes};
    char error_buffer[CURL_ERROR_SIZE] = {0};
    std::unique_ptr<CURL, decltype(&curl_easy_cleanup)> easy(curl_easy_init(), &curl_easy_cleanup);
    std::unique_ptr<CURLM, decltype(&curl_multi_cleanup)> multi(curl_multi_init(),
                                                                &curl_multi_cleanup);
    if (!easy || !multi) {
      result.curl = CURLE_OUT_OF_MEMORY;
      result.curl_error = "cannot create curl handles";
      return result;
    }
    curl_slist* headers = nullptr;
    headers = curl_slist_append(headers, "Content-Type: application/json");
    headers = curl_slist_append(headers, "Accept: application/json");
    headers = curl_slist_append(headers, "Expect:");  // no 100-continue round trip
    if (!key_.empty()) {
      const std::string auth = config_.azure ? absl::StrCat("api-key: ", key_)
                                             : absl::StrCat("Authorization: Bearer ", key_);
      headers = curl_slist_append(headers, auth.c_str());
    }
    std::unique_ptr<curl_slist, decltype(&curl_slist_free_all)> header_guard(headers,
                                                                             &curl_slist_free_all);
    CURL* h = easy.get();
    curl_easy_setopt(h, CURLOPT_URL, url_.c_str());
    curl_easy_setopt(h, CURLOPT_POST, 1L);
    curl_easy_setopt(h, CURLOPT_POSTFIELDS, body.data());
    curl_easy_setopt(h, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
    curl_easy_setopt(h, CURLOPT_HTTPHEADER, headers);
    curl_easy_setopt(h, CURLOPT_WRITEFUNCTION, &OnBody);
    curl_easy_setopt(h, CURLOPT_WRITEDATA, &receiver);
    curl_easy_setopt(h, CURLOPT_HEADERFUNCTION, &OnHeader);
    curl_easy_setopt(h, CURLOPT_HEADERDATA, &result);
    curl_easy_setopt(h, CURLOPT_ERRORBUFFER, error_buffer);
    curl_easy_setopt(h, CURLOPT_NOSIGNAL, 1L);  // signals and threads do not mix
    curl_easy_setopt(h, CURLOPT_CONNECTTIMEOUT_MS,
                     static_cast<long>(std::min(config_.connect_timeout, timeout).count()));
    curl_easy_setopt(h, CURLOPT_TIMEOUT_MS, static_cast<long>(timeout.count()));
    curl_easy_setopt(h, CURLOPT_USERAGENT, "ltlcodegen/0.1");
    curl_easy_setopt(h, CURLOPT_ACCEPT_ENCODING, "");  // whatever curl can decompress

    // The multi interface lets a cancel wake this thread at once (curl_multi_wakeup); the
    // easy interface would only call back about once a second on a silent connection. curl
    // shortens each poll to its own timers (CURLOPT_TIMEOUT_MS carries the deadline).
    curl_multi_add_handle(multi.get(), h);
    CURLM* m = multi.get();
    const CancelToken::Subscription wake_on_cancel(cancel, [m] { curl_multi_wakeup(m); });
    for (;;) {
      int running = 0;
      if (curl_multi_perform(m, &running) != CURLM_OK) break;
      if (running == 0) break;
      if (cancel.cancelled()) {
        result.cancelled = true;
        break;
      }
      curl_multi_poll(m, nullptr, 0, static_cast<int>(kMaxSleep.count()), nullptr);
    }
    int pending = 0;
    bool finished = false;
    while (CURLMsg* msg = curl_multi_info_read(multi.get(), &pending)) {
      if (msg->msg == CURLMSG_DONE && msg->easy_handle == h) {
        result.curl = msg->data.result;
        finished = true;
      }
    }
    if (!finished && !result.cancelled) result.curl = CURLE_RECV_ERROR;
    curl_easy_getinfo(h, CURLINFO_RESPONSE_CODE, &result.status);
    result.curl_error = error_buffer[0] != '\0' ? error_buffer : curl_easy_strerror(result.curl);
    curl_multi_remove_handle(multi.get(), h);
    return result;
  }

  Verdict Classify(const HttpResult& http, bool deadline_reached, DecodedCompletion* out) const {
    if (http.cancelled) {
      return {AttemptOutcome::kCancelled, false, absl::CancelledError("LLM call cancelled"), {}};
    }
    if (http.body_too_large) {
      return {AttemptOutcome::kMalformed,
              true,
              absl::UnavailableError(
                  absl::StrCat("response body larger than ", config_.max_response_bytes, " bytes")),
              {}};
    }
    if (http.curl == CURLE_OPERATION_TIMEDOUT) {
      if (deadline_reached) {
        return {AttemptOutcome::kTimeout,
                false,
                absl::DeadlineExceededError("LLM call deadline exceeded while waiting for "
                                            "the endpoint"),
                {}};
      }
      return {AttemptOutcome::kTimeout,
              true,
              absl::UnavailableError(absl::StrCat("timeout: ", http.curl_error)),
              {}};
    }
    if (http.curl != CURLE_OK) {
      return {AttemptOutcome::kConnect,
              true,
              absl::UnavailableError(absl::StrCat("cannot reach ", url_, ": ", http.curl_error)),
              {}};
    }
    const long s = http.status;
    if (s >= 200 && s < 300) {
      auto decoded = DecodeChatCompletion(http.body);
      if (!decoded.ok()) {
        return {AttemptOutcome::kMalformed,
                true,
                absl::UnavailableError(absl::StrCat("malformed response (HTTP ", s,
                                                    "): ", decoded.status().message())),
                {}};
      }
      *out = *std::move(decoded);
      return {AttemptOutcome::kOk, false, absl::OkStatus(), {}};
    }
    const std::string message = absl::StrCat("HTTP ", s, ": ", ErrorBodyMessage(http.body));
    if (s == 429) {
      return {AttemptOutcome::kHttp429, true, absl::ResourceExhaustedError(message),
              RetryAfter(http)};
    }
    if (s >= 500) {
      return {AttemptOutcome::kHttp5xx, true, absl::UnavailableError(message), RetryAfter(http)};
    }
    if (s == 408) return {AttemptOutcome::kTimeout, true, absl::UnavailableError(message), {}};
    return {AttemptOutcome::kHttp4xx, false, HttpStatusError(s, message), {}};
  }

  static std::optional<milliseconds> RetryAfter(const HttpResult& http) {
    // retry-after-ms (OpenAI, Azure) is the more precise of the two.
    double ms = 0;
    if (absl::SimpleAtod(http.retry_after_ms, &ms) && ms >= 0 && ms < 1e9) {
      return milliseconds(static_cast<std::int64_t>(std::ceil(ms)));
    }
    if (http.retry_after.empty()) return std::nullopt;
    return ParseRetryAfter(http.retry_after, std::chrono::system_clock::now());
  }

  absl::Status Exhausted(const Verdict& v, int attempts, const char* why) const {
    const std::string message =
        absl::StrCat("LLM endpoint ", url_, " failed after ", attempts, " attempt(s)", why,
                     "; last error: ", v.error.message());
    if (v.outcome == AttemptOutcome::kHttp429) return absl::ResourceExhaustedError(message);
    return absl::UnavailableError(message);
  }

  absl::Status Annotate(const absl::Status& s, int attempts) const {
    if (s.code() == absl::StatusCode::kCancelled ||
        s.code() == absl::StatusCode::kDeadlineExceeded) {
      return absl::Status(s.code(), absl::StrCat(s.message(), " (attempt ", attempts, ")"));
    }
    return absl::Status(s.code(), absl::StrCat("LLM endpoint ", url_, " (model ", config_.model,
                                               "): ", s.message()));
  }

  static std::string LastErrorSuffix(const absl::Status& last) {
    if (last.ok()) return "";
    return absl::StrCat("; last error: ", last.message());
  }

  // Error texts may echo request data; the key must never reach a log through them.
  absl::Status Redact(const absl::Status& s) const {
    if (key_.size() < 4 || !absl::StrContains(s.message(), key_)) return s;
    return absl::Status(s.code(), absl::StrReplaceAll(s.message(), {{key_, "[redacted]"}}));
  }

  void Report(const AttemptReport& r) const {
    if (config_.observer) config_.observer->OnAttempt(r);
  }

  double Uniform01() {
    std::lock_guard<std::mutex> lock(rng_mu_);
    return std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
  }

  const OpenAiConfig config_;
  const std::string url_;
  const std::string key_;
  std::mutex rng_mu_;
  std::mt19937_64 rng_;
};

absl::StatusOr<std::string> ResolveKey(const OpenAiConfig& config) {
  std::string key = config.api_key;
  if (key.empty() && !config.api_key_file.empty()) {
    std::ifstream in(config.api_key_file);
    if (!in) {
      return absl::NotFoundError(
          absl::StrCat("cannot read the API key file ", config.api_key_file));
    }
    std::getline(in, key);
  }
  if (key.empty() && !config.api_key_env.empty()) {
    if (const char* env = std::getenv(config.api_key_env.c_str())) key = env;
  }
  key = std::string(absl::StripAsciiWhitespace(key));
  for (unsigned char c : key) {
    // A control character would let the key inject HTTP headers.
    if (c < 0x20 || c == 0x7f) {
      return absl::InvalidArgumentError("the API key contains control characters");
    }
  }
  return key;
}

}  // namespace

std::string ChatCompletionsUrl(const OpenAiConfig& config) {
  std::string base = config.base_url;
  while (!base.empty() && base.back() == '/') base.pop_back();
  if (config.azure) {
    return absl::StrCat(base, "/openai/deployments/", config.model,
                        "/chat/completions?api-version=", config.azure_api_version);
  }
  return absl::StrCat(base, "/chat/completions");
}

absl::StatusOr<std::unique_ptr<LlmBackend>> CreateOpenAiBackend(OpenAiConfig config) {
  if (auto s = EnsureCurlInitialized(); !s.ok()) return s;
  if (!absl::StartsWith(config.base_url, "http://") &&
      !absl::StartsWith(config.base_url, "https://")) {
    return absl::InvalidArgumentError(absl::StrCat(
        "LLM base URL must start with http:// or https://, got '", config.base_url, "'"));
  }
  for (unsigned char c : config.base_url + config.model) {
    if (c <= 0x20 || c == 0x7f) {
      return absl::InvalidArgumentError("LLM base URL and model must not contain spaces");
    }
  }
  if (config.model.empty()) return absl::InvalidArgumentError("LLM model name is empty");
  if (config.retry.max_attempts < 1) {
    return absl::InvalidArgumentError("retry.max_attempts must be at least 1");
  }
  if (config.attempt_timeout <= milliseconds(0) || config.total_timeout <= milliseconds(0) ||
      config.connect_timeout <= milliseconds(0)) {
    return absl::InvalidArgumentError("LLM timeouts must be positive");
  }
  constexpr auto kMaxTimeout = std::chrono::hours(24);  // keeps deadline arithmetic finite
  if (config.attempt_timeout > kMaxTimeout || config.total_timeout > kMaxTimeout ||
      config.connect_timeout > kMaxTimeout) {
    return absl::InvalidArgumentError("LLM timeouts must not exceed 24 hours");
  }
  auto key = ResolveKey(config);
  if (!key.ok()) return key.status();
  std::string url = ChatCompletionsUrl(config);
  return std::make_unique<OpenAiBackend>(std::move(config), std::move(url), *std::move(key));
}

}  // namespace ltlcg::llm
