// The eng2ltl evaluation (paper Table II): translate the human-written instructions of the
// Drone, Cleanup or Pick data set (../shared/data/eng2ltl/<domain>/golden.jsonl) and score
// each by LTL equivalence to its raw_ltl, whose propositions are mapped to the prompt
// domain's object names (cleanup `B` -> blue_room, pick `S` -> scan, ...; drone names stay).
//
// The original work scored exact matches against a candidate list; a free-form translator
// must be scored by equivalence (automaton/equivalence.h), which this does. Cost: one
// Translate per case (LLM-bound) plus one equivalence check.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/eval/translation_scoring.h"
#include "core/translate/translator.h"
#include "core/util/cancel.h"
#include "nlohmann/json.hpp"

namespace ltlcg::eval {

struct Eng2LtlOptions {
  std::string domain;      // drone | cleanup | pick
  std::string data_dir;    // folder holding <domain>/golden.jsonl
  int limit = 0;           // 0 = every line; else a random sample of `limit` lines ...
  std::uint64_t seed = 1;  // ... drawn with this seed (kept in file order)
  TranslationSettings translation;
  int concurrency = 1;
  std::function<void(int done, int total)> progress;
};

struct Eng2LtlCase {
  int line = 0;  // 1-based line in golden.jsonl
  std::string natural, raw_ltl;
  std::string reference;  // raw_ltl over object names, Spot syntax
  ScoredCase scored;
};

struct Eng2LtlReport {
  Eng2LtlOptions options;
  std::string model, prompt_version;
  std::vector<std::string> objects;  // object_1.. as the prompts number them
  std::vector<Eng2LtlCase> cases;
  double wall_s = 0;
  nlohmann::json ToJson() const;  // summary, LLM time, options and every case
};

// The mapping from a domain's raw_ltl propositions to object names, in the order of the
// prompt domain's objects.txt.
absl::StatusOr<std::vector<std::pair<std::string, std::string>>> DatasetObjectNames(
    std::string_view domain);

absl::StatusOr<Eng2LtlReport> RunEng2Ltl(translate::Translator& translator,
                                         const Eng2LtlOptions& options,
                                         const CancelToken& cancel = {});

}  // namespace ltlcg::eval
