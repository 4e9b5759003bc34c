// The translation evaluations (core/eval eng2ltl.h, tiers.h, translation_scoring.h) with the
// scripted backend: loading and validation, verdicts, the per-tier report and the data-set
// proposition mapping.
#include <filesystem>
#include <fstream>

#include "absl/strings/str_cat.h"
#include "core/eval/eng2ltl.h"
#include "core/eval/tiers.h"
#include "core/ltl/parser.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/unit/translate/test_util.h"

namespace ltlcg::eval {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path TempFile(const std::string& name, const std::string& content) {
  const fs::path dir = fs::temp_directory_path() / absl::StrCat("ltlcg-eval-nl-", getpid());
  fs::create_directories(dir / fs::path(name).parent_path());
  std::ofstream(dir / name) << content;
  return dir / name;
}

TEST(TranslationScoring, Verdicts) {
  const ltl::Formula ref = *ltl::ParseFormula("F a");
  translate::TranslationResult ok;
  ok.formula = ref;
  ok.formula_spot = "F a";
  EXPECT_EQ(ScoreTranslation(ok, ref).verdict, Verdict::kCorrect);
  translate::TranslationResult syntax;
  syntax.status = translate::TranslationStatus::kSyntaxFailure;
  EXPECT_EQ(ScoreTranslation(syntax, ref).verdict, Verdict::kSyntacticFailure);
  translate::TranslationResult unknown;
  unknown.status = translate::TranslationStatus::kUnknownObject;
  EXPECT_EQ(ScoreTranslation(unknown, ref).verdict, Verdict::kSemanticFailure);
  translate::TranslationResult down;
  down.status = translate::TranslationStatus::kLlmUnavailable;
  EXPECT_EQ(ScoreTranslation(down, ref).verdict, Verdict::kError);
  auto cut = ScoreTranslation(absl::DeadlineExceededError("late"), ref);
  EXPECT_EQ(cut.verdict, Verdict::kError);
  EXPECT_EQ(cut.status, "DEADLINE_EXCEEDED");
}

TEST(TranslationScoring, MeanStdAndParallelFor) {
  const MeanStd m = ComputeMeanStd({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.std, 1.118033988749895, 1e-12);
  std::vector<int> hit(50, 0);
  int last_done = 0;
  ParallelFor(
      50, 4, [&](int i) { ++hit[i]; }, [&](int done) { last_done = done; });
  for (int h : hit) EXPECT_EQ(h, 1);
  EXPECT_EQ(last_done, 50);
}

TEST(Tiers, LoadValidatesEveryLine) {
  auto good =
      LoadTierCases(TempFile("good.jsonl",
                             "{\"tier\":1,\"instruction\":\"Visit the chair\","
                             "\"objects\":[\"chair\",\"tv\"],\"reference\":\"F chair\"}\n"));
  ASSERT_TRUE(good.ok()) << good.status();
  EXPECT_EQ((*good)[0].objects.size(), 2u);
  auto bad_ref =
      LoadTierCases(TempFile("bad.jsonl",
                             "\n{\"tier\":2,\"instruction\":\"x\",\"objects\":[\"chair\"],"
                             "\"reference\":\"F lamp\"}\n"));
  ASSERT_FALSE(bad_ref.ok());
  EXPECT_THAT(bad_ref.status().message(), HasSubstr("bad.jsonl:2"));
  EXPECT_THAT(bad_ref.status().message(), HasSubstr("'lamp'"));
  EXPECT_FALSE(LoadTierCases(TempFile("syntax.jsonl", "{\"tier\":1,")).ok());
  EXPECT_FALSE(LoadTierCases("/nonexistent.jsonl").ok());
}

TEST(Tiers, ReportPerTier) {
  const std::vector<std::string> objects = {"chair", "tv"};
  auto backend = std::make_shared<llm::ScriptedBackend>();
  backend->SetResponder([&](const llm::ChatRequest& r) -> absl::StatusOr<std::string> {
    const std::string& p = r.messages.back().content;
    if (translate::testing::IsObjectPrompt(r)) {
      return translate::testing::Rephrase(translate::testing::InputText(p), objects);
    }
    const std::string question = p.substr(p.rfind("def question():"));
    if (question.find("Visit object_1") != std::string::npos) {
      return std::string("def question():\n    return ltl_eventually(ap(\"object_1\"))\n");
    }
    if (question.find("Avoid object_2") != std::string::npos) {
      return std::string("no code at all");  // syntactic failure after the retries
    }
    return std::string("def question():\n    return ltl_eventually(ap(\"object_2\"))\n");
  });
  const fs::path cases = TempFile(
      "tiers.jsonl",
      "{\"tier\":1,\"instruction\":\"Visit chair\",\"objects\":[\"chair\",\"tv\"],"
      "\"reference\":\"F chair\"}\n"
      "{\"tier\":2,\"instruction\":\"Avoid tv\",\"objects\":[\"chair\",\"tv\"],"
      "\"reference\":\"G !tv\"}\n"
      "{\"tier\":2,\"instruction\":\"Watch tv, then chair\",\"objects\":[\"chair\",\"tv\"],"
      "\"reference\":\"F(tv & F chair)\"}\n");
  translate::Translator t(backend, translate::testing::RepoPrompts());
  TiersOptions opts;
  opts.cases_path = cases.string();
  auto report = RunTiers(t, opts);
  ASSERT_TRUE(report.ok()) << report.status();
  const auto j = report->ToJson();
  ASSERT_EQ(j["tiers"].size(), 2u);
  EXPECT_EQ(j["tiers"][0]["tier"], 1);
  EXPECT_EQ(j["tiers"][0]["correct"], 1);
  EXPECT_EQ(j["tiers"][1]["syntactic_failure"], 1);
  EXPECT_EQ(j["tiers"][1]["semantic_failure"], 1);
  EXPECT_EQ(j["total"]["cases"], 3);
  EXPECT_TRUE(j["total"]["runtime_s"].contains("std"));
  EXPECT_EQ(j["cases"][1]["attempts"], 3);
  // The report says how the cases were translated.
  EXPECT_EQ(j["mode"], "codegen");
  EXPECT_EQ(j["variant"], "full");
  EXPECT_EQ(j["samples"], 1);
}

TEST(Eng2Ltl, DatasetPropositionsMapToThePromptObjects) {
  auto lib = translate::testing::RepoPrompts();
  for (const char* domain : {"drone", "cleanup", "pick"}) {
    auto names = DatasetObjectNames(domain);
    ASSERT_TRUE(names.ok()) << domain;
    std::vector<std::string> mapped;
    for (const auto& [letter, name] : *names) mapped.push_back(name);
    auto objects = (*lib->Domain(domain))->objects;
    std::sort(mapped.begin(), mapped.end());
    std::sort(objects.begin(), objects.end());
    EXPECT_EQ(mapped, objects) << domain;
  }
}

TEST(Eng2Ltl, ScoresAgainstRawLtlWithMappedPropositions) {
  const fs::path golden = TempFile("data/cleanup/golden.jsonl",
                                   "{\"natural\":\"go to the blue room\",\"raw_ltl\":\"F B\"}\n"
                                   "{\"natural\":\"go to the chair room\",\"raw_ltl\":\"F X\"}\n"
                                   "{\"natural\":\"go to the red room\",\"raw_ltl\":\"F R\"}\n");
  auto backend = std::make_shared<llm::ScriptedBackend>();
  const auto objects = (*translate::testing::RepoPrompts()->Domain("cleanup"))->objects;
  backend->SetResponder([&](const llm::ChatRequest& r) -> absl::StatusOr<std::string> {
    const std::string& p = r.messages.back().content;
    if (translate::testing::IsObjectPrompt(r)) {
      std::string in = translate::testing::InputText(p);
      if (in == "go to the blue room") return std::string("go to object_1");
      if (in == "go to the chair room") return std::string("go to object_5");
      return std::string("go to object_2");
    }
    const std::size_t q = p.rfind("def question():");
    const std::size_t id = p.find("object_", q);
    // object_2 (red_room) is answered with the blue room on purpose: a semantic failure.
    std::string answer = p.substr(id, 8) == "object_2" ? "object_1" : p.substr(id, 8);
    return absl::StrCat("def question():\n    return ltl_eventually(ap(\"", answer, "\"))\n");
  });
  translate::Translator t(backend, translate::testing::RepoPrompts());
  Eng2LtlOptions opts;
  opts.domain = "cleanup";
  opts.data_dir = golden.parent_path().parent_path().string();
  opts.concurrency = 2;
  auto report = RunEng2Ltl(t, opts);
  ASSERT_TRUE(report.ok()) << report.status();
  const auto j = report->ToJson();
  EXPECT_EQ(j["summary"]["cases"], 3);
  EXPECT_EQ(j["summary"]["correct"], 2);
  EXPECT_EQ(j["summary"]["semantic_failure"], 1);
  EXPECT_EQ(j["cases"][1]["reference"], "F blue_room_with_chair");
  EXPECT_EQ(j["cases"][2]["verdict"], "semantic");
  EXPECT_EQ(j["mode"], "codegen");
  EXPECT_EQ(j["samples"], 1);

  opts.limit = 2;
  opts.seed = 5;
  auto sampled = RunEng2Ltl(t, opts);
  ASSERT_TRUE(sampled.ok());
  EXPECT_EQ(sampled->cases.size(), 2u);
  EXPECT_LT(sampled->cases[0].line, sampled->cases[1].line);  // kept in file order
  opts.domain = "kitchen";
  EXPECT_FALSE(RunEng2Ltl(t, opts).ok());
}

}  // namespace
}  // namespace ltlcg::eval
