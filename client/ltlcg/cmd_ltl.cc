// `ltlcg ltl ...`: formulas and automata from the command line (issue 2, section 5).
//
//   ltlcg ltl parse [--syntax auto|spot|lbt] [--dialect drone|cleanup|pick] [--out spot|lbt] F
//   ltlcg ltl dfa F [--format json|dot|hoa] [--letters 'a;a,b;']   (default: full alphabet)
//   ltlcg ltl accepts F WORD          prints accept | reject   (WORD e.g. 'a,b;;c')
//   ltlcg ltl equiv F1 F2             prints equivalent | different + a lasso word
//   ltlcg ltl sat F                   prints satisfiable + a lasso word | unsatisfiable
//   ltlcg ltl check --jsonl           one JSON request a line on stdin, one result a line out
//
// Every command taking formulas also takes --syntax and --dialect. Exit codes: 0 done (also
// for "reject" / "different"), 2 bad input (syntax errors, bad words, unknown flags), 1 other
// failures (automaton limits).
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "client/ltlcg/args.h"
#include "client/ltlcg/command_registry.h"
#include "core/automaton/build_planning_dfa.h"
#include "core/automaton/dfa_io.h"
#include "core/automaton/equivalence.h"
#include "core/automaton/lasso_word.h"
#include "core/automaton/readable_obligations.h"
#include "core/ltl/dialects.h"
#include "core/ltl/parser.h"
#include "core/ltl/printer.h"
#include "nlohmann/json.hpp"

namespace ltlcg::cli {
namespace {

using nlohmann::json;

int ExitCodeFor(const absl::Status& s) {
  return s.code() == absl::StatusCode::kInvalidArgument ? kExitBadInput : kExitFailure;
}

int Fail(const absl::Status& s) {
  std::cerr << "ltlcg ltl: " << s.message() << "\n";
  return ExitCodeFor(s);
}

int Usage(const char* usage, const std::string& problem = "") {
  if (!problem.empty()) std::cerr << "ltlcg ltl: " << problem << "\n";
  std::cerr << "usage: " << usage << "\n";
  return kExitBadInput;
}

// Parse options from a syntax name ("" = auto) and an optional data-set dialect.
absl::StatusOr<ltl::ParseOptions> ParseOptionsFor(const std::string& syntax,
                                                  const std::string& dialect) {
  ltl::ParseOptions options;
  if (!dialect.empty()) {
    auto d = ltl::DatasetDialect(dialect);
    if (!d.ok()) return d.status();
    options = *std::move(d);
  }
  if (!syntax.empty()) {
    auto s = ltl::ParseSyntaxName(syntax);
    if (!s.ok()) return s.status();
    options.syntax = *s;
  }
  return options;
}

absl::StatusOr<ltl::Formula> ParseWith(const std::string& text, const ltl::ParseOptions& o) {
  auto f = ltl::ParseFormula(text, o);
  if (!f.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("cannot parse '", text, "': ", f.status().message()));
  }
  return f;
}

// Flags shared by every command that reads formulas.
const std::set<std::string> kFormulaFlags = {"syntax", "dialect"};

std::set<std::string> With(std::set<std::string> flags, std::initializer_list<std::string> more) {
  flags.insert(more.begin(), more.end());
  return flags;
}

// Parses argv, checks the positional count and the shared flags.
struct Invocation {
  Args args;
  ltl::ParseOptions parse;
  std::vector<ltl::Formula> formulas;  // the first `num_formulas` positionals
};

std::optional<int> Prepare(const std::vector<std::string>& argv, const char* usage,
                           const std::set<std::string>& flags, std::size_t positionals,
                           std::size_t num_formulas, Invocation* inv) {
  auto args = Args::Parse(argv, flags);
  if (!args.ok()) return Usage(usage, std::string(args.status().message()));
  inv->args = *std::move(args);
  if (inv->args.positional().size() != positionals) return Usage(usage);
  auto options = ParseOptionsFor(inv->args.GetOr("syntax", ""), inv->args.GetOr("dialect", ""));
  if (!options.ok()) return Fail(options.status());
  inv->parse = *std::move(options);
  for (std::size_t i = 0; i < num_formulas; ++i) {
    auto f = ParseWith(inv->args.positional()[i], inv->parse);
    if (!f.ok()) return Fail(f.status());
    inv->formulas.push_back(*f);
  }
  return std::nullopt;
}

absl::StatusOr<std::string> Print(const ltl::Formula& f, const std::string& out) {
  if (out == "spot") return ltl::ToSpot(f);
  if (out == "lbt") return ltl::ToLbt(f);
  return absl::InvalidArgumentError(
      absl::StrCat("output syntax must be spot or lbt, not '", out, "'"));
}

// The automaton with its states' obligations, as the text forms show them.
absl::StatusOr<automaton::PlanningDfa> BuildDfa(const ltl::Formula& f,
                                                const std::optional<std::string>& letters) {
  absl::StatusOr<automaton::PlanningDfa> dfa;
  if (!letters) {
    dfa = automaton::BuildPlanningDfaFullAlphabet(f);
  } else {
    auto parsed = automaton::ParseLetters(*letters);
    if (!parsed.ok()) return parsed.status();
    dfa = automaton::BuildPlanningDfa(f, *std::move(parsed));
  }
  if (dfa.ok()) dfa->obligations = automaton::ReadableObligations(f, *dfa);
  return dfa;
}

absl::StatusOr<std::string> FormatDfa(const automaton::PlanningDfa& dfa, const std::string& format,
                                      const ltl::Formula& f) {
  if (format == "json") return automaton::DfaToJson(dfa);
  if (format == "dot") return automaton::DfaToDot(dfa);
  if (format == "hoa") return automaton::DfaToHoa(dfa, ltl::ToSpot(f));
  return absl::InvalidArgumentError(
      absl::StrCat("--format must be json, dot or hoa, not '", format, "'"));
}

int ParseCommand(const std::vector<std::string>& argv) {
  constexpr const char* kUsage =
      "ltlcg ltl parse [--syntax auto|spot|lbt] [--dialect drone|cleanup|pick] [--out spot|lbt] "
      "FORMULA";
  Invocation inv;
  if (auto code = Prepare(argv, kUsage, With(kFormulaFlags, {"out"}), 1, 1, &inv)) return *code;
  auto text = Print(inv.formulas[0], inv.args.GetOr("out", "spot"));
  if (!text.ok()) return Fail(text.status());
  std::cout << *text << "\n";
  return kExitOk;
}

int DfaCommand(const std::vector<std::string>& argv) {
  constexpr const char* kUsage =
      "ltlcg ltl dfa FORMULA [--format json|dot|hoa] [--letters 'a;a,b;'] [--syntax ...]";
  Invocation inv;
  if (auto code = Prepare(argv, kUsage, With(kFormulaFlags, {"format", "letters"}), 1, 1, &inv)) {
    return *code;
  }
  auto dfa = BuildDfa(inv.formulas[0], inv.args.Get("letters"));
  if (!dfa.ok()) return Fail(dfa.status());
  auto text = FormatDfa(*dfa, inv.args.GetOr("format", "json"), inv.formulas[0]);
  if (!text.ok()) return Fail(text.status());
  std::cout << *text << (text->empty() || text->back() != '\n' ? "\n" : "");
  return kExitOk;
}

int AcceptsCommand(const std::vector<std::string>& argv) {
  constexpr const char* kUsage = "ltlcg ltl accepts FORMULA WORD   (WORD e.g. 'a,b;;c')";
  Invocation inv;
  if (auto code = Prepare(argv, kUsage, kFormulaFlags, 2, 1, &inv)) return *code;
  auto word = automaton::ParseLetters(inv.args.positional()[1]);
  if (!word.ok()) return Fail(word.status());
  auto verdict = automaton::AcceptsFiniteWord(inv.formulas[0], *word);
  if (!verdict.ok()) return Fail(verdict.status());
  std::cout << (*verdict ? "accept" : "reject") << "\n";
  return kExitOk;
}

int EquivCommand(const std::vector<std::string>& argv) {
  constexpr const char* kUsage = "ltlcg ltl equiv F1 F2";
  Invocation inv;
  if (auto code = Prepare(argv, kUsage, kFormulaFlags, 2, 2, &inv)) return *code;
  auto r = automaton::CheckEquivalence(inv.formulas[0], inv.formulas[1]);
  if (!r.ok()) return Fail(r.status());
  if (r->equivalent) {
    std::cout << "equivalent\n";
  } else {
    std::cout << "different\n" << automaton::FormatLasso(*r->witness) << "\n";
  }
  return kExitOk;
}

int SatCommand(const std::vector<std::string>& argv) {
  constexpr const char* kUsage = "ltlcg ltl sat FORMULA";
  Invocation inv;
  if (auto code = Prepare(argv, kUsage, kFormulaFlags, 1, 1, &inv)) return *code;
  auto model = automaton::FindModel(inv.formulas[0]);
  if (!model.ok()) return Fail(model.status());
  if (model->has_value()) {
    std::cout << "satisfiable\n" << automaton::FormatLasso(**model) << "\n";
  } else {
    std::cout << "unsatisfiable\n";
  }
  return kExitOk;
}

// --- batch mode -------------------------------------------------------------------------

absl::StatusOr<std::string> StringField(const json& request, const char* key) {
  auto it = request.find(key);
  if (it == request.end() || !it->is_string()) {
    return absl::InvalidArgumentError(absl::StrCat("missing string field \"", key, "\""));
  }
  return it->get<std::string>();
}

absl::StatusOr<ltl::Formula> FormulaField(const json& request, const char* key,
                                          const ltl::ParseOptions& options) {
  auto text = StringField(request, key);
  if (!text.ok()) return text.status();
  return ParseWith(*text, options);
}

// "word": [["a","b"],[],["c"]] or the WORD text form "a,b;;c".
absl::StatusOr<std::vector<ltl::Letter>> WordField(const json& request) {
  auto it = request.find("word");
  if (it == request.end()) return absl::InvalidArgumentError("missing field \"word\"");
  if (it->is_string()) return automaton::ParseLetters(it->get<std::string>());
  if (!it->is_array()) {
    return absl::InvalidArgumentError("\"word\" must be a list of letters (lists of strings)");
  }
  std::vector<ltl::Letter> word;
  for (const json& letter : *it) {
    if (!letter.is_array()) {
      return absl::InvalidArgumentError("\"word\" must be a list of letters (lists of strings)");
    }
    ltl::Letter l;
    for (const json& p : letter) {
      if (!p.is_string()) {
        return absl::InvalidArgumentError("a letter must list proposition names (strings)");
      }
      l.push_back(p.get<std::string>());
    }
    word.push_back(std::move(l));
  }
  return word;
}

absl::StatusOr<json> HandleRequest(const json& request) {
  if (!request.is_object()) return absl::InvalidArgumentError("a request must be a JSON object");
  auto op = StringField(request, "op");
  if (!op.ok()) return op.status();
  auto options = ParseOptionsFor(request.value("syntax", ""), request.value("dialect", ""));
  if (!options.ok()) return options.status();
  json out = json::object();
  if (*op == "accepts") {
    auto f = FormulaField(request, "formula", *options);
    if (!f.ok()) return f.status();
    auto word = WordField(request);
    if (!word.ok()) return word.status();
    auto verdict = automaton::AcceptsFiniteWord(*f, *word);
    if (!verdict.ok()) return verdict.status();
    out["accept"] = *verdict;
  } else if (*op == "equiv") {
    auto f1 = FormulaField(request, "f1", *options);
    if (!f1.ok()) return f1.status();
    auto f2 = FormulaField(request, "f2", *options);
    if (!f2.ok()) return f2.status();
    auto r = automaton::CheckEquivalence(*f1, *f2);
    if (!r.ok()) return r.status();
    out["equivalent"] = r->equivalent;
    if (!r->equivalent) {
      out["witness"] = automaton::FormatLasso(*r->witness);
      out["witness_satisfies"] = r->witness_satisfies_first ? "f1" : "f2";
    }
  } else if (*op == "sat") {
    auto f = FormulaField(request, "formula", *options);
    if (!f.ok()) return f.status();
    auto model = automaton::FindModel(*f);
    if (!model.ok()) return model.status();
    out["satisfiable"] = model->has_value();
    if (model->has_value()) out["witness"] = automaton::FormatLasso(**model);
  } else if (*op == "parse") {
    auto f = FormulaField(request, "formula", *options);
    if (!f.ok()) return f.status();
    auto text = Print(*f, request.value("out", "spot"));
    if (!text.ok()) return text.status();
    out["formula"] = *text;
  } else if (*op == "dfa") {
    auto f = FormulaField(request, "formula", *options);
    if (!f.ok()) return f.status();
    auto dfa = BuildDfa(*f, std::nullopt);
    if (!dfa.ok()) return dfa.status();
    out["dfa"] = json::parse(automaton::DfaToJson(*dfa));
  } else {
    return absl::InvalidArgumentError(
        absl::StrCat("unknown op '", *op, "' (accepts, equiv, sat, parse, dfa)"));
  }
  return out;
}

int CheckCommand(const std::vector<std::string>& argv) {
  constexpr const char* kUsage = "ltlcg ltl check --jsonl  < requests.jsonl";
  auto args = Args::Parse(argv, {}, {"jsonl"});
  if (!args.ok()) return Usage(kUsage, std::string(args.status().message()));
  if (!args->Has("jsonl") || !args->positional().empty()) return Usage(kUsage);
  for (std::string line; std::getline(std::cin, line);) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    json result;
    json request = json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (request.is_discarded()) {
      result = {{"error", "invalid JSON"}};
    } else {
      absl::StatusOr<json> r;
      try {
        r = HandleRequest(request);
      } catch (const json::exception& e) {  // e.g. "syntax": 3; nothing may escape the CLI
        r = absl::InvalidArgumentError(absl::StrCat("bad request field: ", e.what()));
      }
      result = r.ok() ? *r : json{{"error", std::string(r.status().message())}};
      if (request.is_object() && request.contains("id")) result["id"] = request["id"];
    }
    // Flushed per line so a driving process can interleave requests and answers.
    std::cout << result.dump(-1, ' ', false, json::error_handler_t::replace) << std::endl;
  }
  return kExitOk;
}

int LtlCommand(const std::vector<std::string>& argv) {
  return Usage("ltlcg ltl parse|dfa|accepts|equiv|sat|check ...",
               argv.empty() ? "" : "unknown subcommand '" + argv[0] + "'");
}

Registration reg_ltl("ltl", "formulas and automata: parse, dfa, accepts, equiv, sat, check",
                     LtlCommand);
Registration reg_parse("ltl parse", "print a formula: [--syntax auto|spot|lbt] [--out spot|lbt] F",
                       ParseCommand);
Registration reg_dfa("ltl dfa", "the planning automaton of F: [--format json|dot|hoa]", DfaCommand);
Registration reg_accepts("ltl accepts", "accept|reject a finite path word: F 'a,b;;c'",
                         AcceptsCommand);
Registration reg_equiv("ltl equiv", "LTL equivalence of F1 and F2, with a lasso if different",
                       EquivCommand);
Registration reg_sat("ltl sat", "LTL satisfiability of F, with a model", SatCommand);
Registration reg_check("ltl check", "batch mode: --jsonl requests on stdin, results on stdout",
                       CheckCommand);

}  // namespace
}  // namespace ltlcg::cli
