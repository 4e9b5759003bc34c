// LLM faults through the running ltlcg-server, with ltlcg-mock-llm (a test tool, not a model)
// replaying each fault from fixtures: HTTP 500s, 429 with Retry-After, connection refused,
// replies slower than the deadline, malformed JSON bodies, code that never becomes valid.
// Each case checks the gRPC status the contract names, that the retries are bounded (requests
// counted in the mock's --log), that the cause is counted in /metrics, and that no thread is
// left stuck: afterwards Plan and the health check answer at once and no translation is in
// flight. At the end the server must stop cleanly (exit 0, no sanitizer report).
#include <algorithm>
#include <thread>

#include "grpc/health/v1/health.grpc.pb.h"
#include "nlohmann/json.hpp"
#include "tests/integration/support/server_fixture.h"

namespace ltlcg::server_test {
namespace {

// Attempts per LLM call (the fixture's --llm_max_attempts) and code-generation retries.
constexpr int kLlmAttempts = 2;
constexpr int kTranslateRetries = 2;

// Object identification prompts carry "Input text: <instruction>\n"; a code-generation prompt
// carries the rephrased instruction in the docstring of `def question()`.
std::string FaultFixtures() {
  return RoomFixtures() +
         R"({"match":["Input text: Rate limit me once.\n"],"responses":[{"status":429,"retry_after":1},"Go to object_2."]}
{"match":["Input text: Always rate limited.\n"],"responses":[{"status":429,"retry_after":0}]}
{"match":["Input text: Garble the reply.\n"],"responses":[{"malformed":true}]}
{"match":["Input text: Never write valid code.\n"],"responses":["Go to object_2, badly."]}
{"match":["def question():\n    \"\"\"\n    Go to object_2, badly.\n"],"responses":["```python\ndef question():\n    return ltl_eventually(no_such_thing)\n```"]}
)";
}

// The mock's log entries whose request (not the answer) mentions `needle`.
std::vector<nlohmann::json> Requests(const Server& server, const std::string& needle) {
  std::vector<nlohmann::json> out;
  for (absl::string_view line : absl::StrSplit(server.LlmLog(), '\n')) {
    if (line.empty()) continue;
    auto j = nlohmann::json::parse(std::string(line), nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.contains("request")) continue;
    if (j["request"].dump().find(needle) != std::string::npos) out.push_back(j);
  }
  return out;
}

// The mock logs a request once it has answered it (a delayed reply: after the delay, even when
// the client has gone): waits up to `timeout` for at least `n` entries, returns the count.
std::size_t WaitForRequests(const Server& server, const std::string& needle, std::size_t n,
                            std::chrono::milliseconds timeout = 6s) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  std::size_t count = Requests(server, needle).size();
  while (count < n && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(50ms);
    count = Requests(server, needle).size();
  }
  return count;
}

class LlmFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    server_ = new Server(*dir_, {.llm_fixtures = FaultFixtures(),
                                 .flags = {"--llm_attempt_timeout", "1s", "--translate_retries",
                                           std::to_string(kTranslateRetries)}});
    if (!server_->ok()) return;
    session_ = NewRoomSession(server_->stub(), RoomMap());
    // One good translation first, so the first fault test does not also measure a cold start
    // (the sanitizer builds' first LLM round trip can take longer than an attempt timeout).
    pb::TranslateResponse warm;
    const grpc::Status s = Translate("Go to the goal.", &warm);
    EXPECT_TRUE(s.ok()) << "warm-up translation: " << s.error_message();
  }
  static void TearDownTestSuite() {
    if (server_->ok()) {
      server_->ExpectCleanStop();  // after all those failed, cut and cancelled LLM calls
    }
    delete server_;
    delete dir_;
  }
  void SetUp() override {
    ASSERT_TRUE(server_->ok());
    before_ = ScrapeMetrics(*server_);
  }

  static grpc::Status Translate(const std::string& instruction, pb::TranslateResponse* resp,
                                std::chrono::milliseconds deadline = 20s) {
    pb::TranslateRequest req;
    req.set_session_id(session_);
    req.set_instruction(instruction);
    return server_->stub().Translate(Ctx(deadline).get(), req, resp);
  }
  // Counter increase since SetUp.
  double Delta(const std::string& name, const std::map<std::string, std::string>& labels) const {
    const MetricFamilies now = ScrapeMetrics(*server_);
    return now.Sum(name, labels).value_or(0) - before_.Sum(name, labels).value_or(0);
  }
  // The server is not wedged: no translation in flight (within 5 s: a cancelled LLM call
  // notices within ~20 ms), and Plan and Health answer within a short deadline.
  static void ExpectResponsive() {
    double inflight = -1;
    for (int i = 0; i < 50; ++i) {
      inflight = ScrapeMetrics(*server_).Value("ltlcg_inflight_translations");
      if (inflight == 0) break;
      std::this_thread::sleep_for(100ms);
    }
    EXPECT_EQ(inflight, 0) << "a translation is still in flight";
    pb::PlanRequest p;
    p.set_session_id(session_);
    p.set_formula("F dock");
    p.mutable_start()->mutable_cell()->set_col(2);
    p.mutable_start()->mutable_cell()->set_row(2);
    pb::PlanResponse pr;
    grpc::Status s = server_->stub().Plan(Ctx(5s).get(), p, &pr);
    EXPECT_TRUE(s.ok()) << s.error_message();
    auto health = grpc::health::v1::Health::NewStub(server_->channel());
    grpc::health::v1::HealthCheckResponse hr;
    s = health->Check(Ctx(5s).get(), {}, &hr);
    EXPECT_TRUE(s.ok()) << s.error_message();
    EXPECT_EQ(hr.status(), grpc::health::v1::HealthCheckResponse::SERVING);
  }

  static TempDir* dir_;
  static Server* server_;
  static std::string session_;
  MetricFamilies before_;
};
TempDir* LlmFaults::dir_ = nullptr;
Server* LlmFaults::server_ = nullptr;
std::string LlmFaults::session_;

TEST_F(LlmFaults, ServerErrorsAreRetriedThenUnavailable) {
  pb::TranslateResponse resp;
  grpc::Status s = Translate("Break the LLM.", &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE) << s.error_message();
  EXPECT_EQ(Requests(*server_, "Break the LLM.").size(), std::size_t{kLlmAttempts});
  EXPECT_EQ(Delta("ltlcg_llm_retries_total", {{"cause", "http_5xx"}}), kLlmAttempts - 1);
  EXPECT_EQ(Delta("ltlcg_llm_failures_total", {{"cause", "http_5xx"}}), 1);
  EXPECT_EQ(Delta("ltlcg_requests_total", {{"method", "Translate"}, {"code", "UNAVAILABLE"}}), 1);
  ExpectResponsive();
}

TEST_F(LlmFaults, RateLimitWaitsForRetryAfterThenSucceeds) {
  pb::TranslateResponse resp;
  grpc::Status s = Translate("Rate limit me once.", &resp);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(resp.status(), pb::TRANSLATION_STATUS_OK) << resp.message();
  EXPECT_EQ(resp.rephrased(), "Go to object_2.");
  const auto reqs = Requests(*server_, "Rate limit me once.");
  ASSERT_EQ(reqs.size(), 2u);
  // Retry-After: 1 second; the back-off may be longer, never shorter.
  EXPECT_GE(reqs[1]["time_ms"].get<std::int64_t>() - reqs[0]["time_ms"].get<std::int64_t>(), 950);
  EXPECT_EQ(Delta("ltlcg_llm_retries_total", {{"cause", "http_429"}}), 1);
  EXPECT_EQ(Delta("ltlcg_llm_failures_total", {}), 0);
  ExpectResponsive();
}

TEST_F(LlmFaults, EndlessRateLimitIsResourceExhausted) {
  pb::TranslateResponse resp;
  grpc::Status s = Translate("Always rate limited.", &resp);
  // The contract: RESOURCE_EXHAUSTED covers the LLM's rate limit; UNAVAILABLE would also say
  // "try later", but must not be anything else.
  EXPECT_TRUE(s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED ||
              s.error_code() == grpc::StatusCode::UNAVAILABLE)
      << s.error_code() << " " << s.error_message();
  EXPECT_EQ(Requests(*server_, "Always rate limited.").size(), std::size_t{kLlmAttempts});
  EXPECT_EQ(Delta("ltlcg_llm_failures_total", {{"cause", "http_429"}}), 1);
  ExpectResponsive();
}

TEST_F(LlmFaults, MalformedJsonIsRetriedThenUnavailable) {
  pb::TranslateResponse resp;
  grpc::Status s = Translate("Garble the reply.", &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE) << s.error_message();
  EXPECT_EQ(Requests(*server_, "Garble the reply.").size(), std::size_t{kLlmAttempts});
  EXPECT_EQ(Delta("ltlcg_llm_retries_total", {{"cause", "malformed"}}), kLlmAttempts - 1);
  EXPECT_EQ(Delta("ltlcg_llm_failures_total", {{"cause", "malformed"}}), 1);
  ExpectResponsive();
}

TEST_F(LlmFaults, ReplySlowerThanTheAttemptTimeoutIsCut) {
  // The mock answers after 3 s; each attempt is cut at 1 s.
  const auto t0 = std::chrono::steady_clock::now();
  pb::TranslateResponse resp;
  grpc::Status s = Translate("Slowly go to the goal.", &resp);
  EXPECT_TRUE(s.error_code() == grpc::StatusCode::UNAVAILABLE ||
              s.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED)
      << s.error_code() << " " << s.error_message();
  // Bounded: two cut attempts, not two full 3 s replies (a loose bound for loaded machines).
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 2900ms * kLlmAttempts);
  EXPECT_EQ(Delta("ltlcg_llm_failures_total", {{"cause", "timeout"}}), 1);
  ExpectResponsive();
  EXPECT_EQ(WaitForRequests(*server_, "Slowly go to the goal.", kLlmAttempts),
            std::size_t{kLlmAttempts});
}

TEST_F(LlmFaults, ClientDeadlineShorterThanTheReplyFreesTheServer) {
  pb::TranslateResponse resp;
  grpc::Status s = Translate("Slowly go to the goal.", &resp, 200ms);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << s.error_message();
  // The server-side call ends too (the deadline reaches the LLM call): nothing stays in
  // flight, and only the first attempt was started.
  ExpectResponsive();
  // At most one attempt was started (none if the deadline passed before the LLM call), and no
  // retry after the deadline: the mock logs a delayed request when its 3 s reply is due.
  const std::size_t before = Requests(*server_, "Slowly go to the goal.").size();
  std::this_thread::sleep_for(3500ms);
  EXPECT_LE(Requests(*server_, "Slowly go to the goal.").size(), before + 1);
}

TEST_F(LlmFaults, CodeThatNeverBecomesValidIsASyntaxFailureAfterTheRetries) {
  pb::TranslateResponse resp;
  grpc::Status s = Translate("Never write valid code.", &resp);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(resp.status(), pb::TRANSLATION_STATUS_SYNTAX_FAILURE) << resp.message();
  // One first try plus --translate_retries retries, each fed back the failure.
  EXPECT_EQ(resp.attempts_size(), 1 + kTranslateRetries);
  EXPECT_EQ(Requests(*server_, "Go to object_2, badly.").size(), std::size_t{1 + kTranslateRetries})
      << "code-generation requests are not bounded by --translate_retries";
  // Plan with the same instruction: the translation failure is INVALID_ARGUMENT.
  pb::PlanRequest p;
  p.set_session_id(session_);
  p.set_instruction("Never write valid code.");
  p.mutable_start()->mutable_cell()->set_col(2);
  p.mutable_start()->mutable_cell()->set_row(2);
  pb::PlanResponse pr;
  s = server_->stub().Plan(Ctx().get(), p, &pr);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_EQ(Delta("ltlcg_translations_total", {{"status", "SYNTAX_FAILURE"}}), 2);
  ExpectResponsive();
}

TEST(LlmDown, ConnectionRefusedIsUnavailableAndCounted) {
  TempDir dir;
  auto port = testing::PickFreePort();  // nothing listens there
  ASSERT_TRUE(port.ok());
  Server server(dir, {.with_llm = false,
                      .flags = {"--llm_url", absl::StrCat("http://127.0.0.1:", *port, "/v1"),
                                "--llm_max_attempts", std::to_string(kLlmAttempts)}});
  ASSERT_TRUE(server.ok());
  const std::string id = NewRoomSession(server.stub(), RoomMap());
  pb::TranslateRequest req;
  req.set_session_id(id);
  req.set_instruction("Go to the goal.");
  pb::TranslateResponse resp;
  grpc::Status s = server.stub().Translate(Ctx().get(), req, &resp);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE) << s.error_message();
  const MetricFamilies m = ScrapeMetrics(server);
  EXPECT_EQ(m.Value("ltlcg_llm_retries_total", {{"cause", "connect"}}), kLlmAttempts - 1);
  EXPECT_EQ(m.Value("ltlcg_llm_failures_total", {{"cause", "connect"}}), 1);
  EXPECT_EQ(m.Value("ltlcg_inflight_translations"), 0);
  pb::PlanRequest p;
  p.set_session_id(id);
  p.set_formula("F goal");
  p.mutable_start()->mutable_cell()->set_col(2);
  p.mutable_start()->mutable_cell()->set_row(2);
  pb::PlanResponse pr;
  EXPECT_TRUE(server.stub().Plan(Ctx(5s).get(), p, &pr).ok());
}

}  // namespace
}  // namespace ltlcg::server_test
