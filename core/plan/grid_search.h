// Plain 2D searches on the motion graph (no automaton), the yardsticks of the planner:
//  - DijkstraFlood: one Dijkstra from the start over every reachable safe cell (the "plain
//    Dijkstra flood" the planner's total time is compared with; also used for reachability
//    in infeasibility diagnoses);
//  - GridAStar: point-to-point A* with the octile heuristic (consistent on this graph), with a
//    workspace reused across queries so a chain of searches does not pay O(cells) each;
//  - ChainedLowerBound: plain 2D A* between consecutive visit targets of a product path. Its
//    cost is a lower bound on the product path's cost (the product path visits the same
//    targets in the same order, under more constraints) and its time is what a planner that
//    already knew the visit order would need.
// Same moves and costs as the product graph (grid_graph.h). Complexity O(N log N).
#pragma once

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/plan/grid_graph.h"
#include "core/plan/product_search.h"
#include "core/util/cancel.h"

namespace ltlcg::plan {

struct FloodResult {
  std::vector<double> dist;  // padded, cell units; +inf = unreachable
  std::int64_t settled = 0;
  double ms = 0;
};

absl::StatusOr<FloodResult> DijkstraFlood(const GridGraph& graph, Connectivity connectivity,
                                          PaddedIndex start, const CancelToken& cancel = {});

class GridAStar {
 public:
  GridAStar(const GridGraph& graph, Connectivity connectivity);
  // Cost of a shortest path a -> b in cell units, +inf if none (or a, b unsafe).
  absl::StatusOr<double> Cost(PaddedIndex a, PaddedIndex b, const CancelToken& cancel = {});
  std::int64_t expanded() const { return expanded_; }

 private:
  const GridGraph* graph_;
  Connectivity connectivity_;
  std::vector<double> g_;
  std::vector<std::uint32_t> stamp_;  // g_[p] is valid iff stamp_[p] == generation_
  std::vector<std::uint8_t> closed_;  // valid under the same stamp
  std::uint32_t generation_ = 0;
  std::int64_t expanded_ = 0;
};

// Cells where the path's automaton state changes, then the path's last cell: the visit order.
std::vector<PaddedIndex> VisitTargets(const ProductPath& path);

struct ChainedBound {
  double cost_cells = 0;  // +inf if some segment is unreachable
  std::int64_t expanded = 0;
  std::int32_t segments = 0;
  double ms = 0;
};

absl::StatusOr<ChainedBound> ChainedLowerBound(const GridGraph& graph, Connectivity connectivity,
                                               PaddedIndex start,
                                               const std::vector<PaddedIndex>& targets,
                                               const CancelToken& cancel = {});

}  // namespace ltlcg::plan
