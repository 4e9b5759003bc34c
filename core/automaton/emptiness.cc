#include "core/automaton/emptiness.h"

#include <algorithm>
#include <deque>

namespace ltlcg::automaton {
namespace {

using EdgeRef = std::pair<std::int32_t, std::int32_t>;

// SCC number of every state reachable from the initial state (-1 otherwise).
std::vector<std::int32_t> ComputeSccs(const Gba& gba, std::int32_t* num_sccs) {
  const std::int32_t n = gba.num_states();
  std::vector<std::int32_t> index(n, -1), low(n, 0), scc(n, -1);
  std::vector<std::uint8_t> on_stack(n, 0);
  std::vector<std::int32_t> stack;
  std::vector<std::pair<std::int32_t, std::size_t>> calls;  // (state, next edge to explore)
  std::int32_t counter = 0;
  *num_sccs = 0;
  auto visit = [&](std::int32_t v) {
    index[v] = low[v] = counter++;
    stack.push_back(v);
    on_stack[v] = 1;
    calls.emplace_back(v, 0);
  };
  visit(gba.initial);
  while (!calls.empty()) {
    auto& [v, i] = calls.back();
    if (i < gba.edges[v].size()) {
      const std::int32_t w = gba.edges[v][i++].dst;
      if (index[w] < 0) {
        visit(w);  // invalidates v and i; the loop re-reads calls.back()
      } else if (on_stack[w]) {
        low[v] = std::min(low[v], index[w]);
      }
      continue;
    }
    const std::int32_t done = v;
    calls.pop_back();
    if (!calls.empty()) low[calls.back().first] = std::min(low[calls.back().first], low[done]);
    if (low[done] == index[done]) {
      std::int32_t w;
      do {
        w = stack.back();
        stack.pop_back();
        on_stack[w] = 0;
        scc[w] = *num_sccs;
      } while (w != done);
      ++*num_sccs;
    }
  }
  return scc;
}

// Acceptance sets edge e belongs to, as a mark over 0..k-1.
void MarkCovered(const Gba::Edge& e, std::vector<std::uint8_t>& covered) {
  std::size_t j = 0;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(covered.size()); ++i) {
    if (j < e.postponed.size() && e.postponed[j] == i) {
      ++j;
    } else {
      covered[i] = 1;
    }
  }
}

bool CoversSomething(const Gba::Edge& e, const std::vector<std::uint8_t>& covered) {
  std::size_t j = 0;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(covered.size()); ++i) {
    if (j < e.postponed.size() && e.postponed[j] == i) {
      ++j;
    } else if (!covered[i]) {
      return true;
    }
  }
  return false;
}

// Shortest path (BFS) from `from` to an edge satisfying `goal`, using only states `allowed`.
// The returned path ends with that edge; empty if none.
template <typename Allowed, typename Goal>
std::vector<EdgeRef> PathToEdge(const Gba& gba, std::int32_t from, Allowed&& allowed, Goal&& goal) {
  std::vector<EdgeRef> parent(gba.num_states(), {-1, -1});
  std::vector<std::uint8_t> seen(gba.num_states(), 0);
  std::deque<std::int32_t> queue{from};
  seen[from] = 1;
  while (!queue.empty()) {
    const std::int32_t u = queue.front();
    queue.pop_front();
    for (std::int32_t i = 0; i < static_cast<std::int32_t>(gba.edges[u].size()); ++i) {
      const Gba::Edge& e = gba.edges[u][i];
      if (!allowed(e.dst)) continue;
      if (goal(e)) {
        std::vector<EdgeRef> path{{u, i}};
        for (std::int32_t s = u; s != from; s = parent[s].first) path.push_back(parent[s]);
        std::reverse(path.begin(), path.end());
        return path;
      }
      if (!seen[e.dst]) {
        seen[e.dst] = 1;
        parent[e.dst] = {u, i};
        queue.push_back(e.dst);
      }
    }
  }
  return {};
}

}  // namespace

absl::StatusOr<std::optional<AcceptingLasso>> FindAcceptingLasso(const Gba& gba,
                                                                 const CancelToken* cancel) {
  if (gba.num_states() == 0) return std::nullopt;
  std::int32_t num_sccs = 0;
  const std::vector<std::int32_t> scc = ComputeSccs(gba, &num_sccs);
  if (cancel != nullptr) {
    if (absl::Status s = cancel->Check(); !s.ok()) return s;
  }
  const std::size_t k = static_cast<std::size_t>(gba.num_acceptance_sets());

  // Acceptance sets covered by internal edges, per SCC.
  std::vector<std::vector<std::uint8_t>> covered(num_sccs, std::vector<std::uint8_t>(k, 0));
  std::vector<std::uint8_t> has_internal(num_sccs, 0);
  for (std::int32_t q = 0; q < gba.num_states(); ++q) {
    if (scc[q] < 0) continue;
    for (const Gba::Edge& e : gba.edges[q]) {
      if (scc[e.dst] != scc[q]) continue;
      has_internal[scc[q]] = 1;
      MarkCovered(e, covered[scc[q]]);
    }
  }
  std::int32_t accepting = -1;
  for (std::int32_t c = 0; c < num_sccs && accepting < 0; ++c) {
    if (has_internal[c] &&
        std::all_of(covered[c].begin(), covered[c].end(), [](std::uint8_t x) { return x != 0; })) {
      accepting = c;
    }
  }
  if (accepting < 0) return std::nullopt;

  AcceptingLasso lasso;
  auto in_scc = [&](std::int32_t q) { return scc[q] == accepting; };
  auto anywhere = [](std::int32_t) { return true; };
  std::int32_t entry = gba.initial;
  if (!in_scc(entry)) {
    lasso.prefix =
        PathToEdge(gba, gba.initial, anywhere, [&](const Gba::Edge& e) { return in_scc(e.dst); });
    entry = gba.edges[lasso.prefix.back().first][lasso.prefix.back().second].dst;
  }
  std::vector<std::uint8_t> done(k, 0);
  std::int32_t at = entry;
  auto walk = [&](const std::vector<EdgeRef>& path) {
    // Cannot happen in a strongly connected accepting SCC; guards against an endless loop.
    if (path.empty()) return false;
    for (const EdgeRef& r : path) {
      const Gba::Edge& e = gba.edges[r.first][r.second];
      MarkCovered(e, done);
      lasso.cycle.push_back(r);
      at = e.dst;
    }
    return true;
  };
  while (std::any_of(done.begin(), done.end(), [](std::uint8_t x) { return x == 0; })) {
    if (!walk(PathToEdge(gba, at, in_scc,
                         [&](const Gba::Edge& e) { return CoversSomething(e, done); }))) {
      return absl::InternalError("emptiness check: accepting SCC without a covering cycle");
    }
  }
  if (at != entry || lasso.cycle.empty()) {
    if (!walk(PathToEdge(gba, at, in_scc, [&](const Gba::Edge& e) { return e.dst == entry; }))) {
      return absl::InternalError("emptiness check: accepting SCC without a cycle");
    }
  }
  return lasso;
}

}  // namespace ltlcg::automaton
