#include "core/translate/translator.h"

#include <cmath>
#include <thread>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/ltl/parser.h"
#include "core/map/map_json.h"
#include "core/map/semantic_grid.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/unit/translate/test_util.h"

namespace ltlcg::translate {
namespace {

using ::testing::HasSubstr;
using testing::IsCodegenPrompt;
using testing::IsObjectPrompt;
using ::testing::Not;

constexpr char kSequenceCode[] = R"(Here is the code:
```python
def question():
    """
    Go to object_2, then object_1.
    """
    # explanation of the instruction:
    # object_2 first, then object_1
    first = ap("object_2")  # at(object_2)
    second = ap("object_1")  # at(object_1)
    return ltl_and(ltl_eventually(ltl_and(first, ltl_eventually(second))),
                   ltl_until(ltl_not(second), first))
```
This encodes the order.)";

constexpr char kUndefinedFunctionCode[] = R"(```python
def question():
    a = ap("object_1")
    return ltl_release(a, a)
```)";

constexpr char kEventuallyTv[] = "def question():\n    return ltl_eventually(ap(\"object_2\"))\n";

ltl::Formula F(const char* text) {
  auto f = ltl::ParseFormula(text);
  EXPECT_TRUE(f.ok()) << f.status();
  return *f;
}

class TranslatorTest : public ::testing::Test {
 protected:
  std::shared_ptr<llm::ScriptedBackend> backend_ = std::make_shared<llm::ScriptedBackend>();
  std::unique_ptr<Translator> Make(TranslatorOptions options = {}) {
    return std::make_unique<Translator>(backend_, testing::RepoPrompts(), options);
  }
  TranslateRequest Request(std::string instruction = "Go to the tv, then the chair.") {
    TranslateRequest r;
    r.instruction = std::move(instruction);
    r.objects = {"chair", "tv"};
    return r;
  }
  std::string Prompt(int call) const {
    const auto requests = backend_->requests();
    if (call >= static_cast<int>(requests.size())) {
      ADD_FAILURE() << "no LLM call #" << call << " (only " << requests.size() << ")";
      return "";
    }
    return requests[call].messages.back().content;
  }
};

TEST_F(TranslatorTest, CodegenHappyPathNamesTheObjects) {
  backend_->Reply("Go to object_2, then object_1.").Reply(kSequenceCode);
  auto r = Make()->Translate(Request());
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kOk) << r->message;
  EXPECT_EQ(r->formula, F("F(tv & F chair) & (!chair U tv)"));
  EXPECT_EQ(r->formula_spot, "F(tv & F chair) & !chair U tv");
  EXPECT_THAT(r->formula_lbt, HasSubstr("tv"));
  EXPECT_THAT(r->formula_lbt, Not(HasSubstr("object_")));
  EXPECT_EQ(r->rephrased, "Go to object_2, then object_1.");
  EXPECT_EQ(r->object_ids.at("object_1"), "chair");
  EXPECT_EQ(r->object_ids.at("object_2"), "tv");
  ASSERT_FALSE(r->attempts.empty());
  EXPECT_TRUE(r->attempts[0].error.empty());
  EXPECT_THAT(r->code, HasSubstr("def question():"));
  EXPECT_THAT(r->code, Not(HasSubstr("```")));
  EXPECT_EQ(r->llm_calls, 2);
  EXPECT_GT(r->prompt_tokens, 0);
  EXPECT_GT(r->completion_tokens, 0);
  EXPECT_FALSE(r->cached);
  EXPECT_EQ(r->prompt_version, testing::RepoPrompts()->version());
  // The object prompt lists the ids; the code prompt carries the rephrased instruction.
  EXPECT_THAT(Prompt(0), HasSubstr("'object_2' : 'tv'"));
  EXPECT_THAT(Prompt(0), HasSubstr("Input text: Go to the tv, then the chair."));
  EXPECT_THAT(Prompt(1), HasSubstr("    Go to object_2, then object_1.\n    \"\"\""));
}

TEST_F(TranslatorTest, RetryCarriesTheFailureReasonAndPreviousCode) {
  backend_->Reply("Go to object_1.")
      .Reply(kUndefinedFunctionCode)
      .Reply("def question():\n    return ltl_eventually(ap(\"object_1\"))\n");
  auto r = Make()->Translate(Request("Go to the chair."));
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kOk) << r->message;
  EXPECT_EQ(r->formula, F("F chair"));
  ASSERT_EQ(r->attempts.size(), 2u);
  EXPECT_THAT(r->attempts[0].error, HasSubstr("ltl_release"));
  EXPECT_THAT(r->attempts[0].code, HasSubstr("return ltl_release(a, a)"));
  EXPECT_TRUE(r->attempts[1].error.empty());
  ASSERT_EQ(backend_->calls(), 3);
  EXPECT_THAT(Prompt(1), Not(HasSubstr("ltl_release")));
  EXPECT_THAT(Prompt(2), HasSubstr("Your previous answer was:"));
  EXPECT_THAT(Prompt(2), HasSubstr("return ltl_release(a, a)"));
  EXPECT_THAT(Prompt(2), HasSubstr(r->attempts[0].error));
}

TEST_F(TranslatorTest, SyntaxFailureAfterMaxAttempts) {
  backend_->Reply("Go to object_1.");
  for (int i = 0; i < 3; ++i) backend_->Reply("I cannot write code for this, sorry.");
  auto r = Make()->Translate(Request("Go to the chair."));
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kSyntaxFailure);
  EXPECT_EQ(r->attempts.size(), 3u);
  EXPECT_EQ(backend_->calls(), 4);
  EXPECT_FALSE(r->message.empty());
  for (const auto& a : r->attempts) EXPECT_FALSE(a.error.empty());
}

TEST_F(TranslatorTest, MaxAttemptsIsConfigurable) {
  backend_->Reply("Go to object_1.");
  for (int i = 0; i < 5; ++i) backend_->Reply("no code");
  TranslatorOptions o;
  o.max_attempts = 5;
  auto r = Make(o)->Translate(Request("Go to the chair."));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->status, TranslationStatus::kSyntaxFailure);
  EXPECT_EQ(r->attempts.size(), 5u);
}

TEST_F(TranslatorTest, UnknownObjectIdInRephrasingIsFedBack) {
  backend_->Reply("Go to object_7.")
      .Reply("Go to object_1.")
      .Reply("def question():\n    return ltl_eventually(ap(\"object_1\"))\n");
  auto r = Make()->Translate(Request("Go to the chair."));
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kOk) << r->message;
  EXPECT_THAT(Prompt(1), HasSubstr("object_7 is not in the object id correspondence"));
  EXPECT_THAT(Prompt(1), HasSubstr("Go to object_7."));
  EXPECT_EQ(r->rephrased, "Go to object_1.");
}

TEST_F(TranslatorTest, UnknownObjectIdThatNeverGoesAway) {
  for (int i = 0; i < 3; ++i) backend_->Reply("Go to object_9.");
  auto r = Make()->Translate(Request("Go to the lamp."));
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kUnknownObject);
  EXPECT_THAT(r->message, HasSubstr("object_9"));
  EXPECT_EQ(backend_->calls(), 3);
  EXPECT_TRUE(r->attempts.empty());
}

TEST_F(TranslatorTest, PropositionOutsideTheObjectsIsFedBackThenFails) {
  backend_->Reply("Go to object_1.");
  for (int i = 0; i < 3; ++i) {
    backend_->Reply("def question():\n    return ltl_eventually(ap(\"object_5\"))\n");
  }
  auto r = Make()->Translate(Request("Go to the chair."));
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kUnknownObject);
  EXPECT_THAT(Prompt(2), HasSubstr("'object_5', which is not one of the objects"));
}

TEST_F(TranslatorTest, UnsatisfiableFormulaIsFedBack) {
  constexpr char kContradiction[] =
      "def question():\n    a = ap(\"object_1\")\n"
      "    return ltl_and(ltl_eventually(a), ltl_always(ltl_not(a)))\n";
  backend_->Reply("Go to object_1 and never go to object_1.")
      .Reply(kContradiction)
      .Reply("def question():\n    return ltl_eventually(ap(\"object_1\"))\n");
  auto r = Make()->Translate(Request("Go to the chair and never go to it."));
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kOk) << r->message;
  EXPECT_EQ(backend_->calls(), 3) << r->formula_spot;
  EXPECT_THAT(Prompt(2), HasSubstr("is unsatisfiable"));
  EXPECT_THAT(r->attempts[0].error, HasSubstr("unsatisfiable"));

  backend_->Reply("Go to object_2 and never go to object_2.");
  for (int i = 0; i < 3; ++i) {
    backend_->Reply(absl::StrReplaceAll(kContradiction, {{"object_1", "object_2"}}));
  }
  auto u = Make()->Translate(Request("Go to the tv and never go to it."));
  ASSERT_TRUE(u.ok()) << u.status();
  EXPECT_EQ(u->status, TranslationStatus::kUnsatisfiable);
  EXPECT_EQ(u->formula, F("F tv & G !tv"));  // the last formula is reported, by name
}

// A width x height map at 1 m resolution from its class table (JSON objects, comma-separated)
// and its row-major cells, prepared with no safety margin.
std::shared_ptr<const plan::PreparedMap> PrepareRoom(int width, int height,
                                                     const std::string& classes,
                                                     const std::vector<int>& cells) {
  std::string json = absl::StrCat(R"({"resolution":1,"origin":{"x":0,"y":0},"width":)", width,
                                  R"(,"height":)", height, R"(,"classes":[)", classes,
                                  R"(],"cells":[)", absl::StrJoin(cells, ","), "]}");
  auto grid = map::ParseMapJson(json);
  EXPECT_TRUE(grid.ok()) << grid.status();
  auto prepared = plan::PrepareMap(std::make_shared<const map::SemanticGrid>(std::move(*grid)), 0);
  EXPECT_TRUE(prepared.ok()) << prepared.status();
  return *prepared;
}

// A 7x3 map (resolution 1 m) split by a wall column at col 3: the chair (col 1) is on the
// start's side, the tv (col 5) behind the wall. "F tv" is satisfiable but impossible from the
// start: the planner's diagnosis is fed back, and a task that stays impossible ends INFEASIBLE.
std::shared_ptr<const plan::PreparedMap> WalledRoom() {
  std::vector<int> cells(7 * 3, 0);
  for (int row = 0; row < 3; ++row) cells[row * 7 + 3] = 1;
  cells[1 * 7 + 1] = 2;
  cells[1 * 7 + 5] = 3;
  return PrepareRoom(
      7, 3,
      R"({"id":0,"name":"free","traversable":true},{"id":1,"name":"null","traversable":false},)"
      R"({"id":2,"name":"chair","traversable":false,"radius":1},)"
      R"({"id":3,"name":"tv","traversable":false,"radius":1})",
      cells);
}

TEST_F(TranslatorTest, InfeasibleTaskOnTheMapIsFedBackThenReported) {
  const auto room = WalledRoom();
  auto request = [&](std::string text) {
    TranslateRequest r = Request(std::move(text));
    r.map = room.get();
    r.start = map::Cell{0, 1};
    return r;
  };
  // First the LLM names the walled-off tv, then (told why) the reachable chair.
  backend_->Reply("Go to object_2.")
      .Reply(kEventuallyTv)
      .Reply("def question():\n    return ltl_eventually(ap(\"object_1\"))\n");
  auto r = Make()->Translate(request("Go to the tv or, if it cannot be reached, the chair."));
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kOk) << r->message;
  EXPECT_EQ(r->formula, F("F chair"));
  ASSERT_FALSE(r->attempts.empty());
  EXPECT_THAT(r->attempts[0].error, HasSubstr("on this map the task is impossible"));
  EXPECT_THAT(r->attempts[0].error, HasSubstr("tv"));
  EXPECT_THAT(Prompt(2), HasSubstr("on this map the task is impossible"));  // the retry says why

  // An LLM that keeps insisting on the tv: INFEASIBLE after max_attempts, with the diagnosis.
  backend_->Reply("Go to object_2.");
  for (int i = 0; i < 3; ++i) backend_->Reply(kEventuallyTv);
  auto u = Make()->Translate(request("Go to the tv."));
  ASSERT_TRUE(u.ok()) << u.status();
  EXPECT_EQ(u->status, TranslationStatus::kInfeasible);
  EXPECT_EQ(StatusName(u->status), "INFEASIBLE");
  EXPECT_EQ(u->formula, F("F tv"));
  EXPECT_THAT(u->message, HasSubstr("tv"));
  EXPECT_EQ(backend_->calls(), 3 + 4);

  // Without the map the same reply is simply OK: feasibility is only checked with a map.
  backend_->Reply("Go to object_2.").Reply(kEventuallyTv);
  auto plain = Make()->Translate(Request("Go to the tv."));
  ASSERT_TRUE(plain.ok()) << plain.status();
  EXPECT_EQ(plain->status, TranslationStatus::kOk) << plain->message;
}

// A free 7x7 room (resolution 1 m) with a tv one can stand on at (6, 6) and a chair in the
// corner (6, 0).
std::shared_ptr<const plan::PreparedMap> OpenRoom() {
  std::vector<int> cells(7 * 7, 0);
  cells[6] = 1;
  cells[48] = 2;
  return PrepareRoom(7, 7,
                     R"({"id":0,"name":"free","traversable":true},)"
                     R"({"id":1,"name":"chair","traversable":false,"radius":0},)"
                     R"({"id":2,"name":"tv","traversable":true,"radius":0})",
                     cells);
}

// The feasibility check plans with the request's connectivity and hands that plan back: it is
// the plan PlanTask gives for the same formula, start and connectivity, so a caller need not
// search again. Without a map there is no plan.
TEST_F(TranslatorTest, TheFeasibilityCheckReturnsItsPlanForTheRequestsConnectivity) {
  const auto room = OpenRoom();
  const map::Cell start{0, 0};
  for (plan::Connectivity conn : {plan::Connectivity::k8, plan::Connectivity::k4}) {
    backend_->Reply("Go to object_2.").Reply(kEventuallyTv);
    TranslateRequest r = Request("Go to the tv.");
    r.map = room.get();
    r.start = start;
    r.connectivity = conn;
    auto t = Make()->Translate(r);
    ASSERT_TRUE(t.ok()) << t.status();
    ASSERT_EQ(t->status, TranslationStatus::kOk) << t->message;
    ASSERT_TRUE(t->plan.has_value());
    plan::PlanRequest p;
    p.formula = t->formula;
    p.start = start;
    p.connectivity = conn;
    auto want = plan::PlanTask(*room, p);
    ASSERT_TRUE(want.ok()) << want.status();
    EXPECT_EQ(t->plan->status, plan::PlanStatus::kOk);
    EXPECT_EQ(t->plan->cost, want->cost);
    EXPECT_EQ(t->plan->cells, want->cells);
    // Diagonally across the room, or along two sides of it.
    EXPECT_NEAR(t->plan->cost, conn == plan::Connectivity::k8 ? 6 * std::sqrt(2.0) : 12, 1e-9);
  }
  backend_->Reply("Go to object_2.").Reply(kEventuallyTv);
  auto plain = Make()->Translate(Request("Go to the tv."));
  ASSERT_TRUE(plain.ok()) << plain.status();
  EXPECT_EQ(plain->status, TranslationStatus::kOk) << plain->message;
  EXPECT_FALSE(plain->plan.has_value());
}

TEST_F(TranslatorTest, LlmUnavailableIsAStatusNotAnError) {
  backend_->Fail(absl::UnavailableError("connection refused"));
  auto r = Make()->Translate(Request());
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kLlmUnavailable);
  EXPECT_THAT(r->message, HasSubstr("connection refused"));

  backend_->Reply("Go to object_1.").Fail(absl::ResourceExhaustedError("429 after 4 attempts"));
  auto q = Make()->Translate(Request("Go to the chair."));
  ASSERT_TRUE(q.ok());
  EXPECT_EQ(q->status, TranslationStatus::kLlmUnavailable);
  EXPECT_EQ(q->rephrased, "Go to object_1.");
}

TEST_F(TranslatorTest, CancellationReachesTheLlmCall) {
  CancelToken cancel;
  backend_->Reply("Go to object_1.").Reply(kEventuallyTv, std::chrono::seconds(30));
  std::thread canceller([&] {
    while (backend_->calls() < 2) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    cancel.Cancel();
  });
  const auto t0 = std::chrono::steady_clock::now();
  auto r = Make()->Translate(Request("Go to the chair."), cancel);
  canceller.join();
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(absl::IsCancelled(r.status())) << r.status();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));

  CancelToken already;
  already.Cancel();
  const int before = backend_->calls();
  auto c = Make()->Translate(Request(), already);
  EXPECT_TRUE(absl::IsCancelled(c.status()));
  EXPECT_EQ(backend_->calls(), before);  // no call is made once cancelled
}

TEST_F(TranslatorTest, DeadlineExceeded) {
  backend_->Reply("Go to object_1.", std::chrono::seconds(30));
  auto r = Make()->Translate(Request(), CancelToken::WithDeadline(CancelToken::Clock::now() +
                                                                  std::chrono::milliseconds(50)));
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(absl::IsDeadlineExceeded(r.status())) << r.status();
}

TEST_F(TranslatorTest, CacheHitMakesNoCall) {
  auto t = Make();
  backend_->Reply("Go to object_1.")
      .Reply("def question():\n    return ltl_eventually(ap(\"object_1\"))\n");
  auto first = t->Translate(Request("Go to the chair."));
  ASSERT_TRUE(first.ok());
  ASSERT_EQ(first->status, TranslationStatus::kOk);
  const int calls = backend_->calls();
  auto second = t->Translate(Request("Go to the chair."));
  ASSERT_TRUE(second.ok());
  EXPECT_TRUE(second->cached);
  EXPECT_EQ(second->formula, first->formula);
  EXPECT_EQ(second->llm_calls, 0);
  EXPECT_EQ(backend_->calls(), calls);
  EXPECT_EQ(t->cache_size(), 1u);

  // Another variant, other objects or another instruction are different keys.
  auto other = Request("Go to the chair.");
  other.variant = PromptVariant::kNoComment;
  backend_->Reply("Go to object_1.")
      .Reply("def question():\n    return ltl_eventually(ap(\"object_1\"))\n");
  auto third = t->Translate(other);
  ASSERT_TRUE(third.ok());
  EXPECT_FALSE(third->cached);
  EXPECT_EQ(backend_->calls(), calls + 2);
}

TEST_F(TranslatorTest, FailuresAreNotCached) {
  auto t = Make();
  backend_->Fail(absl::UnavailableError("down"));
  ASSERT_EQ(t->Translate(Request())->status, TranslationStatus::kLlmUnavailable);
  EXPECT_EQ(t->cache_size(), 0u);
}

TEST_F(TranslatorTest, SelfConsistencyLargestEquivalenceGroupWins) {
  backend_->Reply("Go to object_1 and object_2.")
      .Reply("def question():\n    return ltl_eventually(ap(\"object_1\"))\n")
      .Reply(
          "def question():\n    return ltl_and(ltl_eventually(ap(\"object_1\")), "
          "ltl_eventually(ap(\"object_2\")))\n")
      .Reply(
          "def question():\n    return ltl_and(ltl_eventually(ap(\"object_2\")), "
          "ltl_eventually(ap(\"object_1\")))\n")
      .Reply("nonsense")  // the fourth sample fails three times
      .Reply("nonsense")
      .Reply("nonsense");
  auto req = Request("Go to the chair and the tv.");
  req.samples = 4;
  auto r = Make()->Translate(req);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kOk);
  EXPECT_EQ(r->votes, 2);
  EXPECT_EQ(r->formula, F("F chair & F tv"));  // the group's first member
  EXPECT_EQ(r->attempts.size(), 6u);
  for (const auto& req_sent : backend_->requests()) {
    if (IsCodegenPrompt(req_sent)) {
      EXPECT_GT(req_sent.temperature, 0);
    }
  }
}

TEST_F(TranslatorTest, DirectModeParsesAndReasksOnSyntaxErrors) {
  backend_->Reply("Go to object_2, then object_1.")
      .Reply("LTL: F(object_2 & F object_1")
      .Reply("```\nF(object_2 & F object_1) & (!object_1 U object_2)\n```");
  auto req = Request();
  req.mode = TranslateMode::kDirect;
  auto r = Make()->Translate(req);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->status, TranslationStatus::kOk) << r->message;
  EXPECT_EQ(r->formula, F("F(tv & F chair) & (!chair U tv)"));
  ASSERT_EQ(r->attempts.size(), 2u);
  EXPECT_THAT(r->attempts[0].error, HasSubstr("does not parse"));
  EXPECT_THAT(Prompt(1), Not(HasSubstr("def question")));
  EXPECT_THAT(Prompt(2), HasSubstr("F(object_2 & F object_1\n"));
  EXPECT_THAT(Prompt(2), HasSubstr(r->attempts[0].error));
}

TEST_F(TranslatorTest, BadRequestsAreInvalidArgument) {
  auto t = Make();
  EXPECT_TRUE(absl::IsInvalidArgument(t->Translate(Request("  ")).status()));
  auto dup = Request();
  dup.objects = {"chair", "chair"};
  EXPECT_TRUE(absl::IsInvalidArgument(t->Translate(dup).status()));
  auto none = Request();
  none.objects.clear();
  EXPECT_TRUE(absl::IsInvalidArgument(t->Translate(none).status()));
  auto zero = Request();
  zero.samples = 0;
  EXPECT_TRUE(absl::IsInvalidArgument(t->Translate(zero).status()));
  auto domain = Request();
  domain.domain = "no-such-domain";
  EXPECT_TRUE(absl::IsInvalidArgument(t->Translate(domain).status()));
  EXPECT_EQ(backend_->calls(), 0);
}

TEST_F(TranslatorTest, ConcurrentTranslationsShareOneTranslator) {
  // The responder answers by looking at the prompt, so concurrent calls cannot mix replies up.
  const std::vector<std::string> objects = {"chair", "tv", "sofa", "door"};
  backend_->SetResponder([&](const llm::ChatRequest& r) -> absl::StatusOr<std::string> {
    const std::string& p = r.messages.back().content;
    if (IsObjectPrompt(r)) return testing::Rephrase(testing::InputText(p), objects);
    const std::size_t q = p.rfind("def question():");
    const std::size_t id = p.find("object_", q);
    return absl::StrCat("def question():\n    return ltl_eventually(ap(\"", p.substr(id, 8),
                        "\"))\n");
  });
  auto t = Make();
  std::vector<std::thread> threads;
  std::atomic<int> ok{0};
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([&, i] {
      TranslateRequest req;
      req.objects = objects;
      req.instruction = absl::StrCat("Go to the ", objects[i % 4], " (run ", i, ").");
      auto r = t->Translate(req);
      if (r.ok() && r->status == TranslationStatus::kOk &&
          r->formula == ltl::Formula::Finally(ltl::Formula::Ap(objects[i % 4]))) {
        ++ok;
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(ok.load(), 8);
}

}  // namespace
}  // namespace ltlcg::translate
