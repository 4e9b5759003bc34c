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
//   c(r, r')   = min oct(y, y') over y in r, y' in r' (eq. 4; c(r, r) = 0), exact from the
//                region boundaries when they are short, else the octile gap of their
//                bounding boxes (any lower bound of eq. 4 keeps the bound consistent).
//                Then the hops that matter are tightened to the obstacle-aware grid distance
//                through safe cells (still a lower bound of every product path between the
//                regions), lazily as in LazySP: follow the cheapest chain of eq. 5 from the
//                start, replace its octile hops by 2D A* distances, recompute g, and repeat
//                until the cheapest chain is tight (or a budget of half a flood of 2D A*
//                expansions is spent; a hop's search stops after kTighteningCellsPerStep
//                expansions per cell of its length and keeps its partial, still valid, bound).
//                Without it a wall between two regions leaves g far below the truth and the search
//                explores every region the octile bound cannot rule out.
//   g(r, q)    = 0 if Stop(q, k(r)), else min over regions r' with event(q, k(r')) of
//                c(r, r') + g(r', T(q, k(r')))                                 (eq. 5)
//                one backward Dijkstra over regions x Q.
//   h(x, q)    = 0 if Stop(q, class(x)) (a goal), else
//                F_q(x) = min over legal moves x -> y of step(x, y) + V_q(y), with
//                V_q(y) = g(r(y), T(q, class(y))) for an event cell y of q (0 if it ends the
//                task), F_q(y) for a cell that keeps the state, +inf for one into a sink:
//                eq. 3 with d the true obstacle-aware grid distance through the cells the
//                task allows in state q, instead of the paper's d over all cells; lazy,
//                resumable reverse A* searches per state touched (cost_to_go_field.h), one
//                per distant entry point (up to kMaxFieldsPerState). A cell of a class that
//                enters q by a state change gets the exact F_q; any other cell the largest of
//                the searches' current lower bounds of F_q (exact once settled), which are
//                consistent at any moment and only grow, so a value read earlier is never
//                above d + a value read later.
// Restricting eq. 3 and eq. 5 to event cells is what keeps the bound informative: with every
// label allowed, the ubiquitous empty label would be a free stepping stone between any two
// regions and g would collapse to a few cells.
//
// Consistency, h(x, q) <= d(x, x') + h(x', q') for every edge (x, q) -> (x', q'),
// q' = T(q, class(x')), d = step(x, x'):
//  - (x, q) a goal: h(x, q) = 0.
//  - q' = q: if (x', q) is a goal, x' is an event cell of q with V_q(x') = 0, so
//    h(x, q) <= d. Otherwise x' keeps the state and F_q(x) <= d + F_q(x') by definition;
//    the values read are the reverse searches' lower bounds, which are consistent among
//    themselves at any moment and only grow (cost_to_go_field.h), so h(x, q) read before
//    h(x', q) is at most d + h(x', q).
//  - q' != q: x' is an event cell of q, so h(x, q) <= F_q(x) <= d + g(r(x'), q'). If (x', q')
//    is a goal, g(r(x'), q') = 0 = h(x', q'). Otherwise class(x') enters q' by a state change,
//    so h(x', q') is the exact F_q'(x'): the cost of a path from x' to an event cell y of q'
//    plus g(r(y), T(q', class(y))), and by eq. 5 (k(r(y)) is an event of q')
//    g(r(x'), q') <= c(r(x'), r(y)) + g(r(y), T(q', class(y))) <= that, since c is at most the
//    octile distance of the closest cells of both regions, at most any grid path between them.
// Consistency with h(goal) = 0 gives admissibility, so A* returns optimal paths. Values are
// returned as float rounded DOWN (admissible); the rounding can break consistency by one float
// ulp, which the search absorbs by reopening (product_search.h).
// h = +inf (no event cell with a finite potential reachable in q) proves that no accepting
// path exists from the node, so the search prunes it.
//
// Complexity: O(cells) for the regions, O(boundary^2) (or a distance transform per region when
// cheaper) for each c the relaxation of eq. 5 asks for (lazily: a pair whose source region
// already has potential 0 is never computed), O(R^2 * Q) for g over R regions (R is capped: beyond
// kMaxRegions the regions are whole classes, as in the paper); h costs what its reverse searches
// expand (at most kMaxFieldsPerState Dijkstra floods per state touched, in practice a corridor per
// task segment), with memory proportional to the cells they touched. Never 2^|AP|.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "core/plan/cost_to_go_field.h"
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
    return RoundDown(FieldValue(p, q, k));
  }

  // Reverse expansions a single question may trigger away from entry cells; the most reverse
  // searches (each steered at its own entry cell) per state, and how far (cells) an entry
  // must be from every existing search's target to get a search of its own.
  static constexpr std::int64_t kFieldBudget = 16;
  static constexpr std::size_t kMaxFieldsPerState = 8;
  static constexpr double kNewFieldDistance = 32;

  static constexpr std::int32_t kMaxRegions = 1024;

  bool IsEventClass(std::int32_t k) const { return is_event_[k] != 0; }
  std::int32_t num_regions() const { return static_cast<std::int32_t>(region_class_.size()); }
  // g(r, q) of eq. 5 for the region containing safe event cell p; +inf for other cells.
  double Potential(PaddedIndex p, StateId q) const;

  double build_ms() const { return build_ms_; }
  // Per-state fields started so far, and the cells expanded by all of the heuristic's
  // searches: the fields' reverse searches plus the 2D searches that tightened the chain.
  std::int32_t fields_computed() const { return fields_computed_; }
  std::int64_t field_expanded() const;
  std::int64_t tightening_expanded() const { return tightening_expanded_; }

  // Float copy rounded towards -inf, so the stored bound never exceeds the exact one.
  static float RoundDown(double v);

 private:
  enum : std::uint8_t { kUnknown, kReady, kDead };
  LtlHeuristic() = default;
  void PrepareLabelCosts(std::vector<std::vector<PaddedIndex>> boundary);
  double LabelCost(std::size_t a, std::size_t b);  // c(a, b), computed on first use
  void ComputePotentials();
  absl::Status TightenChainCosts(const CancelToken& cancel);
  double FieldValue(PaddedIndex p, StateId q, std::int32_t k);
  void StartState(StateId q);

  const ProductProblem* problem_ = nullptr;
  const LetterClasses* classes_ = nullptr;
  std::vector<std::uint8_t> reachable_;  // per state, from the problem's start state
  std::vector<std::uint8_t> is_event_;   // per class
  // [q * classes + k]: some reachable state other than q moves to q on class k, so a node
  // (x, q) of class k can be entered by a state change and needs the exact value.
  std::vector<std::uint8_t> entered_by_change_;
  std::vector<std::int32_t> region_of_;     // padded cell -> region, -1 if none
  std::vector<std::int32_t> region_class_;  // region -> class
  std::vector<std::uint32_t>
      region_start_;  // region r's cells: region_cells_[start[r], start[r+1])
  std::vector<PaddedIndex> region_cells_;
  std::vector<double> label_cost_;                  // R x R, -1 = not computed yet
  std::vector<std::vector<PaddedIndex>> boundary_;  // per region
  std::vector<std::vector<map::Cell>> boundary_coords_;
  std::vector<CellBox> boxes_;  // per region, of its boundary cells
  // Above this many boundary cell pairs c(a, b) is the bounding boxes' octile gap.
  static constexpr std::size_t kMaxExactPairs = 256;
  // Rounds of TightenChainCosts (each tightens the untightened hops of the cheapest chain).
  static constexpr std::int32_t kMaxTighteningRounds = 64;
  // Expansions one hop's 2D search may spend per cell of its octile length (plus 16): on the
  // bench maps 16 minimises the heuristic's total expansions (8 leaves g too loose on big, 32
  // floods office's rooms).
  static constexpr double kTighteningCellsPerStep = 16;
  std::vector<double> potential_;    // R x Q, potential_[r * Q + q]
  std::vector<std::uint8_t> state_;  // per state: kUnknown / kReady / kDead
  // Per state: the cell kinds and seeds of its fields, and the fields started so far.
  std::vector<std::vector<CostToGoField::Kind>> kinds_;
  std::vector<std::vector<CostToGoField::Seed>> seeds_;
  std::vector<std::vector<std::unique_ptr<CostToGoField>>> fields_;
  std::vector<double> scratch_;
  double build_ms_ = 0;
  std::int32_t fields_computed_ = 0;
  std::int64_t tightening_expanded_ = 0;
};

}  // namespace ltlcg::plan
