// g(r, q) of the LTL heuristic's eq. 5 over regions (ltl_heuristic.h): a lower bound of the
// cost still to pay once the robot, in automaton state q, stands in region r.
//
//   g(r, q) = 0                                          if Stop(q, k(r)) (q not a sink)
//           = min over regions r' with event(q, k(r')) of c(r, r') + g(r', T(q, k(r')))
//   c(r, r') = the octile gap of the regions' bounding boxes (0 for r = r')
//
// computed for the states marked `reachable` (the others keep 0 where they stop and +inf
// elsewhere: they are no source of events). Table layout: potential[r * Q + q].
//
// Two algorithms compute the same table, float for float (each entry is the same sum
// c + g, taken at its minimum):
//  - RegionPotentials sweeps the states, each once, in reverse topological order when the
//    automaton's event transitions between distinct reachable states form no cycle
//    (sequences, avoidance, until: every formula of the eng2ltl data sets and of the bench
//    suite). O(Q * K) for the order (K classes), then O(R) per (event region, state) pair, in
//    a branch-free loop over the regions' boxes. Otherwise it runs the Dijkstra below.
//  - RegionPotentialsByDijkstra is the general one: a backward Dijkstra over regions x states,
//    which pays a heap operation for each improvement on top of the same O(R) per (event
//    region, state) pair. Exported so that tests can compare the two.
// Memory O(R * Q) either way.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/plan/grid_graph.h"
#include "core/plan/letter_classes.h"

namespace ltlcg::plan {

// event(q, k) of ltl_heuristic.h: q and q' = T(q, k) are not sinks and (q' != q or Stop(q', k)):
// a cell of class k can change the task state, or end the task, from q.
inline bool IsEvent(const LetterClasses& lc, StateId q, std::int32_t k) {
  if (lc.IsSink(q)) return false;
  const StateId q2 = lc.Next(q, k);
  return !lc.IsSink(q2) && (q2 != q || lc.Stop(q2, k));
}

// region_class[r] is region r's class, boxes[r] its bounding box; reachable[q] != 0 marks the
// states to compute.
std::vector<double> RegionPotentials(const LetterClasses& lc,
                                     std::span<const std::uint8_t> reachable,
                                     std::span<const std::int32_t> region_class,
                                     std::span<const CellBox> boxes);

std::vector<double> RegionPotentialsByDijkstra(const LetterClasses& lc,
                                               std::span<const std::uint8_t> reachable,
                                               std::span<const std::int32_t> region_class,
                                               std::span<const CellBox> boxes);

}  // namespace ltlcg::plan
