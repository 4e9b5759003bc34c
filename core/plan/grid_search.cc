#include "core/plan/grid_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/plan/search_key.h"

namespace ltlcg::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Entry {
  double f, g;  // f: SearchKey(g + h) (A*) or g (Dijkstra)
  PaddedIndex p;
};
// A* order: f, then larger g first (along one path to the target across a plateau of equal f).
struct EntryAfter {
  bool operator()(const Entry& a, const Entry& b) const {
    return a.f > b.f || (a.f == b.f && a.g < b.g);
  }
};
// Dijkstra order: f = g, so a tie-break could never decide and would only cost its
// comparison in every sift-down step.
struct CostAfter {
  bool operator()(const Entry& a, const Entry& b) const { return a.f > b.f; }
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
  const CostAfter after;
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
    : graph_(&graph), connectivity_(connectivity), pages_((graph.padded_size() >> kPageBits) + 1) {}

GridAStar::Page& GridAStar::PageOf(PaddedIndex p) {
  std::unique_ptr<Page>& page = pages_[p >> kPageBits];
  if (!page) page = std::make_unique<Page>();
  if (page->generation != generation_) {
    std::fill(std::begin(page->g), std::end(page->g), kInf);
    std::fill(std::begin(page->flags), std::end(page->flags), 0);
    page->generation = generation_;
  }
  return *page;
}

absl::StatusOr<double> GridAStar::Cost(PaddedIndex a, PaddedIndex b, const CancelToken& cancel) {
  absl::StatusOr<SetCost> cost = Cost({&a, 1}, {&b, 1}, -1, cancel);
  if (!cost.ok()) return cost.status();
  return cost->cost;
}

absl::StatusOr<GridAStar::SetCost> GridAStar::Cost(std::span<const PaddedIndex> sources,
                                                   std::span<const PaddedIndex> targets,
                                                   std::int64_t budget, const CancelToken& cancel) {
  const GridGraph& graph = *graph_;
  ++generation_;
  constexpr std::uint32_t kMask = (1u << kPageBits) - 1;
  auto flags = [&](PaddedIndex p) -> std::uint8_t& { return PageOf(p).flags[p & kMask]; };
  auto g = [&](PaddedIndex p) -> double& { return PageOf(p).g[p & kMask]; };
  CellBox target_box;
  for (PaddedIndex t : targets) {
    if (t >= graph.padded_size() || !graph.Safe(t)) continue;
    flags(t) |= kTarget;
    target_box.Add(graph.Unpad(t));
  }
  if (target_box.empty()) return SetCost{kInf, true};
  auto h = [&](PaddedIndex p) {
    return BoxGap(CellBox::Of(graph.Unpad(p)), target_box, connectivity_);
  };
  std::vector<Entry> open;
  const EntryAfter after;
  for (PaddedIndex s : sources) {
    if (s >= graph.padded_size() || !graph.Safe(s) || g(s) == 0) continue;
    g(s) = 0;
    open.push_back({SearchKey(h(s)), 0, s});
  }
  std::make_heap(open.begin(), open.end(), after);
  for (std::int64_t expanded = 0; !open.empty();) {
    std::pop_heap(open.begin(), open.end(), after);
    const Entry e = open.back();
    open.pop_back();
    std::uint8_t& f = flags(e.p);
    if (e.g > g(e.p) || (f & kClosed)) continue;
    if (f & kTarget) return SetCost{e.g, true};
    if (budget >= 0 && expanded == budget) return SetCost{e.f, false};
    f |= kClosed;
    ++expanded;
    if ((++expanded_ & 4095) == 0) {
      if (absl::Status s = cancel.Check(); !s.ok()) return s;
    }
    graph.ForEachMove(e.p, connectivity_, [&](PaddedIndex n, int dir) {
      const double g2 = e.g + GridGraph::StepCost(dir);
      double& gn = g(n);
      if (g2 >= gn) return;
      gn = g2;
      flags(n) &= ~kClosed;
      open.push_back({SearchKey(g2 + h(n)), g2, n});
      std::push_heap(open.begin(), open.end(), after);
    });
  }
  return SetCost{kInf, true};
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
                                               ChainDirection direction,
                                               const CancelToken& cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  ChainedBound out;
  GridAStar astar(graph, connectivity);
  PaddedIndex from = start;
  for (PaddedIndex to : targets) {
    absl::StatusOr<double> c = direction == ChainDirection::kFromStart
                                   ? astar.Cost(from, to, cancel)
                                   : astar.Cost(to, from, cancel);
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
