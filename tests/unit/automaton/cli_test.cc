// The `ltlcg ltl ...` command-line contract of issue 2, section 5: outputs and exit codes of
// the real binary (LTLCG_BIN_DIR/ltlcg).
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/strings/str_split.h"
#include "core/automaton/lasso_word.h"
#include "core/ltl/lasso_eval.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/unit/automaton/test_util.h"

namespace ltlcg::automaton {
namespace {

struct Outcome {
  int exit_code;
  std::string out, err;
};

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Outcome Ltlcg(const std::vector<std::string>& args, const std::string& stdin_text = "") {
  const auto dir =
      std::filesystem::temp_directory_path() / ("ltlcg_cli_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "in") << stdin_text;
  std::string cmd = ShellQuote(std::string(LTLCG_BIN_DIR) + "/ltlcg");
  for (const auto& a : args) cmd += " " + ShellQuote(a);
  cmd += " < " + ShellQuote((dir / "in").string()) + " > " + ShellQuote((dir / "out").string()) +
         " 2> " + ShellQuote((dir / "err").string());
  const int status = std::system(cmd.c_str());
  Outcome o{WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadFile(dir / "out"),
            ReadFile(dir / "err")};
  std::filesystem::remove_all(dir);
  return o;
}

TEST(Cli, Parse) {
  EXPECT_EQ(Ltlcg({"ltl", "parse", "F (a & F(b))"}).out, "F(a & F b)\n");
  EXPECT_EQ(Ltlcg({"ltl", "parse", "--out", "lbt", "F(a & F b)"}).out, "F & a F b\n");
  EXPECT_EQ(Ltlcg({"ltl", "parse", "--syntax", "lbt", "U ! a b"}).out, "!a U b\n");
  EXPECT_EQ(Ltlcg({"ltl", "parse", "--dialect", "cleanup", "G ! X"}).out, "G !\"X\"\n");
  const Outcome bad = Ltlcg({"ltl", "parse", "F (a"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(bad.out.empty());
  EXPECT_NE(bad.err.find("column"), std::string::npos) << bad.err;
  EXPECT_EQ(Ltlcg({"ltl", "parse", "--bogus", "a"}).exit_code, 2);
  EXPECT_EQ(Ltlcg({"ltl", "parse"}).exit_code, 2);
}

TEST(Cli, AcceptsFollowsTheSemanticsDocument) {
  EXPECT_EQ(Ltlcg({"ltl", "accepts", "F a", "b;a"}).out, "accept\n");
  EXPECT_EQ(Ltlcg({"ltl", "accepts", "F a", "b;b"}).out, "reject\n");
  EXPECT_EQ(Ltlcg({"ltl", "accepts", "F(a & F b)", "a;;b"}).out, "accept\n");
  EXPECT_EQ(Ltlcg({"ltl", "accepts", "X a", "a"}).out, "accept\n");
  const Outcome r = Ltlcg({"ltl", "accepts", "F a", "b;b"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(Ltlcg({"ltl", "accepts", "F a", "a b"}).exit_code, 2);
  EXPECT_EQ(Ltlcg({"ltl", "accepts", "F a"}).exit_code, 2);
}

TEST(Cli, EquivPrintsAVerifiedWitness) {
  EXPECT_EQ(Ltlcg({"ltl", "equiv", "!(a U b)", "!a R !b"}).out, "equivalent\n");
  const Outcome d = Ltlcg({"ltl", "equiv", "F G a", "G F a"});
  EXPECT_EQ(d.exit_code, 0);
  std::vector<std::string> lines = absl::StrSplit(d.out, '\n');
  ASSERT_GE(lines.size(), 2u) << d.out;
  EXPECT_EQ(lines[0], "different");
  auto w = ParseLasso(lines[1]);
  ASSERT_TRUE(w.ok()) << lines[1];
  EXPECT_NE(ltl::EvaluateOnLasso(testing::Parse("F G a"), w->prefix, w->loop),
            ltl::EvaluateOnLasso(testing::Parse("G F a"), w->prefix, w->loop));
  EXPECT_EQ(Ltlcg({"ltl", "equiv", "F a", "(("}).exit_code, 2);
}

TEST(Cli, DfaFormats) {
  const Outcome j = Ltlcg({"ltl", "dfa", "F a & G !b"});
  EXPECT_EQ(j.exit_code, 0);
  auto dfa = nlohmann::json::parse(j.out);
  EXPECT_EQ(dfa["num_states"].get<int>(), 3);
  EXPECT_EQ(Ltlcg({"ltl", "dfa", "F a", "--format", "hoa"}).out.rfind("HOA: v1", 0), 0u);
  EXPECT_EQ(Ltlcg({"ltl", "dfa", "F a", "--format", "dot"}).out.rfind("digraph", 0), 0u);
  EXPECT_EQ(Ltlcg({"ltl", "dfa", "F a", "--format", "xml"}).exit_code, 2);
  auto lazy = nlohmann::json::parse(Ltlcg({"ltl", "dfa", "F a", "--letters", ";a,door"}).out);
  EXPECT_EQ(lazy["letters"].size(), 2u);
}

TEST(Cli, CheckJsonlAnswersEveryLineAndSurvivesBadInput) {
  const std::string input =
      R"j({"op":"accepts","formula":"F a","word":[["b"],["a"]]})j"
      "\n"
      R"j({"op":"accepts","formula":"F(a & X b)","word":[["a","b"],[],["c"]]})j"
      "\n"
      R"j({"op":"equiv","f1":"F G a","f2":"G F a"})j"
      "\n"
      "this is not json\n"
      R"j({"op":"equiv","f1":"a U b","f2":"(("})j"
      "\n"
      R"j({"op":"equiv","f1":"a W b","f2":"(a U b) | G a","id":7})j"
      "\n"
      R"j({"op":"parse","formula":"& F a G b","out":"spot"})j"
      "\n"
      R"j({"op":"sat","formula":"F a & G !a"})j"
      "\n"
      R"j({"op":"frobnicate"})j"
      "\n"
      R"j({"op":"accepts","formula":"F a","word":[]})j"
      "\n"
      R"j({"op":"parse","formula":"a","syntax":3})j"
      "\n";
  const Outcome o = Ltlcg({"ltl", "check", "--jsonl"}, input);
  EXPECT_EQ(o.exit_code, 0);
  std::vector<nlohmann::json> results;
  for (absl::string_view line : absl::StrSplit(o.out, '\n', absl::SkipEmpty())) {
    results.push_back(nlohmann::json::parse(line));
  }
  ASSERT_EQ(results.size(), 11u) << o.out;
  EXPECT_EQ(results[0], nlohmann::json::parse(R"j({"accept":true})j"));
  EXPECT_EQ(results[1], nlohmann::json::parse(R"j({"accept":false})j"));
  EXPECT_EQ(results[2]["equivalent"], false);
  auto w = ParseLasso(results[2]["witness"].get<std::string>());
  ASSERT_TRUE(w.ok());
  EXPECT_NE(ltl::EvaluateOnLasso(testing::Parse("F G a"), w->prefix, w->loop),
            ltl::EvaluateOnLasso(testing::Parse("G F a"), w->prefix, w->loop));
  EXPECT_TRUE(results[3].contains("error"));
  EXPECT_TRUE(results[4].contains("error"));
  EXPECT_EQ(results[5]["equivalent"], true);
  EXPECT_EQ(results[5]["id"], 7);
  EXPECT_EQ(results[6]["formula"], "F a & G b");
  EXPECT_EQ(results[7]["satisfiable"], false);
  for (int i : {8, 9, 10}) EXPECT_TRUE(results[i].contains("error")) << results[i];
  EXPECT_EQ(Ltlcg({"ltl", "check"}).exit_code, 2);
}

}  // namespace
}  // namespace ltlcg::automaton
