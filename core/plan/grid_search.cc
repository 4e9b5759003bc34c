#include "core/plan/grid_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace ltlcg::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Entry {
  double f, g;
  PaddedIndex p;
};
struct EntryAfter {
  bool operator()(const Entry& a, const Entry& b) const {
    return a.f > b.f || (a.f == b.f && a.g < b.g);
  }
};

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

absl::StatusOr<FloodResult> DijkstraFlood(const GridGraph& graph, Connectivity connectivity,
                                          PaddedIndex start, const CancelToken& cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  FloodResult out;
  out.dist.assign(graph.padded_size(), kInf);
  if (start >= graph.padded_size() || !graph.Safe(start)) {
    out.ms = MsSince(t0);
    return out;
  }
  std::vector<Entry> open;
  const EntryAfter after;
  out.dist[start] = 0;
  open.push_back({0, 0, start});
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), after);
    const Entry e = open.back();
    open.pop_back();
    if (e.g > out.dist[e.p]) continue;
    if ((++out.settled & 4095) == 0) {
      if (absl::Status s = cancel.Check(); !s.ok()) return s;
    }
    graph.ForEachMove(e.p, connectivity, [&](PaddedIndex n, int dir) {
      const double g2 = e.g + GridGraph::StepCost(dir);
      if (g2 >= out.dist[n]) return;
      out.dist[n] = g2;
      open.push_back({g2, g2, n});
      std::push_heap(open.begin(), open.end(), after);
    });
  }
  out.ms = MsSince(t0);
  return out;
}

GridAStar::GridAStar(const GridGraph& graph, Connectivity connectivity)
    : graph_(&graph),
      connectivity_(connectivity),
      g_(graph.padded_size(), kInf),
      stamp_(graph.padded_size(), 0),
      closed_(graph.padded_size(), 0) {}

absl::StatusOr<double> GridAStar::Cost(PaddedIndex a, PaddedIndex b, const CancelToken& cancel) {
  const GridGraph& graph = *graph_;
  if (a >= graph.padded_size() || b >= graph.padded_size() || !graph.Safe(a) || !graph.Safe(b)) {
    return kInf;
  }
  ++generation_;
  const map::Cell cb = graph.Unpad(b);
  auto h = [&](PaddedIndex p) {
    const map::Cell c = graph.Unpad(p);
    const double dx = std::abs(c.col - cb.col), dy = std::abs(c.row - cb.row);
    return connectivity_ == Connectivity::k4 ? dx + dy
                                             : std::max(dx, dy) + (kSqrt2 - 1) * std::min(dx, dy);
  };
  auto g = [&](PaddedIndex p) -> double& {
    if (stamp_[p] != generation_) {
      stamp_[p] = generation_;
      g_[p] = kInf;
      closed_[p] = 0;
    }
    return g_[p];
  };
  std::vector<Entry> open;
  const EntryAfter after;
  g(a) = 0;
  open.push_back({h(a), 0, a});
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), after);
    const Entry e = open.back();
    open.pop_back();
    if (e.g > g(e.p) || closed_[e.p]) continue;
    closed_[e.p] = 1;
    if ((++expanded_ & 4095) == 0) {
      if (absl::Status s = cancel.Check(); !s.ok()) return s;
    }
    if (e.p == b) return e.g;
    graph.ForEachMove(e.p, connectivity_, [&](PaddedIndex n, int dir) {
      const double g2 = e.g + GridGraph::StepCost(dir);
      double& gn = g(n);
      if (g2 >= gn) return;
      gn = g2;
      closed_[n] = 0;
      open.push_back({g2 + h(n), g2, n});
      std::push_heap(open.begin(), open.end(), after);
    });
  }
  return kInf;
}

std::vector<PaddedIndex> VisitTargets(const ProductPath& path) {
  std::vector<PaddedIndex> targets;
  for (std::size_t i = 1; i < path.cells.size(); ++i) {
    if (path.states[i] != path.states[i - 1]) targets.push_back(path.cells[i]);
  }
  if (path.cells.size() > 1 && (targets.empty() || targets.back() != path.cells.back())) {
    targets.push_back(path.cells.back());
  }
  return targets;
}

absl::StatusOr<ChainedBound> ChainedLowerBound(const GridGraph& graph, Connectivity connectivity,
                                               PaddedIndex start,
                                               const std::vector<PaddedIndex>& targets,
                                               const CancelToken& cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  ChainedBound out;
  GridAStar astar(graph, connectivity);
  PaddedIndex from = start;
  for (PaddedIndex to : targets) {
    absl::StatusOr<double> c = astar.Cost(from, to, cancel);
    if (!c.ok()) return c.status();
    out.cost_cells += *c;
    ++out.segments;
    from = to;
  }
  out.expanded = astar.expanded();
  out.ms = MsSince(t0);
  return out;
}

}  // namespace ltlcg::plan
