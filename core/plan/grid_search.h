// Plain 2D searches on the motion graph (no automaton), the yardsticks of the planner:
//  - DijkstraFlood: one Dijkstra from the start over every reachable safe cell (the "plain
//    Dijkstra flood" the planner's total time is compared with; also used for reachability
//    in infeasibility diagnoses);
//  - GridAStar: point-to-point A* with the octile heuristic (consistent on this graph), with a
//    workspace reused across queries so a chain of searches does not pay O(cells) each;
//  - ChainedLowerBound: plain 2D A* between consecutive visit targets of a product path. Its
//    cost is a lower bound on the product path's cost (the product path visits the same
//    targets in the same order, under more constraints) and its time is what a planner that
//    already knew the visit order would need. Each segment is searched from the robot's side
//    (the yardstick issue 3 states its target against) or, to see how much a search's
//    direction costs on a map, from the segment's end: the direction the LTL heuristic's
//    cost-to-go searches run in (cost_to_go_field.h). The two can differ by an order of
//    magnitude on one segment, either way: an A* floods the cells that the octile distance
//    puts nearer the goal than the way round an obstacle, and how many there are depends on
//    the side the search comes from.
// Same moves and costs as the product graph (grid_graph.h). Complexity O(N log N).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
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

  // Cost of a shortest path from any safe cell of `sources` to any safe cell of `targets`
  // (+inf if none), with the octile distance to the targets' bounding box as the (consistent)
  // heuristic. After `budget` expansions (budget < 0: no limit) it gives up and returns the
  // smallest f still open, a lower bound of that cost, with exact = false.
  struct SetCost {
    double cost = 0;
    bool exact = true;
  };
  absl::StatusOr<SetCost> Cost(std::span<const PaddedIndex> sources,
                               std::span<const PaddedIndex> targets, std::int64_t budget,
                               const CancelToken& cancel = {});
  std::int64_t expanded() const { return expanded_; }

 private:
  // Per-query state in pages of 1024 cells, allocated on first touch and reset lazily (a page
  // whose generation is not the current query's is stale): a query costs what it explores,
  // never O(cells) of allocation or clearing.
  static constexpr int kPageBits = 10;
  struct Page {
    double g[1u << kPageBits];
    std::uint8_t flags[1u << kPageBits];  // kClosed | kTarget
    std::uint32_t generation = 0;
  };
  static constexpr std::uint8_t kClosed = 1, kTarget = 2;
  Page& PageOf(PaddedIndex p);

  const GridGraph* graph_;
  Connectivity connectivity_;
  std::vector<std::unique_ptr<Page>> pages_;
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

enum class ChainDirection { kFromStart, kFromGoal };

absl::StatusOr<ChainedBound> ChainedLowerBound(
    const GridGraph& graph, Connectivity connectivity, PaddedIndex start,
    const std::vector<PaddedIndex>& targets, ChainDirection direction = ChainDirection::kFromStart,
    const CancelToken& cancel = {});

}  // namespace ltlcg::plan
