// `ltlcg translate`: one natural-language instruction -> LTL through the full pipeline
// (core/translate/translator.h) against any OpenAI-compatible endpoint.
//
//   ltlcg translate --llm-url URL --model M (--objects a,b,c | --map MAP.json)
//       --instruction TEXT [--mode codegen|direct] [--variant full|no-explanation|no-comment]
//       [--samples K] [--json] [--prompt-dir DIR] [--start COL,ROW [--safety-margin M]]
//
// --objects gives object_1, object_2, ... in that order; --map uses the map's propositions in
// the map's order, and with --start also checks that the planner can carry the task out.
// Prints the formula over object names (Spot syntax); --json prints one object with status,
// formula, formula_lbt, attempts (code-generation calls), code, rephrased and the rest of the
// result. Exit 0 on OK, 1 when the translation failed (status on stderr) or the LLM is
// unavailable, 2 on bad input.
#include <fstream>
#include <iostream>
#include <sstream>

#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "client/ltlcg/command_registry.h"
#include "client/ltlcg/translator_flags.h"
#include "core/map/map_json.h"
#include "core/plan/task_planner.h"
#include "nlohmann/json.hpp"

namespace ltlcg::cli {
namespace {

int Fail(const absl::Status& s) {
  std::cerr << "ltlcg translate: " << s.message() << "\n";
  return absl::IsInvalidArgument(s) || absl::IsNotFound(s) ? kExitBadInput : kExitFailure;
}

absl::StatusOr<map::Cell> ParseCell(const std::string& text) {
  std::vector<std::string> parts = absl::StrSplit(text, ',');
  map::Cell c;
  if (parts.size() != 2 || !absl::SimpleAtoi(parts[0], &c.col) ||
      !absl::SimpleAtoi(parts[1], &c.row)) {
    return absl::InvalidArgumentError("--start expects COL,ROW, e.g. 3,4");
  }
  return c;
}

nlohmann::json ResultJson(const translate::TranslationResult& r, const std::string& model) {
  nlohmann::json errors = nlohmann::json::array();
  for (const auto& a : r.attempts) errors.push_back(a.error);
  nlohmann::json attempt_codes = nlohmann::json::array();
  for (const auto& a : r.attempts) attempt_codes.push_back({{"code", a.code}, {"error", a.error}});
  return {{"status", translate::StatusName(r.status)},
          {"message", r.message},
          {"formula", r.formula_spot},
          {"formula_lbt", r.formula_lbt},
          {"attempts", r.attempts.size()},
          {"attempt_errors", errors},
          {"attempt_details", attempt_codes},
          {"code", r.code},
          {"rephrased", r.rephrased},
          {"object_ids", r.object_ids},
          {"llm_ms", r.llm_ms},
          {"llm_calls", r.llm_calls},
          {"prompt_tokens", r.prompt_tokens},
          {"completion_tokens", r.completion_tokens},
          {"votes", r.votes},
          {"cached", r.cached},
          {"model", model},
          {"prompt_version", r.prompt_version}};
}

int RunTranslate(const std::vector<std::string>& argv) {
  auto args = Args::Parse(
      argv, WithTranslatorFlags({"objects", "map", "instruction", "start", "safety-margin"}),
      {"json"});
  if (!args.ok()) return Fail(args.status());
  if (!args->positional().empty()) {
    return Fail(absl::InvalidArgumentError("unexpected argument '" + args->positional()[0] + "'"));
  }
  auto instruction = args->Get("instruction");
  if (!instruction) return Fail(absl::InvalidArgumentError("--instruction is required"));
  if (args->Has("objects") == args->Has("map")) {
    return Fail(absl::InvalidArgumentError("give exactly one of --objects and --map"));
  }
  if (args->Has("start") && !args->Has("map")) {
    return Fail(absl::InvalidArgumentError("--start needs --map"));
  }

  translate::TranslateRequest req;
  req.instruction = *instruction;
  std::shared_ptr<const plan::PreparedMap> prepared;
  if (auto objects = args->Get("objects")) {
    for (absl::string_view o : absl::StrSplit(*objects, ',', absl::SkipWhitespace())) {
      req.objects.emplace_back(absl::StripAsciiWhitespace(o));
    }
  } else {
    const std::string path = *args->Get("map");
    std::ifstream in(path, std::ios::binary);
    if (!in) return Fail(absl::InvalidArgumentError("cannot open map " + path));
    std::stringstream buf;
    buf << in.rdbuf();
    auto grid = map::ParseMapJson(buf.str());
    if (!grid.ok())
      return Fail(absl::InvalidArgumentError(path + ": " + std::string(grid.status().message())));
    req.objects = grid->Propositions();
    if (auto start = args->Get("start")) {
      auto cell = ParseCell(*start);
      if (!cell.ok()) return Fail(cell.status());
      auto margin = args->GetDouble("safety-margin", 0.0);
      if (!margin.ok()) return Fail(margin.status());
      auto p =
          plan::PrepareMap(std::make_shared<const map::SemanticGrid>(*std::move(grid)), *margin);
      if (!p.ok()) return Fail(p.status());
      prepared = *std::move(p);
      req.map = prepared.get();
      req.start = *cell;
    }
  }

  auto flags = TranslatorFromArgs(*args);
  if (!flags.ok()) return Fail(flags.status());
  req.mode = flags->mode;
  req.variant = flags->variant;
  req.samples = flags->samples;
  const CancelToken cancel = CancelToken::WithDeadline(CancelToken::Clock::now() + flags->timeout);
  auto result = flags->translator->Translate(req, cancel);
  if (!result.ok()) return Fail(result.status());

  const bool ok = result->status == translate::TranslationStatus::kOk;
  if (args->Has("json")) {
    std::cout << ResultJson(*result, flags->translator->model()).dump(2) << "\n";
  } else if (ok) {
    std::cout << result->formula_spot << "\n";
  }
  if (!ok) {
    std::cerr << "ltlcg translate: " << translate::StatusName(result->status) << ": "
              << result->message << "\n";
  }
  return ok ? kExitOk : kExitFailure;
}

Registration reg("translate",
                 "natural language -> LTL via an LLM (--llm-url URL --model M --objects a,b "
                 "--instruction TEXT [--json])",
                 RunTranslate);

}  // namespace
}  // namespace ltlcg::cli
