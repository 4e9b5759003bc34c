// The translation pipeline end to end over real HTTP: ltlcg-mock-llm on a loopback port,
// the OpenAI-compatible backend, the sandbox, the checks, and the `ltlcg translate` /
// `ltlcg eval tiers` command lines, with realistic replies and the faults an endpoint shows.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "core/llm/openai_backend.h"
#include "core/ltl/parser.h"
#include "core/translate/translator.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/integration/support/process.h"

namespace ltlcg {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using translate::TranslationStatus;

const std::vector<std::string> kObjects = {"chair", "table", "tv", "sofa", "kitchen", "door"};

// One fixture: the object identification answer and the code-generation answers (the n-th
// code request gets the n-th answer; the last repeats). A response is a string or a fault.
void AddCase(nlohmann::json& lines, const std::string& instruction, const std::string& rephrased,
             nlohmann::json code_responses) {
  lines.push_back({{"match", {"Input text: " + instruction + "\n", "Output text:"}},
                   {"responses", {rephrased}}});
  lines.push_back({{"match", {"def question():\n    \"\"\"\n    " + rephrased + "\n"}},
                   {"responses", std::move(code_responses)}});
}

std::string Fixtures() {
  nlohmann::json lines = nlohmann::json::array();
  AddCase(lines, "Go to the tv, then the sofa.", "Go to object_3, then object_4.",
          {"Sure! Here is the code:\n\n```python\ndef question():\n    \"\"\"\n    Go to "
           "object_3, then object_4.\n    \"\"\"\n    # explanation of the instruction:\n    # "
           "object_3 first, then object_4, never object_4 before object_3\n    tv = "
           "ap(\"object_3\")  # at(object_3)\n    sofa = ap(\"object_4\")  # at(object_4)\n    "
           "seq = ltl_eventually(ltl_and(tv, ltl_eventually(sofa)))\n    return ltl_and(seq, "
           "ltl_until(ltl_not(sofa), tv))\n```\n\nThis makes the robot visit the tv first."});
  AddCase(lines, "Visit the table, the kitchen and the door in this order.",
          "Visit object_2, object_5 and object_6 in this order.",
          {"```python\ndef chain(objs):\n    task = ltl_eventually(objs[-1])\n    for o in "
           "reversed(objs[:-1]):\n        task = ltl_eventually(ltl_and(o, task))\n    return "
           "task\n\n\ndef question():\n    objs = [ap(f\"object_{i}\") for i in [2, 5, 6]]\n    "
           "return chain(objs)\n```"});
  AddCase(lines, "Go to the kitchen.", "Go to object_5.",
          {"```python\ndef question():\n    k = ap(\"object_5\")\n    return ltl_finally(k)\n```",
           "```python\ndef question():\n    k = ap(\"object_5\")\n    return "
           "ltl_eventually(k)\n```"});
  AddCase(lines, "Dance with the chair.", "Dance with object_1.",
          {"I am sorry, but I cannot help with dancing."});
  AddCase(lines, "Go to the door.", "Go to object_6.",
          {nlohmann::json{{"status", 429}, {"retry_after", 1}},
           "def question():\n    return ltl_eventually(ap(\"object_6\"))\n"});
  AddCase(lines, "Go to the sofa.", "Go to object_4.", {nlohmann::json{{"status", 500}}});
  AddCase(lines, "Go to the table.", "Go to object_2.",
          {nlohmann::json{
              {"delay_ms", 4000},
              {"content", "def question():\n    return ltl_eventually(ap(\"object_2\"))\n"}}});
  AddCase(lines, "Go to the chair.", "Go to object_1.", {nlohmann::json{{"malformed", true}}});
  std::string out;
  for (const auto& l : lines) out += l.dump() + "\n";
  return out;
}

class TranslatePipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / absl::StrCat("ltlcg-translate-it-", getpid()));
    fs::create_directories(*dir_);
    std::ofstream(*dir_ / "fixtures.jsonl") << Fixtures();
    auto p = testing::Process::Start(
        {.args = {LTLCG_BIN_DIR "/ltlcg-mock-llm", "--port", "0", "--fixtures",
                  (*dir_ / "fixtures.jsonl").string(), "--log", (*dir_ / "log.jsonl").string()}});
    ASSERT_TRUE(p.ok()) << p.status();
    mock_ = p->release();
    auto port = mock_->WaitForListeningPort(std::chrono::seconds(20));
    ASSERT_TRUE(port.ok()) << port.status();
    url_ = new std::string(absl::StrCat("http://127.0.0.1:", *port, "/v1"));
  }
  static void TearDownTestSuite() {
    delete mock_;
    std::error_code ec;
    fs::remove_all(*dir_, ec);
    delete dir_;
    delete url_;
  }

  std::unique_ptr<translate::Translator> MakeTranslator() {
    llm::OpenAiConfig cfg;
    cfg.base_url = *url_;
    cfg.model = "mock-model";
    cfg.retry.max_attempts = 3;
    cfg.retry.initial_backoff = std::chrono::milliseconds(20);
    cfg.retry.max_backoff = std::chrono::milliseconds(100);
    cfg.attempt_timeout = std::chrono::seconds(10);
    cfg.jitter_seed = 7;
    auto backend = llm::CreateOpenAiBackend(cfg);
    EXPECT_TRUE(backend.ok()) << backend.status();
    auto prompts = translate::PromptLibrary::LoadDir(LTLCG_SOURCE_DIR "/prompts");
    EXPECT_TRUE(prompts.ok()) << prompts.status();
    translate::TranslatorOptions opts;
    opts.cache_capacity = 0;
    return std::make_unique<translate::Translator>(
        std::shared_ptr<llm::LlmBackend>(*std::move(backend)), *prompts, opts);
  }

  absl::StatusOr<translate::TranslationResult> Translate(
      const std::string& instruction,
      CancelToken cancel = CancelToken::WithDeadline(CancelToken::Clock::now() +
                                                     std::chrono::seconds(20))) {
    translate::TranslateRequest req;
    req.instruction = instruction;
    req.objects = kObjects;
    return MakeTranslator()->Translate(req, cancel);
  }

  // The mock's log lines whose request contains `needle`.
  static std::vector<nlohmann::json> LoggedRequests(const std::string& needle) {
    std::ifstream in(*dir_ / "log.jsonl");
    std::vector<nlohmann::json> out;
    for (std::string line; std::getline(in, line);) {
      if (line.find(needle) != std::string::npos) out.push_back(nlohmann::json::parse(line));
    }
    return out;
  }

  struct CliRun {
    int exit_code;
    std::string out;
  };
  static CliRun RunCli(std::vector<std::string> args) {
    args.insert(args.begin(), LTLCG_BIN_DIR "/ltlcg");
    const fs::path out = *dir_ / "cli.out";
    auto p = testing::Process::Start(
        {.args = args, .stdout_path = out.string(), .working_dir = dir_->string()});
    EXPECT_TRUE(p.ok()) << p.status();
    auto status = (*p)->Wait(std::chrono::seconds(60));
    EXPECT_TRUE(status.has_value());
    return {status ? status->exit_code : -1, (*p)->ReadStdout()};
  }

  static ltl::Formula F(const std::string& text) { return *ltl::ParseFormula(text); }

  static fs::path* dir_;
  static testing::Process* mock_;
  static std::string* url_;
};

fs::path* TranslatePipeline::dir_ = nullptr;
testing::Process* TranslatePipeline::mock_ = nullptr;
std::string* TranslatePipeline::url_ = nullptr;

TEST_F(TranslatePipeline, MarkdownFencesAndProseAroundTheCode) {
  auto r = Translate("Go to the tv, then the sofa.");
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->status, TranslationStatus::kOk) << r->message;
  EXPECT_EQ(r->formula, F("F(tv & F sofa) & (!sofa U tv)"));
  EXPECT_EQ(r->rephrased, "Go to object_3, then object_4.");
  EXPECT_EQ(r->attempts.size(), 1u);
  EXPECT_GT(r->llm_ms, 0);
  EXPECT_GT(r->prompt_tokens, 0);
}

TEST_F(TranslatePipeline, HelperFunctionsAndLoops) {
  auto r = Translate("Visit the table, the kitchen and the door in this order.");
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->status, TranslationStatus::kOk) << r->message;
  EXPECT_EQ(r->formula, F("F(table & F(kitchen & F door))"));
}

TEST_F(TranslatePipeline, UndefinedFunctionFixedOnTheSecondTry) {
  auto r = Translate("Go to the kitchen.");
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->status, TranslationStatus::kOk) << r->message;
  EXPECT_EQ(r->formula, F("F kitchen"));
  ASSERT_EQ(r->attempts.size(), 2u);
  EXPECT_THAT(r->attempts[0].error, HasSubstr("ltl_finally"));
  // The retry really went over the wire with the failure reason and the previous code.
  auto logged = LoggedRequests("Go to object_5.\\n");
  std::vector<std::string> codegen;
  for (const auto& l : logged) {
    const std::string dump = l.dump();
    if (absl::StrContains(dump, "def question():")) codegen.push_back(dump);
  }
  ASSERT_GE(codegen.size(), 2u);
  EXPECT_FALSE(absl::StrContains(codegen[0], "Your previous answer was"));
  EXPECT_TRUE(absl::StrContains(codegen[1], "Your previous answer was"));
  EXPECT_TRUE(absl::StrContains(codegen[1], "ltl_finally"));
  EXPECT_TRUE(absl::StrContains(codegen[1], "NameError")) << codegen[1].substr(0, 400);
}

TEST_F(TranslatePipeline, AReplyThatNeverBecomesValid) {
  auto r = Translate("Dance with the chair.");
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kSyntaxFailure);
  EXPECT_EQ(r->attempts.size(), 3u);
}

TEST_F(TranslatePipeline, RateLimitedWithRetryAfterThenAnswered) {
  const auto t0 = std::chrono::steady_clock::now();
  auto r = Translate("Go to the door.");
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->status, TranslationStatus::kOk) << r->message;
  EXPECT_EQ(r->formula, F("F door"));
  // Retry-After: 1 was honoured (the backend waited before the second HTTP attempt).
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(900));
}

TEST_F(TranslatePipeline, ServerErrorsExhaustTheRetries) {
  auto r = Translate("Go to the sofa.");
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kLlmUnavailable);
  EXPECT_THAT(r->message, HasSubstr("500"));
}

TEST_F(TranslatePipeline, SlowReplyPastTheDeadline) {
  const auto t0 = std::chrono::steady_clock::now();
  auto r = Translate("Go to the table.", CancelToken::WithDeadline(CancelToken::Clock::now() +
                                                                   std::chrono::milliseconds(800)));
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(absl::IsDeadlineExceeded(r.status())) << r.status();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(3000));
}

TEST_F(TranslatePipeline, MalformedJsonBodies) {
  auto r = Translate("Go to the chair.");
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kLlmUnavailable);
}

TEST_F(TranslatePipeline, TranslateCommandLineJson) {
  auto run =
      RunCli({"translate", "--llm-url", *url_, "--model", "mock-model", "--objects",
              "chair,table,tv,sofa,kitchen,door", "--instruction", "Go to the tv, then the sofa.",
              "--json", "--prompt-dir", LTLCG_SOURCE_DIR "/prompts"});
  ASSERT_EQ(run.exit_code, 0) << run.out;
  auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["status"], "OK");
  EXPECT_EQ(j["formula"], "F(tv & F sofa) & !sofa U tv");
  EXPECT_EQ(j["attempts"], 1);
  EXPECT_EQ(j["rephrased"], "Go to object_3, then object_4.");
  EXPECT_TRUE(j["formula_lbt"].is_string());
  EXPECT_THAT(j["code"].get<std::string>(), HasSubstr("def question():"));

  auto plain = RunCli({"translate", "--llm-url", *url_, "--model", "mock-model", "--objects",
                       "chair,table,tv,sofa,kitchen,door", "--instruction", "Go to the kitchen."});
  EXPECT_EQ(plain.exit_code, 0);
  EXPECT_EQ(plain.out, "F kitchen\n");

  auto failed =
      RunCli({"translate", "--llm-url", *url_, "--model", "mock-model", "--objects",
              "chair,table,tv,sofa,kitchen,door", "--instruction", "Dance with the chair."});
  EXPECT_EQ(failed.exit_code, 1);
  auto bad = RunCli({"translate", "--llm-url", *url_, "--model", "m", "--instruction", "x"});
  EXPECT_EQ(bad.exit_code, 2);
}

TEST_F(TranslatePipeline, EvalTiersAgainstTheDemoFixtures) {
  // A second mock with the offline demo's fixtures, as the README runs it.
  auto p = testing::Process::Start(
      {.args = {LTLCG_BIN_DIR "/ltlcg-mock-llm", "--port", "0", "--fixtures",
                LTLCG_SOURCE_DIR "/deploy/demo/mock-llm-fixtures.jsonl"}});
  ASSERT_TRUE(p.ok()) << p.status();
  auto port = (*p)->WaitForListeningPort(std::chrono::seconds(20));
  ASSERT_TRUE(port.ok()) << port.status();
  const std::string report = (*dir_ / "tiers.json").string();
  auto run = RunCli({"eval", "tiers", "--cases", LTLCG_SOURCE_DIR "/tests/data/tiers_demo.jsonl",
                     "--llm-url", absl::StrCat("http://127.0.0.1:", *port, "/v1"), "--model",
                     "mock-model", "--report", report, "--concurrency", "2"});
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_THAT(run.out, HasSubstr("total"));
  std::ifstream in(report);
  auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["tiers"].size(), 4u);
  EXPECT_EQ(j["total"]["cases"], 11);
  // Every case but the deliberately wrong tier-4 answer is correct; nothing is syntactic.
  EXPECT_EQ(j["total"]["correct"], 10);
  EXPECT_EQ(j["total"]["semantic_failure"], 1);
  EXPECT_EQ(j["total"]["syntactic_failure"], 0);
  EXPECT_EQ(j["tiers"][3]["semantic_failure"], 1);

  // The NL2LTL baseline against the same fixtures.
  auto direct =
      RunCli({"eval", "tiers", "--cases", LTLCG_SOURCE_DIR "/tests/data/tiers_demo.jsonl",
              "--llm-url", absl::StrCat("http://127.0.0.1:", *port, "/v1"), "--model", "mock-model",
              "--mode", "direct", "--json", "--report", (*dir_ / "tiers-direct.json").string()});
  ASSERT_EQ(direct.exit_code, 0) << direct.out;
  auto d = nlohmann::json::parse(direct.out);
  EXPECT_EQ(d["mode"], "direct");
  EXPECT_EQ(d["total"]["correct"], 10);
  EXPECT_EQ(d["total"]["syntactic_failure"], 0);
}

// GameTraversalBenchmark through the whole translation pipeline (`--translator llm`), offline:
// the mock replays what an LLM answers to the benchmark's instructions
// (tests/data/gtb_mock_fixtures.jsonl: nested-eventually code with a loop; the first
// 5-objective translation calls a function the library lacks and is fixed on the retry). The
// planner and the scoring then agree map by map with the reference nested-F translation.
TEST_F(TranslatePipeline, GtbThroughTheLlmPipelineMatchesTheReferenceTranslation) {
  const std::string data = LTLCG_SHARED_DIR "/data/gtb/traversal_benchmark.json";
  if (!fs::exists(data)) GTEST_SKIP() << "no " << data;
  const fs::path log = *dir_ / "gtb-log.jsonl";
  auto p = testing::Process::Start(
      {.args = {LTLCG_BIN_DIR "/ltlcg-mock-llm", "--port", "0", "--fixtures",
                LTLCG_SOURCE_DIR "/tests/data/gtb_mock_fixtures.jsonl", "--log", log.string()}});
  ASSERT_TRUE(p.ok()) << p.status();
  auto port = (*p)->WaitForListeningPort(std::chrono::seconds(20));
  ASSERT_TRUE(port.ok()) << port.status();
  auto llm = RunCli({"eval", "gtb", "--data", data, "--translator", "llm", "--llm-url",
                     absl::StrCat("http://127.0.0.1:", *port, "/v1"), "--model", "mock-model",
                     "--json", "--report", (*dir_ / "gtb-llm.json").string()});
  ASSERT_EQ(llm.exit_code, 0) << llm.out;
  auto ref = RunCli({"eval", "gtb", "--data", data, "--translator", "reference", "--sequencing",
                     "loose", "--json", "--report", (*dir_ / "gtb-ref.json").string()});
  ASSERT_EQ(ref.exit_code, 0) << ref.out;
  const auto l = nlohmann::json::parse(llm.out), r = nlohmann::json::parse(ref.out);
  EXPECT_EQ(l["translator"], "llm");
  EXPECT_FALSE(l.contains("sequencing"));
  EXPECT_EQ(l["reached"], r["reached"]);
  EXPECT_EQ(l["objectives"], r["objectives"]);
  EXPECT_EQ(l["solved_maps"], r["solved_maps"]);
  EXPECT_DOUBLE_EQ(l["mean_path_length"].get<double>(), r["mean_path_length"].get<double>());
  EXPECT_GT(l["accuracy"].get<double>(), 90.0);
  ASSERT_EQ(l["maps"].size(), r["maps"].size());
  for (std::size_t i = 0; i < l["maps"].size(); ++i) {
    EXPECT_EQ(l["maps"][i]["status"], r["maps"][i]["status"]) << "map " << l["maps"][i]["index"];
    EXPECT_EQ(l["maps"][i]["reached"], r["maps"][i]["reached"]) << "map " << l["maps"][i]["index"];
  }
  // The broken first 5-objective answer was fed back with the interpreter's reason.
  std::ifstream in(log);
  bool retried = false;
  for (std::string line; std::getline(in, line);) {
    retried |= absl::StrContains(line, "ltl_sequence") && absl::StrContains(line, "not defined");
  }
  EXPECT_TRUE(retried);
  // --sequencing is the reference translator's option; the LLM writes its own formula.
  auto bad = RunCli({"eval", "gtb", "--data", data, "--translator", "llm", "--sequencing", "loose",
                     "--llm-url", "http://127.0.0.1:1/v1", "--model", "m"});
  EXPECT_EQ(bad.exit_code, 2);
}

}  // namespace
}  // namespace ltlcg
