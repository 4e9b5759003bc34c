// The order key of the planner's A* searches (product_search.h, cost_to_go_field.h,
// grid_search.h): f = g + h rounded down to a multiple of 2^-30 cell units; the reverse
// searches hold it as a fixed-point integer (FixedSearchKey).
//
// Why round: on an 8-connected grid every cell of the parallelogram of optimal paths between
// two cells has the same exact f, but the computed values differ in their last bits (g and h
// add up steps of 1 and sqrt 2 in different orders). Ordered by the raw doubles, a search
// breaks those ties by rounding noise, so it expands much of the parallelogram; once the noise
// is rounded away the ties are real, and the searches' tie-breaks (larger g first, or the
// radix heap's order) follow one optimal path. On an open 200 x 200 map the product search
// expanded 23,705 nodes for a 366-cell path before, 366 after; over the bench suite, a quarter
// as many in all (BENCHMARKS.md, session 16).
//
// Why the searches stay optimal: rounded keys order nodes whose f differ by less than a
// quantum arbitrarily, so an A* stopping at the first goal it takes out can return a path up
// to one quantum (about 9.3e-10) dearer than the best. Two paths of at most L moves that
// differ in their counts of straight and diagonal moves differ in cost by |a + b sqrt 2| for
// integers |a|, |b| <= L, not both 0; that is at least 1 / ((1 + sqrt 2) L), since
// |a + b sqrt 2| * |a - b sqrt 2| = |a^2 - 2 b^2| >= 1. Below 4 * 10^8 moves that gap exceeds
// a quantum, so the path returned has the optimal move counts, and the cost reported from
// them (grid_graph.h) is exactly the optimum. A lower bound read off a rounded key (a
// frontier bound) stays a lower bound, since the key rounds down.
//
// Keys of 2^22 cells and more are left as they are (there the double's own precision is
// coarser than the quantum).
#pragma once

#include <bit>
#include <cstdint>

namespace ltlcg::plan {

inline double SearchKey(double f) {
  constexpr double kScale = 0x1p30;
  if (!(f < 0x1p22)) return f;  // also +inf
  // f >= 0: truncation is floor, and both conversions are exact below 2^52.
  return static_cast<double>(static_cast<std::int64_t>(f * kScale)) / kScale;
}

// The same key as an integer, for the reverse searches' radix heap (radix_heap.h): it orders
// keys like SearchKey and converts back exactly, but spares the searches' inner loop the
// conversion back to double (a plan 1-8 % faster, BENCHMARKS.md, session 23).
//  - Below 2^33: fixed point, SearchKey(f) * 2^30. Below 2^22 both round f * 2^30 down to an
//    integer; from 2^22 on f * 2^30 is one already, so SearchKey's unrounded f is kept too.
//  - From 2^33 on, and +inf: the double's own bit pattern with the top bit set, above every
//    fixed-point key (those stay below 2^63), and ordered like the doubles, which SearchKey
//    leaves unrounded there. One task segment on a map within the default cell limit (16 M
//    cells) stays below 2^25, but a product path's cost-to-go sums its segments, and on a
//    huge map with many automaton states it can pass 2^33.
//  - Below 0 (a question's need can be) the key is 0, the smallest.
inline constexpr std::uint64_t kUnscaledSearchKey = std::uint64_t{1} << 63;

inline std::uint64_t FixedSearchKey(double f) {
  if (f < 0x1p33) [[likely]] {
    return f > 0 ? static_cast<std::uint64_t>(f * 0x1p30) : 0;
  }
  return kUnscaledSearchKey | std::bit_cast<std::uint64_t>(f);
}

inline double FixedKeyValue(std::uint64_t key) {
  if (key & kUnscaledSearchKey) return std::bit_cast<double>(key & ~kUnscaledSearchKey);
  return static_cast<double>(key) * 0x1p-30;
}

}  // namespace ltlcg::plan
