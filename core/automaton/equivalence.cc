#include "core/automaton/equivalence.h"

#include "core/automaton/emptiness.h"

namespace ltlcg::automaton {
namespace {

ltl::Letter EdgeLetter(const Gba& gba, const Gba::Edge& e) {
  ltl::Letter letter;
  for (std::int32_t p : e.positive) letter.push_back(gba.propositions[p]);
  return letter;
}

}  // namespace

absl::StatusOr<std::optional<LassoWord>> FindModel(const ltl::Formula& f, const BuchiLimits& limits,
                                                   const CancelToken* cancel) {
  absl::StatusOr<Gba> gba = TranslateToGba(f, limits, cancel);
  if (!gba.ok()) return gba.status();
  absl::StatusOr<std::optional<AcceptingLasso>> lasso = FindAcceptingLasso(*gba, cancel);
  if (!lasso.ok()) return lasso.status();
  if (!lasso->has_value()) return std::nullopt;
  // An edge is enabled by every letter consistent with its literals; the one where exactly
  // the positive literals hold is consistent because the tableau drops contradictory terms.
  LassoWord word;
  for (const auto& [q, i] : (*lasso)->prefix)
    word.prefix.push_back(EdgeLetter(*gba, gba->edges[q][i]));
  for (const auto& [q, i] : (*lasso)->cycle)
    word.loop.push_back(EdgeLetter(*gba, gba->edges[q][i]));
  return word;
}

absl::StatusOr<bool> IsSatisfiable(const ltl::Formula& f, const BuchiLimits& limits) {
  absl::StatusOr<std::optional<LassoWord>> model = FindModel(f, limits);
  if (!model.ok()) return model.status();
  return model->has_value();
}

absl::StatusOr<EquivalenceResult> CheckEquivalence(const ltl::Formula& f1, const ltl::Formula& f2,
                                                   const BuchiLimits& limits,
                                                   const CancelToken* cancel) {
  EquivalenceResult result;
  for (bool first : {true, false}) {
    const ltl::Formula diff = first ? ltl::Formula::And(f1, ltl::Formula::Not(f2))
                                    : ltl::Formula::And(ltl::Formula::Not(f1), f2);
    absl::StatusOr<std::optional<LassoWord>> model = FindModel(diff, limits, cancel);
    if (!model.ok()) return model.status();
    if (model->has_value()) {
      result.witness = **std::move(model);
      result.witness_satisfies_first = first;
      return result;
    }
  }
  result.equivalent = true;
  return result;
}

}  // namespace ltlcg::automaton
