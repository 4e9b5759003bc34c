// Planners for the product graph (product_problem.h): A* with the LTL heuristic
// (ltl_heuristic.h) and, for comparison, Dijkstra on the same graph (h = 0).
//
// Both return the minimum-cost accepted path: the goal test is applied when a node is
// expanded, and A*'s heuristic is consistent (with reopening for the rare inconsistency in the
// last bits of a double), so the first goal expanded is optimal; the order key is f rounded
// down to a quantum too small to change which move counts are optimal (search_key.h).
// Sink states are never generated (no goal is reachable from them); A* also prunes nodes with
// h = +inf, which the heuristic proves hopeless.
//
// Memory is proportional to what the search touches: node records live in pages of 64
// consecutive padded cells per automaton state, allocated on first touch. The open list is a
// binary heap with lazy deletion; ties on the key prefer the larger g (the deeper node), which
// on open maps walks along one optimal path to the goal instead of widening the front (with
// unrounded keys, rounding noise decided the ties: 23,705 expansions for a 366-cell path on an
// open map, 366 now; search_key.h).
// (The reverse searches' radix heap was 5 to 15 % faster here, but it breaks ties by push
// order and so returns other paths of the same cost, which the robot followed with replans:
// BENCHMARKS.md, session 11.)
// Complexity: O(N log N) for N generated nodes; the cancel token is checked every 4096
// expansions.
#pragma once

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/plan/ltl_heuristic.h"
#include "core/plan/product_problem.h"
#include "core/util/cancel.h"

namespace ltlcg::plan {

struct SearchOptions {
  // More expansions than this is RESOURCE_EXHAUSTED rather than an unbounded search.
  std::int64_t max_expanded = std::int64_t{1} << 32;
};

struct SearchStats {
  std::int64_t expanded = 0;        // nodes taken off the open list and expanded
  std::int64_t generated = 0;       // successor nodes whose cost improved (pushed)
  std::int64_t reopened = 0;        // closed nodes pushed again (rounding only)
  std::int64_t distinct_cells = 0;  // cells expanded in at least one state
  double start_h = 0;               // the heuristic at the start node (cell units)
  double search_ms = 0;
};

// The result of one search. Cells are padded indices (GridGraph::Unpad for map cells).
struct ProductPath {
  bool found = false;
  std::vector<PaddedIndex> cells;
  std::vector<StateId> states;  // automaton state after each cell
  std::int64_t straight_moves = 0, diagonal_moves = 0;
  SearchStats stats;
  // reached[q]: some node with state q was generated (for infeasibility diagnoses).
  std::vector<std::uint8_t> reached;

  // Path cost in cell units, recomputed from the move counts.
  double CostCells() const { return straight_moves + diagonal_moves * kSqrt2; }
};

absl::StatusOr<ProductPath> SearchProductAStar(const ProductProblem& problem,
                                               LtlHeuristic& heuristic,
                                               const SearchOptions& options = {},
                                               const CancelToken& cancel = {});

absl::StatusOr<ProductPath> SearchProductDijkstra(const ProductProblem& problem,
                                                  const SearchOptions& options = {},
                                                  const CancelToken& cancel = {});

}  // namespace ltlcg::plan
