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
//                pairing the near chair with the far table's distances. When the problem
//                gives the safe cells' components, only the start's component has regions:
//                the search never leaves it, and seeds elsewhere would only make the reverse
//                searches flood components that cannot meet the start (on the generated
//                2000 x 2000 maps, two thirds of the cells).
//   c(r, r')   = the octile gap of the regions' bounding boxes (0 for r = r'): a lower bound of
//                eq. 4's min oct(y, y') over y in r, y' in r' (any lower bound keeps the bound
//                consistent), exact for the compact regions objects and doorways make; where
//                it is loose (walls, long regions) the seed refinement below makes up for it.
//   g(r, q)    = 0 if Stop(q, k(r)), else min over regions r' with event(q, k(r')) of
//                c(r, r') + g(r', T(q, k(r')))                                 (eq. 5)
//                region_potentials.h: one sweep over the states in reverse topological
//                order, or a backward Dijkstra over regions x Q if the automaton has cycles.
//   finished   = a reachable state all of whose nodes the search can create are goals: Stop
//                holds for every class it is entered with (from a reachable state, or at the
//                start). Its events are left out (once F(...) & G !e has done its F part, every
//                class but e would be a stop event: free space as one huge region for nothing).
//   h(x, q)    = 0 if Stop(q, class(x)) (a goal) or q is finished, else
//                F_q(x) = min over legal moves x -> y of step(x, y) + V_q(y), with
//                V_q(y) = a lower bound of F_q'(y), q' = T(q, class(y)), for an event cell y
//                of q (0 if it ends the task): g(r(y), q') to begin with, refined lazily to
//                the exact F_q'(y) (below); F_q(y) for a cell that keeps the state; +inf for
//                one into a sink: eq. 3 with d the true obstacle-aware grid distance through
//                the cells the task allows in state q, instead of the paper's d over all
//                cells; lazy, resumable reverse A* searches per state touched
//                (cost_to_go_field.h), one per distant entry point (up to
//                kMaxFieldsPerState), each new one a copy of the nearest re-steered
//                (CostToGoField::SteeredAt), which does not expand again what that one had
//                settled (its seeds start as refined there, so still >= g). A cell's value is
//                the largest of the searches' current lower bounds of F_q there (exact once
//                settled; a cell of a class that enters q by a state change is asked for the
//                exact value of one search). These bounds are consistent at any moment and
//                only grow, so a value read earlier is never above d + a value read later.
//   Refinement: a search of q seeds its event cells with g, which on a map of walls or with
//                many candidate regions can be far below the truth (a wall between two
//                regions, a region whose next hop is long), and a low seed makes the search
//                flood the area around it. So when a search is about to expand a seed y, it
//                first asks q''s search at y for a bound of F_q'(y), only as high as needed to
//                put y behind the next entry in line (CostToGoField::SeedRefiner); q''s search
//                refines its own seeds the same way. Questions go to q''s searches like the
//                forward search's: one where y is settled, else the one steered nearest to y
//                (a new one while y is far from all and there are fewer than
//                kMaxFieldsPerState, steered at y, or at the centre of y's region when q''s
//                own seeds need no refinement: RefinementTarget). This is LazySP's idea
//                applied to the heuristic: distances are computed only for the hops that
//                decide the order, and only as far as they decide it. A state whose searches
//                are running further up (an automaton cycle) keeps g there, which is still a
//                valid seed.
// Restricting eq. 3 and eq. 5 to event cells is what keeps the bound informative: with every
// label allowed, the ubiquitous empty label would be a free stepping stone between any two
// regions and g would collapse to a few cells.
//
// Consistency, h(x, q) <= d(x, x') + h(x', q') for every edge (x, q) -> (x', q'),
// q' = T(q, class(x')), d = step(x, x'):
//  - (x, q) a goal, or q finished: h(x, q) = 0. An edge into a finished q' enters it with a
//    class on which q' stops, so the seed there is g = 0 = h(x', q') (last case below).
//  - q' = q: if (x', q) is a goal, x' is an event cell of q with V_q(x') = 0, so
//    h(x, q) <= d. Otherwise x' keeps the state and F_q(x) <= d + F_q(x') by definition;
//    the values read are the reverse searches' lower bounds, which are consistent among
//    themselves at any moment and only grow (cost_to_go_field.h), so h(x, q) read before
//    h(x', q) is at most d + h(x', q).
//  - q' != q: x' is an event cell of q, so h(x, q) <= F_q(x) <= d + V_q(x'). If (x', q') is
//    a goal, V_q(x') = 0 = h(x', q'). Otherwise V_q(x') is g(r(x'), q') or a bound some
//    search of q' gave at x' when the seed was refined; that search's bound at x' has only
//    grown since and h(x', q') is the largest of all q' searches' bounds, so it is at least
//    the refined value; and every search of q' has seeds >= g, so its value at x' is the cost
//    of a path from x' to an event cell y of q' plus a seed >= g(r(y), T(q', class(y))), which
//    by eq. 5 (k(r(y)) is an event of q') is >= c(r(x'), r(y)) + g(r(y), ...) >= g(r(x'), q'),
//    since c is at most the octile distance of the closest cells of both regions, at most any
//    grid path between them.
// Consistency with h(goal) = 0 gives admissibility, so A* returns optimal paths. Values are
// doubles: rounding in their last bits can break consistency by an ulp, which the search
// absorbs by reopening (product_search.h).
// h = +inf (no event cell with a finite potential reachable in q) proves that no accepting
// path exists from the node, so the search prunes it.
//
// Complexity: O(letters + cells / 64 + event cells) for the regions and their boxes (the map's
// cells per letter give the event cells); O(R) per (event region, state) pair for g over R
// regions, at most O(R^2 * Q) (R is capped: beyond kMaxRegions the regions are whole classes,
// as in the paper); h costs what its reverse searches expand, refinements included (at most
// kMaxFieldsPerState searches per state touched, each at most a Dijkstra flood; in practice a
// corridor per task segment and a short probe per candidate region), with memory
// proportional to the cells they touched (a copied search copies its source's pages). Never
// 2^|AP|.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "core/plan/cost_to_go_field.h"
#include "core/plan/product_problem.h"
#include "core/plan/region_potentials.h"
#include "core/util/cancel.h"

namespace ltlcg::plan {

class LtlHeuristic {
 public:
  static absl::StatusOr<LtlHeuristic> Build(const ProductProblem& problem,
                                            const CancelToken& cancel = {});

  // h(p, q) for a node whose cell p has class k; +inf if no accepting path can exist.
  double Value(PaddedIndex p, StateId q, std::int32_t k) {
    if (Zero(q, k)) return 0.0;
    return FieldValue(p, q, k);
  }

  // Reverse expansions a single question may trigger away from entry cells; the most reverse
  // searches (each steered at its own entry cell) per state, and how far (cells) an entry
  // must be from every existing search's target to get a search of its own. The budget trades
  // questions for bound quality. Session 10 chose 256 (16 made the forward search ask many
  // more questions of loose bounds). Since the rounded keys (search_key.h) and first-in,
  // first-out plateaus, the exact values the larger budgets reach keep the forward search on
  // the optimal path: over the bench suite, search 401 -> 376 ms at 512 and 360-370 ms at
  // 4096 (reverse expansions 7.03 M -> 6.84 M, gen2000/P4/disj forward 3,944 -> 2,697), and
  // 2^20 (in effect unbounded) 353 ms. 4096 keeps most of that and still bounds one
  // question's work.
  static constexpr std::int64_t kFieldBudget = 4096;
  static constexpr std::size_t kMaxFieldsPerState = 8;
  // A search steered 30 cells from a question's cell must raise its whole frontier by as much
  // as the question asks there, an ellipse around both; a copy steered at the cell goes straight
  // for it. At 32, gen100/P16/seq4 had two such questions (td 30.0 and 30.7) take 3,265 of its
  // 6,388 reverse expansions; 16 and 24 halve them, and no other bench case changes except
  // gen100/P4/disj at 8 (1,726 -> 1,109). At 4 the eight searches per state are used up on the
  // first regions asked, and the suite's reverse expansions double (7.0 M -> 16.0 M).
  static constexpr double kNewFieldDistance = 16;

  static constexpr std::int32_t kMaxRegions = 1024;

  bool IsEventClass(std::int32_t k) const { return is_event_[k] != 0; }
  std::int32_t num_regions() const { return static_cast<std::int32_t>(region_class_.size()); }
  // g(r, q) of eq. 5 for the region containing safe event cell p; +inf for other cells. For
  // tests: O(cells of p's class).
  double Potential(PaddedIndex p, StateId q) const;

  double build_ms() const { return build_ms_; }
  // Per-state fields started so far, and the cells their reverse searches expanded.
  std::int32_t fields_computed() const { return fields_computed_; }
  std::int64_t field_expanded() const;

 private:
  enum : std::uint8_t { kUnknown, kReady, kDead };
  LtlHeuristic() = default;
  // Lists the cells and boxes of the whole-class regions (class_region_) from the usable event
  // cells (row-major), and sorts the split regions' cells into row-major order.
  void ListRegionCells(const GridGraph& graph, const std::vector<PaddedIndex>& event_cells);
  double FieldValue(PaddedIndex p, StateId q, std::int32_t k);
  // q's search to ask about cell p (state q started); `forward`: asked by the product search
  // (not to refine a seed), so a new search becomes the one its lower bounds resume.
  CostToGoField& FieldAt(StateId q, PaddedIndex p, bool forward);
  CostToGoField& StartField(StateId q, PaddedIndex target);
  // Where a new search of q that answers a seed refinement at p heads: the centre of p's
  // region's box when q's own seeds need no refinement, else p.
  PaddedIndex RefinementTarget(StateId q, PaddedIndex p) const;
  // The region of safe event cell p, -1 for other cells. O(cells of p's class).
  std::int32_t RegionOf(PaddedIndex p) const;
  // A lower bound of the cost-to-go once the robot, in state q, steps onto seed cell y.
  CostToGoField::Refined RefinedSeed(StateId q, PaddedIndex y, double need);
  void StartState(StateId q);
  // Starts q on first use; false if q has no reachable event cell (h = +inf in q).
  bool Live(StateId q) {
    if (state_[q] == kUnknown) StartState(q);
    return state_[q] != kDead;
  }

  const ProductProblem* problem_ = nullptr;
  const LetterClasses* classes_ = nullptr;
  // Per state, from the problem's start state; 0 for finished states (see Build), which are no
  // source of events.
  std::vector<std::uint8_t> reachable_;
  // [q * classes + k]: h = 0 for nodes of state q and class k (a goal, or q is finished).
  std::vector<std::uint8_t> zero_;
  bool Zero(StateId q, std::int32_t k) const {
    return zero_[static_cast<std::size_t>(q) * classes_->num_classes + k] != 0;
  }
  std::vector<std::uint8_t> is_event_;  // per class
  // [q * classes + k]: some reachable state other than q moves to q on class k, so a node
  // (x, q) of class k can be entered by a state change and needs the exact value.
  std::vector<std::uint8_t> entered_by_change_;
  // Per class: the one region holding all its usable cells (a stop-only class, or every event
  // class once kMaxRegions is reached), -1 for classes split into regions or not events.
  std::vector<std::int32_t> class_region_;
  std::vector<std::int32_t> region_class_;  // region -> class
  std::vector<std::uint32_t>
      region_start_;  // region r's cells: region_cells_[start[r], start[r+1])
  std::vector<PaddedIndex> region_cells_;
  std::vector<CellBox> boxes_;       // per region
  std::vector<double> potential_;    // R x Q, potential_[r * Q + q]
  std::vector<std::uint8_t> state_;  // per state: kUnknown / kReady / kDead
  std::vector<std::uint8_t> busy_;   // per state: its fields are running (see FieldValue)
  // Per state (once started): some event of q leads to a node with h > 0, so q's searches ask
  // other states' searches to refine their seeds.
  std::vector<std::uint8_t> refines_seeds_;
  std::vector<std::size_t> latest_;  // per state: its field steered at the latest entry
  // Per state: the cell kinds (per letter) and seeds of its fields, and the fields started so
  // far.
  std::vector<std::vector<CostToGoField::Kind>> kinds_;
  std::vector<std::vector<CostToGoField::Seed>> seeds_;
  std::vector<std::vector<std::unique_ptr<CostToGoField>>> fields_;
  double build_ms_ = 0;
  std::int32_t fields_computed_ = 0;
};

}  // namespace ltlcg::plan
