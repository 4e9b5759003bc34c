#include "core/ltl/dialects.h"

#include "absl/strings/str_cat.h"
#include "core/ltl/internal/lexing.h"

namespace ltlcg::ltl {
namespace {

const std::vector<std::string>& CleanupLetters() {
  static const auto* v = new std::vector<std::string>{"B", "R", "Y", "C", "X", "Z"};
  return *v;
}
const std::vector<std::string>& PickLetters() {
  static const auto* v = new std::vector<std::string>{"S", "A", "R", "B", "Y", "C"};
  return *v;
}

absl::Status UnknownDomain(std::string_view domain) {
  return absl::InvalidArgumentError(absl::StrCat("unknown data-set domain '", internal::Sv(domain),
                                                 "' (expected drone, cleanup or pick)"));
}

}  // namespace

absl::StatusOr<ParseOptions> DatasetDialect(std::string_view domain) {
  ParseOptions options;
  if (domain == "drone") {
    options.syntax = Syntax::kSpot;
  } else if (domain == "cleanup") {
    options.syntax = Syntax::kLbt;
    options.prefix_letter_aps = CleanupLetters();
  } else if (domain == "pick") {
    options.syntax = Syntax::kLbt;
    options.prefix_letter_aps = PickLetters();
  } else {
    return UnknownDomain(domain);
  }
  return options;
}

absl::StatusOr<std::vector<std::string>> DatasetPropositions(std::string_view domain) {
  if (domain == "drone") {
    return std::vector<std::string>{"blue_room",   "green_room",  "orange_room", "purple_room",
                                    "red_room",    "yellow_room", "first_floor", "second_floor",
                                    "third_floor", "landmark_1",  "landmark_2",  "landmark_3"};
  }
  if (domain == "cleanup") return CleanupLetters();
  if (domain == "pick") return PickLetters();
  return UnknownDomain(domain);
}

}  // namespace ltlcg::ltl
