// The consistent LTL heuristic of paper eq. 3-5, built only over the letter classes present.
//
// Definitions (costs in cell units; oct = octile distance ignoring obstacles, a lower bound
// on the cost of any grid path; a node (x, q) holds the state q AFTER reading class(x)):
//   event(q, k)  <=>  q and q' = T(q, k) are not sinks and (q' != q or Stop(q', k)):
//                a cell of class k can change the task state, or end the task, from q.
//   E          = the classes with a safe cell that are an event for some state.
//   c(k, k')   = min oct(y, y') over safe cells y of class k and y' of class k'   (eq. 4;
//                c(k, k) = 0), for k, k' in E: exact, from region boundaries.
//   g(k, q)    = 0 if Stop(q, k), else min over k' in E with event(q, k') of
//                c(k, k') + g(k', T(q, k'))                                  (eq. 5)
//                computed by one backward Dijkstra over E x Q.
//   h(x, q)    = 0 if Stop(q, class(x)) (a goal), else
//                min over safe event cells y of q of oct(x, y) + g(class(y), T(q, class(y)))
//                                                                              (eq. 3)
//                one weighted octile distance transform per state (octile_distance.h),
//                computed the first time the search touches the state.
// Restricting eq. 3 and eq. 5 to event cells is what keeps the bound informative: with every
// label allowed, the ubiquitous empty label would be a free stepping stone between any two
// regions and g would collapse to a few cells.
//
// Consistency, h(x, q) <= d(x, x') + h(x', q') for every edge (x, q) -> (x', q'),
// q' = T(q, class(x')), d = oct(x, x') for a single move:
//  - (x, q) a goal: h(x, q) = 0.
//  - q' = q: if (x', q) is a goal, x' is an event cell of q with seed g(class(x'), q) = 0, so
//    h(x, q) <= d. Otherwise h(., q) is one distance field with fixed seeds, and a distance
//    field obeys the triangle inequality: h(x, q) <= oct(x, x') + h(x', q).
//  - q' != q: x' is an event cell of q, so h(x, q) <= d + g(class(x'), q'). If (x', q') is a
//    goal, g(class(x'), q') = 0 = h(x', q'). Otherwise h(x', q') = oct(x', y) +
//    g(class(y), T(q', class(y))) for some event cell y of q', and by eq. 5 (class(y) is an
//    event of q') g(class(x'), q') <= c(class(x'), class(y)) + g(class(y), T(q', class(y)))
//    <= oct(x', y) + ..., since c is the exact minimum over safe cells of both classes.
// Consistency with h(goal) = 0 gives admissibility, so A* returns optimal paths. Fields are
// stored as float rounded DOWN (admissible); the rounding can break consistency by one float
// ulp, which the search absorbs by reopening (product_search.h).
// h = +inf (no event cell reachable in the label graph) proves that no accepting path exists
// from the node, so the search prunes it.
//
// Complexity: O(|E| * boundary or |E| * cells) for c, O(|E|^2 * Q) for g, O(cells) per state
// touched for h; memory 4 bytes per cell per touched state. Never 2^|AP|.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "core/plan/product_problem.h"
#include "core/util/cancel.h"

namespace ltlcg::plan {

class LtlHeuristic {
 public:
  static absl::StatusOr<LtlHeuristic> Build(const ProductProblem& problem,
                                            const CancelToken& cancel = {});

  // h(p, q) for a node whose cell p has class k; +inf if no accepting path can exist.
  float Value(PaddedIndex p, StateId q, std::int32_t k) {
    if (classes_->Stop(q, k)) return 0.0f;
    if (state_[q] == kUnknown) ComputeField(q);
    if (state_[q] == kDead) return std::numeric_limits<float>::infinity();
    return fields_[q][p];
  }

  bool IsEventClass(std::int32_t k) const { return event_index_[k] >= 0; }
  // c(k1, k2) of eq. 4; +inf unless both are event classes.
  double LabelCost(std::int32_t k1, std::int32_t k2) const;
  // g(k, q) of eq. 5; +inf unless k is an event class.
  double Potential(std::int32_t k, StateId q) const;

  double build_ms() const { return build_ms_; }
  // Time spent in the lazily computed per-state fields so far (belongs to preparation).
  double field_ms() const { return field_ms_; }
  std::int32_t fields_computed() const { return fields_computed_; }

 private:
  enum : std::uint8_t { kUnknown, kReady, kDead };
  LtlHeuristic() = default;
  void ComputeLabelCosts(const std::vector<std::vector<PaddedIndex>>& boundary);
  void ComputePotentials();
  void ComputeField(StateId q);

  const ProductProblem* problem_ = nullptr;
  const LetterClasses* classes_ = nullptr;
  std::vector<std::int32_t> event_index_;  // class -> index into events_, or -1
  std::vector<std::int32_t> events_;       // E
  std::vector<double> label_cost_;         // |E| x |E|
  std::vector<double> potential_;          // |E| x Q, potential_[e * Q + q]
  std::vector<std::uint8_t> state_;        // per state: kUnknown / kReady / kDead
  std::vector<std::unique_ptr<float[]>> fields_;
  std::vector<double> scratch_;
  double build_ms_ = 0, field_ms_ = 0;
  std::int32_t fields_computed_ = 0;
};

}  // namespace ltlcg::plan
