// OpenAiBackend over real HTTP against ltlcg-mock-llm on a loopback port: success, every
// retryable fault, deadlines, cancellation, and what the mock logs. Each test uses its own
// fixture line (a unique "case-..." token), so tests do not share response counters.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/llm/chat_json.h"
#include "core/llm/openai_backend.h"
#include "nlohmann/json.hpp"
#include "tests/integration/support/process.h"

namespace ltlcg::llm {
namespace {

using Clock = std::chrono::steady_clock;
using Json = nlohmann::json;
using ltlcg::testing::Process;
using std::chrono::milliseconds;

constexpr char kFixtures[] = R"({"match":["case-success"],"responses":["hello from the mock"]}
{"match":["case-500-then-ok"],"responses":[{"status":500},"recovered"]}
{"match":["case-429"],"responses":[{"status":429,"retry_after":1},"after the rate limit"]}
{"match":["case-always-500"],"responses":[{"status":500}]}
{"match":["case-always-429"],"responses":[{"status":429,"retry_after":0}]}
{"match":["case-slow"],"responses":[{"delay_ms":5000,"content":"too late"}]}
{"match":["case-cancel"],"responses":[{"delay_ms":10000,"content":"never seen"}]}
{"match":["case-always-malformed"],"responses":[{"malformed":true}]}
{"match":["case-malformed-then-ok"],"responses":[{"malformed":true},"clean now"]}
{"match":["case-attempt-timeout"],"responses":[{"delay_ms":2000,"content":"slow"},"fast"]}
{"match":["case-concurrent"],"responses":[{"delay_ms":1000,"content":"slow but parallel"}]}
{"match":["case-azure"],"responses":["azure says hi"]}
{"match":["case-key"],"responses":["keyed"]}
)";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class RecordingObserver : public LlmObserver {
 public:
  void OnAttempt(const AttemptReport& r) override {
    std::lock_guard<std::mutex> lock(mu_);
    attempts_.push_back(r);
  }
  void OnCall(const CallReport& r) override {
    std::lock_guard<std::mutex> lock(mu_);
    calls_.push_back(r);
  }
  std::vector<std::string> Outcomes() {
    std::lock_guard<std::mutex> lock(mu_);
    std::vector<std::string> out;
    for (const auto& a : attempts_) out.emplace_back(OutcomeName(a.outcome));
    return out;
  }
  std::vector<AttemptReport> attempts() {
    std::lock_guard<std::mutex> lock(mu_);
    return attempts_;
  }
  std::vector<CallReport> calls() {
    std::lock_guard<std::mutex> lock(mu_);
    return calls_;
  }

 private:
  std::mutex mu_;
  std::vector<AttemptReport> attempts_;
  std::vector<CallReport> calls_;
};

class LlmHttpTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(::testing::TempDir() + "/ltlcg_llm_http_" + std::to_string(getpid()));
    std::filesystem::create_directories(*dir_);
    std::ofstream(*dir_ + "/fixtures.jsonl") << kFixtures;
    auto p =
        Process::Start({.args = {std::string(LTLCG_BIN_DIR) + "/ltlcg-mock-llm", "--port", "0",
                                 "--fixtures", *dir_ + "/fixtures.jsonl", "--log", LogPath()}});
    ASSERT_TRUE(p.ok()) << p.status();
    mock_ = p->release();
    auto port = mock_->WaitForListeningPort(std::chrono::seconds(10));
    ASSERT_TRUE(port.ok()) << port.status();
    port_ = *port;
  }
  static void TearDownTestSuite() {
    delete mock_;
    mock_ = nullptr;
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  void SetUp() override { ASSERT_NE(mock_, nullptr) << "the mock did not start"; }

  static std::string LogPath() { return *dir_ + "/requests.jsonl"; }
  static std::string BaseUrl() { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }

  // Fast back-off so the retry tests stay short; no key unless a test sets one.
  OpenAiConfig Config() {
    OpenAiConfig c;
    c.base_url = BaseUrl();
    c.model = "mock-model";
    c.api_key_env = "";
    c.retry = RetryPolicy{.max_attempts = 3,
                          .initial_backoff = milliseconds(20),
                          .max_backoff = milliseconds(100),
                          .multiplier = 2.0};
    c.attempt_timeout = std::chrono::seconds(20);
    c.total_timeout = std::chrono::seconds(30);
    c.observer = observer_;
    c.jitter_seed = 1234;
    return c;
  }
  std::unique_ptr<LlmBackend> Backend(const OpenAiConfig& c) {
    auto b = CreateOpenAiBackend(c);
    EXPECT_TRUE(b.ok()) << b.status();
    return b.ok() ? *std::move(b) : nullptr;
  }
  static ChatRequest Ask(const std::string& token) {
    return ChatRequest{.messages = {{"system", "You translate instructions to LTL."},
                                    {"user", "Instruction (" + token + "): go to the chair"}},
                       .temperature = 0.2,
                       .max_tokens = 128};
  }
  // Log entries whose request mentions `token`.
  static std::vector<Json> LogEntries(const std::string& token) {
    std::vector<Json> out;
    std::istringstream lines(ReadFile(LogPath()));
    for (std::string line; std::getline(lines, line);) {
      if (line.find(token) != std::string::npos) out.push_back(Json::parse(line));
    }
    return out;
  }
  static double MsSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  }

  std::shared_ptr<RecordingObserver> observer_ = std::make_shared<RecordingObserver>();
  static inline Process* mock_ = nullptr;
  static inline int port_ = 0;
  static inline std::string* dir_ = nullptr;
};

TEST_F(LlmHttpTest, SuccessReportsTextAndUsage) {
  auto b = Backend(Config());
  auto r = b->Complete(Ask("case-success"), {});
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->text, "hello from the mock");
  EXPECT_EQ(r->attempts, 1);
  EXPECT_GT(r->prompt_tokens, 5);
  EXPECT_EQ(r->completion_tokens, EstimateTokens("hello from the mock"));
  EXPECT_GT(r->latency_ms, 0);
  EXPECT_EQ(observer_->Outcomes(), std::vector<std::string>{"ok"});
  ASSERT_EQ(observer_->calls().size(), 1u);
  EXPECT_TRUE(observer_->calls()[0].status.ok());

  // The log shows exactly what was sent.
  const auto entries = LogEntries("case-success");
  ASSERT_EQ(entries.size(), 1u);
  const Json& req = entries[0]["request"];
  EXPECT_EQ(req["model"], "mock-model");
  EXPECT_EQ(req["max_tokens"], 128);
  EXPECT_DOUBLE_EQ(req["temperature"].get<double>(), 0.2);
  ASSERT_EQ(req["messages"].size(), 2u);
  EXPECT_EQ(req["messages"][0]["role"], "system");
  EXPECT_EQ(entries[0]["status"], 200);
  EXPECT_EQ(entries[0]["auth"], "none");
  EXPECT_EQ(entries[0]["fixture_line"], 1);
}

TEST_F(LlmHttpTest, ServerErrorIsRetriedThenSucceeds) {
  auto b = Backend(Config());
  auto r = b->Complete(Ask("case-500-then-ok"), {});
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->text, "recovered");
  EXPECT_EQ(r->attempts, 2);
  EXPECT_EQ(observer_->Outcomes(), (std::vector<std::string>{"http_5xx", "ok"}));
  EXPECT_TRUE(observer_->attempts()[0].will_retry);
  EXPECT_EQ(observer_->attempts()[0].http_status, 500);
  EXPECT_EQ(LogEntries("case-500-then-ok").size(), 2u);
}

TEST_F(LlmHttpTest, RateLimitHonoursRetryAfter) {
  auto b = Backend(Config());
  const auto start = Clock::now();
  auto r = b->Complete(Ask("case-429"), {});
  const double elapsed = MsSince(start);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->text, "after the rate limit");
  EXPECT_EQ(r->attempts, 2);
  EXPECT_GE(elapsed, 1000.0);  // Retry-After: 1, although the jitter window is <= 20 ms
  ASSERT_EQ(observer_->attempts().size(), 2u);
  EXPECT_EQ(OutcomeName(observer_->attempts()[0].outcome), "http_429");
  EXPECT_GE(observer_->attempts()[0].backoff, milliseconds(1000));
  // The two requests reached the mock at least a second apart.
  const auto entries = LogEntries("case-429");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_GE(entries[1]["time_ms"].get<std::int64_t>() - entries[0]["time_ms"].get<std::int64_t>(),
            1000);
}

TEST_F(LlmHttpTest, EndlessServerErrorsBecomeUnavailableAfterBoundedAttempts) {
  auto b = Backend(Config());
  auto r = b->Complete(Ask("case-always-500"), {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), absl::StatusCode::kUnavailable);
  EXPECT_NE(r.status().message().find("3 attempt(s)"), std::string::npos) << r.status();
  EXPECT_NE(r.status().message().find("HTTP 500"), std::string::npos) << r.status();
  EXPECT_EQ(observer_->Outcomes(), (std::vector<std::string>{"http_5xx", "http_5xx", "http_5xx"}));
  EXPECT_FALSE(observer_->attempts().back().will_retry);
  EXPECT_EQ(LogEntries("case-always-500").size(), 3u);
  ASSERT_EQ(observer_->calls().size(), 1u);
  EXPECT_EQ(observer_->calls()[0].attempts, 3);
  EXPECT_EQ(observer_->calls()[0].status.code(), absl::StatusCode::kUnavailable);
}

TEST_F(LlmHttpTest, EndlessRateLimitBecomesResourceExhausted) {
  auto b = Backend(Config());
  auto r = b->Complete(Ask("case-always-429"), {});
  EXPECT_EQ(r.status().code(), absl::StatusCode::kResourceExhausted) << r.status();
  EXPECT_EQ(observer_->Outcomes(), (std::vector<std::string>{"http_429", "http_429", "http_429"}));
}

TEST_F(LlmHttpTest, SlowReplyPastTheDeadlineFailsPromptly) {
  auto b = Backend(Config());
  const auto start = Clock::now();
  auto r = b->Complete(Ask("case-slow"), CancelToken::WithDeadline(start + milliseconds(300)));
  const double elapsed = MsSince(start);
  EXPECT_EQ(r.status().code(), absl::StatusCode::kDeadlineExceeded) << r.status();
  EXPECT_GE(elapsed, 290.0);
  EXPECT_LT(elapsed, 3000.0);  // not the mock's 5 s
  EXPECT_EQ(observer_->Outcomes(), std::vector<std::string>{"timeout"});
  EXPECT_FALSE(observer_->attempts()[0].will_retry);
}

TEST_F(LlmHttpTest, ExpiredDeadlineMakesNoRequest) {
  auto b = Backend(Config());
  auto r = b->Complete(Ask("case-success-expired"),
                       CancelToken::WithDeadline(Clock::now() - milliseconds(1)));
  EXPECT_EQ(r.status().code(), absl::StatusCode::kDeadlineExceeded);
  EXPECT_TRUE(observer_->Outcomes().empty());
  EXPECT_TRUE(LogEntries("case-success-expired").empty());
}

TEST_F(LlmHttpTest, CancellationMidCallReturnsPromptly) {
  auto b = Backend(Config());
  CancelToken cancel;
  std::thread canceller([cancel] {
    std::this_thread::sleep_for(milliseconds(200));
    cancel.Cancel();
  });
  const auto start = Clock::now();
  auto r = b->Complete(Ask("case-cancel"), cancel);
  const double elapsed = MsSince(start);
  canceller.join();
  EXPECT_EQ(r.status().code(), absl::StatusCode::kCancelled) << r.status();
  EXPECT_LT(elapsed, 3000.0);  // not the mock's 10 s
  EXPECT_EQ(observer_->Outcomes(), std::vector<std::string>{"cancelled"});
}

TEST_F(LlmHttpTest, MalformedBodiesAreRetriedThenFail) {
  auto b = Backend(Config());
  auto r = b->Complete(Ask("case-always-malformed"), {});
  EXPECT_EQ(r.status().code(), absl::StatusCode::kUnavailable) << r.status();
  EXPECT_NE(r.status().message().find("malformed"), std::string::npos) << r.status();
  EXPECT_EQ(observer_->Outcomes(),
            (std::vector<std::string>{"malformed", "malformed", "malformed"}));
  EXPECT_EQ(LogEntries("case-always-malformed").size(), 3u);
}

TEST_F(LlmHttpTest, MalformedBodyThenGoodOne) {
  auto b = Backend(Config());
  auto r = b->Complete(Ask("case-malformed-then-ok"), {});
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->text, "clean now");
  EXPECT_EQ(r->attempts, 2);
}

TEST_F(LlmHttpTest, AttemptTimeoutIsRetried) {
  OpenAiConfig c = Config();
  c.attempt_timeout = milliseconds(300);
  auto b = Backend(c);
  auto r = b->Complete(Ask("case-attempt-timeout"), {});
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->text, "fast");
  EXPECT_EQ(observer_->Outcomes(), (std::vector<std::string>{"timeout", "ok"}));
}

TEST_F(LlmHttpTest, ConnectionRefusedIsUnavailable) {
  auto port = ltlcg::testing::PickFreePort();
  ASSERT_TRUE(port.ok());
  OpenAiConfig c = Config();
  c.base_url = "http://127.0.0.1:" + std::to_string(*port) + "/v1";
  auto b = Backend(c);
  auto r = b->Complete(Ask("case-refused"), {});
  EXPECT_EQ(r.status().code(), absl::StatusCode::kUnavailable) << r.status();
  EXPECT_NE(r.status().message().find("cannot reach"), std::string::npos) << r.status();
  EXPECT_EQ(observer_->Outcomes(), (std::vector<std::string>{"connect", "connect", "connect"}));
}

TEST_F(LlmHttpTest, NoMatchingFixtureIsAClearNotFound) {
  auto b = Backend(Config());
  auto r = b->Complete(Ask("case-nothing-matches-this"), {});
  EXPECT_EQ(r.status().code(), absl::StatusCode::kNotFound) << r.status();
  EXPECT_NE(r.status().message().find("no fixture"), std::string::npos) << r.status();
  EXPECT_NE(r.status().message().find("HTTP 404"), std::string::npos) << r.status();
  EXPECT_EQ(observer_->Outcomes(), std::vector<std::string>{"http_4xx"});  // not retried
}

TEST_F(LlmHttpTest, ApiKeyIsSentButNeverLogged) {
  OpenAiConfig c = Config();
  c.api_key = "sk-test-0123456789abcdef";
  auto b = Backend(c);
  auto r = b->Complete(Ask("case-key"), {});
  ASSERT_TRUE(r.ok()) << r.status();
  const auto entries = LogEntries("case-key");
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0]["auth"], "bearer");
  EXPECT_EQ(ReadFile(LogPath()).find("sk-test-0123456789abcdef"), std::string::npos);
}

TEST_F(LlmHttpTest, AzureVariantUsesDeploymentPathAndApiKeyHeader) {
  OpenAiConfig c = Config();
  c.base_url = "http://127.0.0.1:" + std::to_string(port_);
  c.azure = true;
  c.model = "my-deployment";
  c.api_key = "azure-key-0123456789";
  auto b = Backend(c);
  auto r = b->Complete(Ask("case-azure"), {});
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->text, "azure says hi");
  const auto entries = LogEntries("case-azure");
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0]["auth"], "api-key");
  EXPECT_EQ(entries[0]["path"], "/openai/deployments/my-deployment/chat/completions");
}

TEST_F(LlmHttpTest, HundredConcurrentSlowRequestsAreServedInParallel) {
  auto b = Backend(Config());  // one backend instance shared by every thread
  constexpr int kCalls = 100;
  std::vector<absl::StatusOr<Completion>> results(kCalls, absl::UnknownError("not run"));
  std::vector<std::thread> threads;
  const auto start = Clock::now();
  for (int i = 0; i < kCalls; ++i) {
    threads.emplace_back([&, i] { results[i] = b->Complete(Ask("case-concurrent"), {}); });
  }
  for (auto& t : threads) t.join();
  const double elapsed = MsSince(start);
  for (const auto& r : results) {
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->text, "slow but parallel");
    EXPECT_EQ(r->attempts, 1);
  }
  // Each reply takes 1 s at the mock; served one at a time they would take 100 s.
  EXPECT_LT(elapsed, 20000.0);
  EXPECT_EQ(LogEntries("case-concurrent").size(), static_cast<std::size_t>(kCalls));
}

// The mock's own command line: --help, bad fixtures, clean SIGTERM.
TEST(MockLlmCli, HelpSaysItIsATestTool) {
  auto p = Process::Start({.args = {std::string(LTLCG_BIN_DIR) + "/ltlcg-mock-llm", "--help"}});
  ASSERT_TRUE(p.ok()) << p.status();
  auto s = (*p)->Wait(std::chrono::seconds(10));
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->exit_code, 0);
  EXPECT_NE((*p)->ReadStdout().find("TEST / OFFLINE-DEMO"), std::string::npos);
}

TEST(MockLlmCli, BadFixturesFailWithTheLineNumber) {
  const std::string path = ::testing::TempDir() + "/ltlcg_bad_fixtures.jsonl";
  std::ofstream(path) << "{\"match\":[\"a\"],\"responses\":[\"ok\"]}\n{\"match\":[\"b\"]}\n";
  auto p = Process::Start({.args = {std::string(LTLCG_BIN_DIR) + "/ltlcg-mock-llm", "--port", "0",
                                    "--fixtures", path}});
  ASSERT_TRUE(p.ok()) << p.status();
  auto s = (*p)->Wait(std::chrono::seconds(10));
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->exit_code, 2);
  EXPECT_NE((*p)->ReadStderr().find("line 2"), std::string::npos) << (*p)->ReadStderr();
  std::remove(path.c_str());
}

TEST(MockLlmCli, SigtermExitsCleanlyEvenWithADelayedReplyInFlight) {
  const std::string path = ::testing::TempDir() + "/ltlcg_term_fixtures.jsonl";
  std::ofstream(path) << R"({"match":[],"responses":[{"delay_ms":30000,"content":"x"}]})"
                      << "\n";
  auto p = Process::Start({.args = {std::string(LTLCG_BIN_DIR) + "/ltlcg-mock-llm", "--port", "0",
                                    "--fixtures", path, "--threads", "8"}});
  ASSERT_TRUE(p.ok()) << p.status();
  auto port = (*p)->WaitForListeningPort(std::chrono::seconds(10));
  ASSERT_TRUE(port.ok()) << port.status();
  EXPECT_TRUE(ltlcg::testing::WaitForTcpPort("127.0.0.1", *port, std::chrono::seconds(5)));
  OpenAiConfig c;
  c.base_url = "http://127.0.0.1:" + std::to_string(*port) + "/v1";
  c.api_key_env = "";
  c.retry.max_attempts = 1;
  auto b = CreateOpenAiBackend(c);
  ASSERT_TRUE(b.ok());
  absl::StatusOr<Completion> in_flight = absl::UnknownError("not run");
  std::thread caller([&] {
    in_flight = (*b)->Complete(ChatRequest{.messages = {{"user", "x"}}}, {});
  });
  std::this_thread::sleep_for(milliseconds(300));  // the request is now waiting at the mock
  const auto start = Clock::now();
  const auto status = (*p)->Terminate(std::chrono::seconds(10));
  const double elapsed = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  caller.join();
  EXPECT_EQ(status.exit_code, 0) << status.ToString();
  EXPECT_LT(elapsed, 8000.0);  // did not wait for the 30 s reply
  EXPECT_FALSE(in_flight.ok());
  std::remove(path.c_str());
}

}  // namespace
}  // namespace ltlcg::llm
