// Parse options for the formula dialects of the data sets in ../shared/data/eng2ltl.
//
//   drone:   Spot infix (`~ ( purple_room ) U ( third_floor )`), no extra rules.
//   cleanup: LBT prefix where the single letters B R Y C X Z are propositions (`F & B F C`,
//            `G ! X`): `X` is "blue room with chair", not next; `R` is "red room".
//   pick:    LBT prefix where S A R B Y C are propositions (`G & U S ! A F A`).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/ltl/parser.h"

namespace ltlcg::ltl {

// "drone" | "cleanup" | "pick"; anything else is InvalidArgument.
absl::StatusOr<ParseOptions> DatasetDialect(std::string_view domain);

// The propositions of a domain as they appear in raw_ltl (drone: 12 names, cleanup: 6
// letters, pick: 6 letters).
absl::StatusOr<std::vector<std::string>> DatasetPropositions(std::string_view domain);

}  // namespace ltlcg::ltl
