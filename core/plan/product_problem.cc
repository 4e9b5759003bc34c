#include "core/plan/product_problem.h"

#include "absl/strings/str_cat.h"

namespace ltlcg::plan {

absl::Status ValidateProblem(const ProductProblem& p) {
  if (p.graph == nullptr) return absl::InvalidArgumentError("problem has no grid graph");
  if (p.classes == nullptr) return absl::InvalidArgumentError("problem has no automaton");
  if (p.letters == nullptr) return absl::InvalidArgumentError("problem has no cell letters");
  if (p.letters->of_cell.size() != p.graph->padded_size()) {
    return absl::InvalidArgumentError(absl::StrCat("cell letters have ", p.letters->of_cell.size(),
                                                   " entries, expected ", p.graph->padded_size()));
  }
  const LetterClasses& lc = *p.classes;
  if (lc.num_states <= 0 || lc.num_classes <= 0 ||
      lc.next.size() != static_cast<std::size_t>(lc.num_states) * lc.num_classes ||
      lc.stop.size() != lc.next.size() ||
      lc.sink.size() != static_cast<std::size_t>(lc.num_states)) {
    return absl::InvalidArgumentError("automaton tables are inconsistent");
  }
  for (StateId q : lc.next) {
    if (q < 0 || q >= lc.num_states) {
      return absl::InvalidArgumentError(absl::StrCat("automaton transition to unknown state ", q));
    }
  }
  if (lc.class_of_letter.size() != p.letters->num_letters()) {
    return absl::InvalidArgumentError(
        absl::StrCat("the automaton reads ", lc.class_of_letter.size(), " letters, the map has ",
                     p.letters->num_letters()));
  }
  for (std::int32_t k : lc.class_of_letter) {
    if (k < 0 || k >= lc.num_classes) {
      return absl::InvalidArgumentError(absl::StrCat("letter class ", k, " out of range"));
    }
  }
  if (p.start >= p.graph->padded_size() || !p.graph->InBounds(p.graph->Unpad(p.start))) {
    return absl::InvalidArgumentError("start is outside the grid");
  }
  if (!p.component.empty() && p.component.size() != p.graph->padded_size()) {
    return absl::InvalidArgumentError(absl::StrCat("components have ", p.component.size(),
                                                   " entries, expected ", p.graph->padded_size()));
  }
  if (p.start_state < 0 || p.start_state >= lc.num_states) {
    return absl::InvalidArgumentError(
        absl::StrCat("start state ", p.start_state, " out of range [0, ", lc.num_states, ")"));
  }
  return absl::OkStatus();
}

}  // namespace ltlcg::plan
