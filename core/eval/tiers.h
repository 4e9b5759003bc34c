// The tiered instruction evaluation (paper section V-C, Table IV): cases of tier 1 (one
// object), 2 (avoidance, conditions), 3 (ordering, revisits) and 4 (context, no object
// named) from a JSONL file, lines
//   {"tier":1,"instruction":"Visit the chair","objects":["chair","tv"],"reference":"F chair"}
// (reference in Spot syntax over the object names; optional "domain" for the prompt set).
// A case succeeds when the translation is equivalent to the reference; the paper judged
// plans visually, equivalence is the automatic counterpart. Per tier: success, semantic and
// syntactic failure rates and the translation runtime (mean and standard deviation).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/eval/translation_scoring.h"
#include "core/translate/translator.h"
#include "core/util/cancel.h"
#include "nlohmann/json.hpp"

namespace ltlcg::eval {

struct TierCase {
  int line = 0;
  int tier = 0;
  std::string instruction;
  std::vector<std::string> objects;
  std::string reference;
  std::string domain;
  ScoredCase scored;
};

struct TiersOptions {
  std::string cases_path;
  TranslationSettings translation;
  int concurrency = 1;
  std::function<void(int done, int total)> progress;
};

struct TiersReport {
  TiersOptions options;
  std::string model, prompt_version;
  std::vector<TierCase> cases;
  nlohmann::json ToJson() const;  // per tier and total, plus every case
};

// Reads and validates the cases file (errors name the line).
absl::StatusOr<std::vector<TierCase>> LoadTierCases(const std::string& path);

absl::StatusOr<TiersReport> RunTiers(translate::Translator& translator, const TiersOptions& options,
                                     const CancelToken& cancel = {});

}  // namespace ltlcg::eval
