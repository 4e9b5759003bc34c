#include "core/plan/product_search.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <memory>
#include <type_traits>

#include "absl/strings/str_cat.h"
#include "core/plan/search_key.h"

namespace ltlcg::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Pages of 64 cells (1 KB of records): an A* corridor crosses rows, and every row it crosses
// touches a page of each state it passes in, so small pages keep what a search initialises
// close to what it visits (1024-cell pages cost gen2000/P4/seq2 about 5 % of its search). The
// price, one page pointer per 64 cells and state, is 0.1 byte per cell.
constexpr int kPageBits = 6;
constexpr std::uint32_t kPageMask = (1u << kPageBits) - 1;

struct NodeRecord {
  double g = kInf;
  StateId parent_state = -1;
  std::uint8_t parent_dir = 0;  // direction of the move INTO this node
  std::uint8_t closed = 0;
};

// (state, padded cell) -> record, paged per state.
class NodeTable {
 public:
  NodeTable(std::int32_t num_states, std::size_t padded_size) : pages_(num_states) {
    for (auto& state_pages : pages_) state_pages.resize((padded_size >> kPageBits) + 1);
  }

  NodeRecord& Get(StateId q, PaddedIndex p) {
    auto& page = pages_[q][p >> kPageBits];
    if (!page) page = std::make_unique<NodeRecord[]>(std::size_t{1} << kPageBits);
    return page[p & kPageMask];
  }

  // Cells closed in at least one state: per page, the states' closed flags OR-ed together
  // (straight loops over each state's page, no per-cell walk across the states).
  std::int64_t DistinctClosedCells() const {
    std::int64_t count = 0;
    const std::size_t num_pages = pages_.empty() ? 0 : pages_[0].size();
    std::array<std::uint8_t, kPageMask + 1> closed;
    for (std::size_t i = 0; i < num_pages; ++i) {
      bool any = false;
      for (const auto& state_pages : pages_) {
        const NodeRecord* page = state_pages[i].get();
        if (page == nullptr) continue;
        if (!any) closed.fill(0);
        any = true;
        for (std::uint32_t off = 0; off <= kPageMask; ++off) closed[off] |= page[off].closed;
      }
      if (!any) continue;
      for (std::uint8_t c : closed) count += c;
    }
    return count;
  }

 private:
  std::vector<std::vector<std::unique_ptr<NodeRecord[]>>> pages_;
};

struct OpenEntry {
  double f;  // SearchKey(g + h)
  double g;
  PaddedIndex p;
  StateId q;
};

// Min-heap order on f, then larger g first (A* along one path across a plateau of equal f).
struct OpenAfter {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    return a.f > b.f || (a.f == b.f && a.g < b.g);
  }
};
// Dijkstra (f = g): a tie-break could never decide and would only cost its comparison.
struct CostAfter {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const { return a.f > b.f; }
};

struct ZeroHeuristic {
  double Value(PaddedIndex, StateId, std::int32_t) { return 0.0; }
};

template <typename Heuristic>
absl::StatusOr<ProductPath> Search(const ProductProblem& problem, Heuristic& heuristic,
                                   const SearchOptions& options, const CancelToken& cancel) {
  if (absl::Status s = ValidateProblem(problem); !s.ok()) return s;
  const auto t0 = std::chrono::steady_clock::now();
  const GridGraph& graph = *problem.graph;
  const LetterClasses& lc = *problem.classes;
  const std::int32_t* letter = problem.letters->of_cell.data();
  const std::int32_t* class_of_letter = lc.class_of_letter.data();
  auto cls = [&](PaddedIndex p) { return class_of_letter[letter[p]]; };

  ProductPath out;
  out.reached.assign(lc.num_states, 0);
  NodeTable table(lc.num_states, graph.padded_size());
  std::vector<OpenEntry> open;
  const std::conditional_t<std::is_same_v<Heuristic, ZeroHeuristic>, CostAfter, OpenAfter> after;

  const PaddedIndex start = problem.start;
  const StateId q0 = problem.start_state;
  if (graph.Safe(start) && !lc.IsSink(q0)) {
    out.reached[q0] = 1;
    const double h0 = heuristic.Value(start, q0, cls(start));
    out.stats.start_h = h0;
    if (h0 != kInf) {
      table.Get(q0, start).g = 0;
      open.push_back({SearchKey(h0), 0.0, start, q0});
    }
  }

  PaddedIndex goal_p = 0;
  StateId goal_q = -1;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), after);
    const OpenEntry e = open.back();
    open.pop_back();
    NodeRecord& rec = table.Get(e.q, e.p);
    if (e.g > rec.g || rec.closed) continue;  // stale entry
    rec.closed = 1;
    if ((++out.stats.expanded & 4095) == 0) {
      if (absl::Status s = cancel.Check(); !s.ok()) return s;
      if (out.stats.expanded > options.max_expanded) {
        return absl::ResourceExhaustedError(
            absl::StrCat("search expanded more than ", options.max_expanded, " nodes"));
      }
    }
    if (lc.Stop(e.q, cls(e.p))) {
      goal_p = e.p;
      goal_q = e.q;
      break;
    }
    const StateId* next_row = lc.next.data() + static_cast<std::size_t>(e.q) * lc.num_classes;
    graph.ForEachMove(e.p, problem.connectivity, [&](PaddedIndex n, int dir) {
      const std::int32_t k = cls(n);
      const StateId q2 = next_row[k];
      if (lc.IsSink(q2)) return;
      const double g2 = e.g + GridGraph::StepCost(dir);
      NodeRecord& r2 = table.Get(q2, n);
      if (g2 >= r2.g) return;
      out.reached[q2] = 1;  // generated, even if the heuristic proves it hopeless
      const double h2 = heuristic.Value(n, q2, k);
      if (h2 == kInf) return;
      if (r2.closed) {
        r2.closed = 0;
        ++out.stats.reopened;
      }
      r2.g = g2;
      r2.parent_state = e.q;
      r2.parent_dir = static_cast<std::uint8_t>(dir);
      ++out.stats.generated;
      open.push_back({SearchKey(g2 + h2), g2, n, q2});
      std::push_heap(open.begin(), open.end(), after);
    });
  }

  if (goal_q >= 0) {
    out.found = true;
    PaddedIndex p = goal_p;
    StateId q = goal_q;
    while (true) {
      out.cells.push_back(p);
      out.states.push_back(q);
      const NodeRecord& r = table.Get(q, p);
      if (r.parent_state < 0) break;  // the root (start, q0)
      const int dir = r.parent_dir;
      (dir < 4 ? out.straight_moves : out.diagonal_moves) += 1;
      p -= graph.Offset(dir);
      q = r.parent_state;
    }
    std::reverse(out.cells.begin(), out.cells.end());
    std::reverse(out.states.begin(), out.states.end());
  }
  out.stats.distinct_cells = table.DistinctClosedCells();
  out.stats.search_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace

absl::StatusOr<ProductPath> SearchProductAStar(const ProductProblem& problem,
                                               LtlHeuristic& heuristic,
                                               const SearchOptions& options,
                                               const CancelToken& cancel) {
  return Search(problem, heuristic, options, cancel);
}

absl::StatusOr<ProductPath> SearchProductDijkstra(const ProductProblem& problem,
                                                  const SearchOptions& options,
                                                  const CancelToken& cancel) {
  ZeroHeuristic zero;
  return Search(problem, zero, options, cancel);
}

}  // namespace ltlcg::plan
