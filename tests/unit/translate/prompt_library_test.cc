#include "core/translate/prompt_library.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/ltl/parser.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/unit/translate/test_util.h"

namespace ltlcg::translate {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::map<std::string, std::string> RepoFiles() {
  namespace fs = std::filesystem;
  const fs::path dir = LTLCG_SOURCE_DIR "/prompts";
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path());
    std::stringstream buf;
    buf << in.rdbuf();
    files[fs::relative(e.path(), dir).generic_string()] = buf.str();
  }
  return files;
}

TEST(PromptLibrary, RepositoryPromptsLoadWithEveryDomain) {
  auto lib = testing::RepoPrompts();
  EXPECT_THAT(lib->DomainNames(),
              ::testing::IsSupersetOf({"indoor", "drone", "cleanup", "pick", "gtb"}));
  EXPECT_EQ(lib->version().size(), 16u);
  // The paper's example counts for the data-set domains.
  EXPECT_EQ((*lib->Domain("drone"))->examples.size(), 20u);
  EXPECT_EQ((*lib->Domain("cleanup"))->examples.size(), 12u);
  EXPECT_EQ((*lib->Domain("pick"))->examples.size(), 5u);
  EXPECT_EQ((*lib->Domain("drone"))->objects.size(), 12u);
  EXPECT_FALSE(lib->Domain("kitchen-sink").ok());
}

TEST(PromptLibrary, IndoorSequencingExampleForbidsTheLaterObjectFirst) {
  auto d = *testing::RepoPrompts()->Domain("indoor");
  // example_2 is "Go to object_3, then go to object_1": F(o3 & F o1) & (!o1 U o3).
  auto expected = ltl::ParseFormula("F(object_3 & F object_1) & (!object_1 U object_3)");
  ASSERT_TRUE(expected.ok());
  EXPECT_EQ(d->examples[1].formula, *expected);
}

TEST(PromptLibrary, CodegenPromptFollowsThePaperStructure) {
  auto lib = testing::RepoPrompts();
  auto d = *lib->Domain("indoor");
  const std::string p = lib->Codegen(*d, PromptVariant::kFull, "Go to object_1.", {});
  EXPECT_THAT(p, HasSubstr("from ltl_operators import ap"));
  for (const char* fn : {"ltl_and", "ltl_or", "ltl_not", "ltl_next", "ltl_until", "ltl_eventually",
                         "ltl_always", "ltl_imply", "ltl_equiv"}) {
    EXPECT_THAT(p, HasSubstr(fn));
  }
  EXPECT_THAT(p, HasSubstr("def example_1():"));
  EXPECT_THAT(p, HasSubstr("# explanation of the instruction:"));
  EXPECT_THAT(p, HasSubstr("def question():\n    \"\"\"\n    Go to object_1.\n    \"\"\""));
  EXPECT_THAT(p, Not(HasSubstr("previous answer")));
  EXPECT_THAT(p, Not(HasSubstr("{"))) << "no unrendered placeholder";
}

TEST(PromptLibrary, RetryCarriesPreviousAnswerAndFailureReason) {
  auto lib = testing::RepoPrompts();
  auto d = *lib->Domain("indoor");
  RetryNote retry{"def question():\n    return ltl_release(a, b)",
                  "NameError: name 'ltl_release' is not defined (line 2)"};
  const std::string p = lib->Codegen(*d, PromptVariant::kFull, "Go to object_1.", retry);
  EXPECT_THAT(p, HasSubstr("Your previous answer was:\n    def question():\n        return "
                           "ltl_release(a, b)"));
  EXPECT_THAT(p, HasSubstr("NameError: name 'ltl_release' is not defined (line 2)"));
  // The retry note sits inside the question's docstring, which stays closed exactly once.
  const std::size_t q = p.find("def question():");
  ASSERT_NE(q, std::string::npos);
  std::string tail = p.substr(q);
  std::size_t quotes = 0;
  for (std::size_t at = tail.find("\"\"\""); at != std::string::npos;
       at = tail.find("\"\"\"", at + 3)) {
    ++quotes;
  }
  EXPECT_EQ(quotes, 2u);
}

TEST(PromptLibrary, VariantsDropExplanationsOrComments) {
  auto lib = testing::RepoPrompts();
  auto d = *lib->Domain("indoor");
  const std::string no_expl = lib->Codegen(*d, PromptVariant::kNoExplanation, "x", {});
  const std::string no_cmt = lib->Codegen(*d, PromptVariant::kNoComment, "x", {});
  const std::string full = lib->Codegen(*d, PromptVariant::kFull, "x", {});
  EXPECT_THAT(no_expl, Not(HasSubstr("# explanation of the instruction:\n    # object_1")));
  EXPECT_THAT(no_expl, HasSubstr("# at(object_"));
  EXPECT_THAT(no_cmt, HasSubstr("# explanation of the instruction:"));
  EXPECT_THAT(no_cmt, Not(HasSubstr("# at(object_")));
  EXPECT_LT(no_expl.size(), full.size());
  EXPECT_LT(no_cmt.size(), full.size());
}

TEST(PromptLibrary, DirectPromptShowsTheExamplesAsFormulas) {
  auto lib = testing::RepoPrompts();
  auto d = *lib->Domain("indoor");
  const std::string p = lib->Direct(*d, FormatObjectIds({"chair", "tv"}), "Go to object_2.", {});
  EXPECT_THAT(p,
              HasSubstr("Instruction: Reach object_2 and object_1.\nLTL: F object_2 & F object_1"));
  EXPECT_THAT(p, HasSubstr("'object_2' : 'tv'"));
  EXPECT_THAT(p, HasSubstr("Instruction: Go to object_2.\nLTL:"));
}

TEST(PromptLibrary, ObjectIdentificationPrompt) {
  auto lib = testing::RepoPrompts();
  auto d = *lib->Domain("indoor");
  const std::string p =
      lib->ObjectIdentification(*d, FormatObjectIds({"chair", "tv"}), "Watch tv.", {});
  EXPECT_THAT(p, HasSubstr("'object_1' : 'chair'\n'object_2' : 'tv'"));
  EXPECT_TRUE(absl::EndsWith(p, "Input text: Watch tv.\nOutput text:\n"));
}

TEST(PromptLibrary, VersionChangesWithAnyFile) {
  auto files = RepoFiles();
  auto a = PromptLibrary::FromFiles(files);
  ASSERT_TRUE(a.ok()) << a.status();
  files["examples/indoor/notes.txt"] += "One more note.\n";
  auto b = PromptLibrary::FromFiles(files);
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_NE((*a)->version(), (*b)->version());
  EXPECT_EQ((*a)->version(), testing::RepoPrompts()->version());
}

TEST(PromptLibrary, BadPromptSetsFailAtLoadTime) {
  {
    auto files = RepoFiles();
    files["codegen.txt"] += "{object_name}";
    auto lib = PromptLibrary::FromFiles(files);
    ASSERT_FALSE(lib.ok());
    EXPECT_THAT(lib.status().message(), HasSubstr("unknown placeholder {object_name}"));
  }
  {
    auto files = RepoFiles();
    files.erase("failure_reason.txt");
    auto lib = PromptLibrary::FromFiles(files);
    ASSERT_FALSE(lib.ok());
    EXPECT_THAT(lib.status().message(), HasSubstr("failure_reason.txt is missing"));
  }
  {
    auto files = RepoFiles();
    files["examples/indoor/codegen.py"] +=
        "\n\ndef example_99():\n    \"\"\"\n    Broken.\n    \"\"\"\n    return ltl_release(1)\n";
    auto lib = PromptLibrary::FromFiles(files);
    ASSERT_FALSE(lib.ok());
    EXPECT_THAT(lib.status().message(), HasSubstr("example_99"));
    EXPECT_THAT(lib.status().message(), HasSubstr("ltl_release"));
  }
  {
    auto files = RepoFiles();
    for (auto it = files.begin(); it != files.end();) {
      it = it->first.rfind("examples/indoor/", 0) == 0 ? files.erase(it) : std::next(it);
    }
    EXPECT_FALSE(PromptLibrary::FromFiles(files).ok());
  }
  EXPECT_FALSE(PromptLibrary::LoadDir("/nonexistent/prompts").ok());
}

}  // namespace
}  // namespace ltlcg::translate
