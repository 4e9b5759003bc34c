// The consistent LTL heuristic of paper eq. 3-5, built only over the letter classes present.
//
// Definitions (costs in cell units; oct = octile distance ignoring obstacles, a lower bound
// on the cost of any grid path; a node (x, q) holds the state q AFTER reading class(x)):
//   event(q, k)  <=>  q and q' = T(q, k) are not sinks and (q' != q or Stop(q', k)):
//                a cell of class k can change the task state, or end the task, from q.
//                Only states reachable from the start state are considered (the search
//                never leaves them, and they are closed under T).
//   regions    = the 8-connected components of the safe cells of each event class (one
//                chair, one doorway...); k(r) is a region's class. Eq. 4-5 are over label
//                classes in the paper; splitting classes into regions is a refinement (any
//                partition of the event cells gives a valid bound) that keeps the bound from
//                pairing the near chair with the far table's distances.
//   c(r, r')   = min oct(y, y') over y in r, y' in r' (eq. 4; c(r, r) = 0), exact, from the
//                region boundaries.
//   g(r, q)    = 0 if Stop(q, k(r)), else min over regions r' with event(q, k(r')) of
//                c(r, r') + g(r', T(q, k(r')))                                 (eq. 5)
//                one backward Dijkstra over regions x Q.
//   h(x, q)    = 0 if Stop(q, class(x)) (a goal), else
//                min over event cells y of q (cells of regions r with event(q, k(r))) of
//                oct(x, y) + g(r(y), T(q, class(y)))                            (eq. 3)
//                one weighted octile distance transform per state (octile_distance.h),
//                computed the first time the search touches the state.
// Restricting eq. 3 and eq. 5 to event cells is what keeps the bound informative: with every
// label allowed, the ubiquitous empty label would be a free stepping stone between any two
// regions and g would collapse to a few cells.
//
// Consistency, h(x, q) <= d(x, x') + h(x', q') for every edge (x, q) -> (x', q'),
// q' = T(q, class(x')), d = oct(x, x') for a single move:
//  - (x, q) a goal: h(x, q) = 0.
//  - q' = q: if (x', q) is a goal, x' is an event cell of q with seed g(r(x'), q) = 0, so
//    h(x, q) <= d. Otherwise h(., q) is one distance field with fixed seeds, and a distance
//    field obeys the triangle inequality: h(x, q) <= oct(x, x') + h(x', q).
//  - q' != q: x' is an event cell of q, so h(x, q) <= d + g(r(x'), q'). If (x', q') is a
//    goal, g(r(x'), q') = 0 = h(x', q'). Otherwise h(x', q') = oct(x', y) +
//    g(r(y), T(q', class(y))) for some event cell y of q', and by eq. 5 (k(r(y)) is an event
//    of q') g(r(x'), q') <= c(r(x'), r(y)) + g(r(y), T(q', class(y))) <= oct(x', y) + ...,
//    since c is the exact minimum over the cells of both regions.
// Consistency with h(goal) = 0 gives admissibility, so A* returns optimal paths. Fields are
// stored as float rounded DOWN (admissible); the rounding can break consistency by one float
// ulp, which the search absorbs by reopening (product_search.h).
// h = +inf (no event cell with a finite potential) proves that no accepting path exists from
// the node, so the search prunes it.
//
// Complexity: O(cells) for the regions, O(boundary^2) (or a distance transform per region when
// cheaper) for c, O(R^2 * Q) for g over R regions (R is capped: beyond kMaxRegions the regions
// are whole classes, as in the paper), O(cells) per state touched for h; memory 4 bytes per
// cell per touched state. Never 2^|AP|.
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

  static constexpr std::int32_t kMaxRegions = 1024;

  bool IsEventClass(std::int32_t k) const { return is_event_[k] != 0; }
  std::int32_t num_regions() const { return static_cast<std::int32_t>(region_class_.size()); }
  // g(r, q) of eq. 5 for the region containing safe event cell p; +inf for other cells.
  double Potential(PaddedIndex p, StateId q) const;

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
  std::vector<std::uint8_t> reachable_;     // per state, from the problem's start state
  std::vector<std::uint8_t> is_event_;      // per class
  std::vector<std::int32_t> region_of_;     // padded cell -> region, -1 if none
  std::vector<std::int32_t> region_class_;  // region -> class
  std::vector<double> label_cost_;          // R x R
  std::vector<double> potential_;           // R x Q, potential_[r * Q + q]
  std::vector<std::uint8_t> state_;         // per state: kUnknown / kReady / kDead
  std::vector<std::unique_ptr<float[]>> fields_;
  std::vector<double> scratch_;
  double build_ms_ = 0, field_ms_ = 0;
  std::int32_t fields_computed_ = 0;
};

}  // namespace ltlcg::plan
