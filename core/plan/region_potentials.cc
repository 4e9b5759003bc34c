#include "core/plan/region_potentials.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <utility>

namespace ltlcg::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 0 where a (non-sink) state stops on a region's class, +inf elsewhere: where both algorithms
// start.
std::vector<double> StopZeros(const LetterClasses& lc, std::span<const std::int32_t> region_class) {
  const std::int32_t num_q = lc.num_states;
  std::vector<double> potential(region_class.size() * num_q, kInf);
  for (std::size_t r = 0; r < region_class.size(); ++r) {
    for (StateId q = 0; q < num_q; ++q) {
      if (!lc.IsSink(q) && lc.Stop(q, region_class[r])) potential[r * num_q + q] = 0;
    }
  }
  return potential;
}

// The reachable states, each after every state it depends on (T(q, k) != q for an event class
// k that has regions), or nullopt if those dependencies form a cycle. Iterative depth-first
// search, O(Q * K).
std::optional<std::vector<StateId>> DependencyOrder(const LetterClasses& lc,
                                                    std::span<const std::uint8_t> reachable,
                                                    const std::vector<std::uint8_t>& has_region) {
  const std::int32_t num_q = lc.num_states;
  enum : std::uint8_t { kNew, kOnStack, kDone };
  std::vector<std::uint8_t> mark(num_q, kNew);
  std::vector<StateId> order;
  std::vector<std::pair<StateId, std::int32_t>> stack;  // (state, next class to look at)
  for (StateId root = 0; root < num_q; ++root) {
    if (!reachable[root] || mark[root] != kNew) continue;
    stack.assign(1, {root, 0});
    mark[root] = kOnStack;
    while (!stack.empty()) {
      auto& [q, k] = stack.back();
      if (k == lc.num_classes) {
        mark[q] = kDone;
        order.push_back(q);
        stack.pop_back();
        continue;
      }
      const std::int32_t cls = k++;
      if (!has_region[cls] || !IsEvent(lc, q, cls)) continue;
      const StateId q2 = lc.Next(q, cls);
      // Unreachable successors (finished states) are constants: 0 or +inf.
      if (q2 == q || !reachable[q2] || mark[q2] == kDone) continue;
      if (mark[q2] == kOnStack) return std::nullopt;
      mark[q2] = kOnStack;
      stack.push_back({q2, 0});  // invalidates q and k, which are not used again
    }
  }
  return order;
}

}  // namespace

std::vector<double> RegionPotentials(const LetterClasses& lc,
                                     std::span<const std::uint8_t> reachable,
                                     std::span<const std::int32_t> region_class,
                                     std::span<const CellBox> boxes) {
  const std::int32_t num_q = lc.num_states;
  const std::size_t n = region_class.size();
  std::vector<std::uint8_t> has_region(lc.num_classes, 0);
  for (std::int32_t k : region_class) has_region[k] = 1;
  const std::optional<std::vector<StateId>> order = DependencyOrder(lc, reachable, has_region);
  if (!order) return RegionPotentialsByDijkstra(lc, reachable, region_class, boxes);

  std::vector<double> potential = StopZeros(lc, region_class);
  // Per state, its event regions r' with finite g(r', T(q, k(r'))) (final already: a later
  // state, a constant, or 0 on a stop self-loop) as columns of doubles (box corners are cell
  // indices, exact in doubles), so that the loop over them is a branch-free reduction.
  std::vector<double> weight, min_col, max_col, min_row, max_row;
  for (StateId q : *order) {
    for (std::vector<double>* column : {&weight, &min_col, &max_col, &min_row, &max_row}) {
      column->clear();
    }
    for (std::size_t r2 = 0; r2 < n; ++r2) {
      const std::int32_t k2 = region_class[r2];
      if (!IsEvent(lc, q, k2)) continue;
      const double w = potential[r2 * num_q + lc.Next(q, k2)];
      if (!(w < kInf)) continue;
      weight.push_back(w);
      min_col.push_back(boxes[r2].min_col);
      max_col.push_back(boxes[r2].max_col);
      min_row.push_back(boxes[r2].min_row);
      max_row.push_back(boxes[r2].max_row);
    }
    const std::size_t events = weight.size();
    for (std::size_t r = 0; r < n; ++r) {
      double& g = potential[r * num_q + q];
      if (g == 0) continue;  // a stop
      const double c0 = boxes[r].min_col, c1 = boxes[r].max_col;
      const double w0 = boxes[r].min_row, w1 = boxes[r].max_row;
      double best = g;
      // BoxGap's arithmetic, so each sum is the one the Dijkstra forms (the test compares the
      // tables bit for bit). Written out on columns of doubles rather than calling BoxGap on
      // CellBoxes: that made this sweep 2.5-2.7x slower at 256 and 1024 regions
      // (bench_plan BM_RegionPotentialsSweep, 136 -> 260 us and 2.0 -> 5.6 ms).
      for (std::size_t e = 0; e < events; ++e) {
        const double dx = std::max(0.0, std::max(min_col[e] - c1, c0 - max_col[e]));
        const double dy = std::max(0.0, std::max(min_row[e] - w1, w0 - max_row[e]));
        best = std::min(best, weight[e] + FreeGridDistance(dx, dy, Connectivity::k8));
      }
      g = best;
    }
  }
  return potential;
}

std::vector<double> RegionPotentialsByDijkstra(const LetterClasses& lc,
                                               std::span<const std::uint8_t> reachable,
                                               std::span<const std::int32_t> region_class,
                                               std::span<const CellBox> boxes) {
  const std::int32_t num_q = lc.num_states;
  const std::int32_t n = static_cast<std::int32_t>(region_class.size());
  std::vector<double> potential = StopZeros(lc, region_class);
  // Reverse edges of the (region, state) graph: (r, q) -> (r2, T(q, k(r2))) costs c(r, r2)
  // for every r, so per target node we only store the source states q.
  std::vector<std::vector<StateId>> preds(static_cast<std::size_t>(n) * num_q);
  for (StateId q = 0; q < num_q; ++q) {
    if (!reachable[q]) continue;
    for (std::int32_t r2 = 0; r2 < n; ++r2) {
      const std::int32_t k2 = region_class[r2];
      if (IsEvent(lc, q, k2)) preds[r2 * num_q + lc.Next(q, k2)].push_back(q);
    }
  }
  using Item = std::pair<double, std::int32_t>;  // (g, r * Q + q)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (std::int32_t node = 0; node < n * num_q; ++node) {
    if (potential[node] == 0) queue.push({0.0, node});
  }
  while (!queue.empty()) {
    const auto [d, node] = queue.top();
    queue.pop();
    if (d > potential[node]) continue;
    const std::int32_t r2 = node / num_q;
    for (StateId q : preds[node]) {
      for (std::int32_t r = 0; r < n; ++r) {
        if (lc.Stop(q, region_class[r])) continue;  // potential 0 already
        double& cur = potential[r * num_q + q];
        if (d >= cur) continue;  // c >= 0 cannot improve it
        const double nd = d + BoxGap(boxes[r], boxes[r2], Connectivity::k8);
        if (nd < cur) {
          cur = nd;
          queue.push({nd, r * num_q + q});
        }
      }
    }
  }
  return potential;
}

}  // namespace ltlcg::plan
