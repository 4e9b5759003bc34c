// The obstacle-aware cost-to-go of ONE automaton state q, computed lazily by a resumable
// reverse A* (Silver's "reverse resumable A*"): the per-state field h(., q) of the LTL
// heuristic (ltl_heuristic.h), exact within the current task segment.
//
// Every cell y has an entering value V(y), the cost still to pay once the robot steps onto y
// while in state q:
//   blocked      (T(q, class(y)) is a sink):              V(y) = +inf
//   terminal     (class(y) changes the state or ends the task from q; the caller's seeds):
//                                                         V(y) = seed(y), which the search's
//                                                         moves never change (only the lazy
//                                                         refinement below raises it)
//   pass-through (T(q, class(y)) = q and stopping on y is not accepted):  V(y) = F(y)
// and the field is
//   F(x) = min over legal moves x -> y (grid_graph.h) of step(x, y) + V(y),
// the cost of the cheapest path that stays in q from x until it enters a terminal cell y,
// plus seed(y). With seeds that are lower bounds of the cost-to-go after the state change
// (eq. 5's g), F(x) is a lower bound of every product path from (x, q), and by construction
// F(x) <= step(x, y) + V(y) on every move: the heuristic's consistency (ltl_heuristic.h).
//
// The search runs backwards from all terminal cells at once (key = V + octile distance to a
// target cell, the first cell asked for; octile is consistent for reverse moves too, so values
// settle exactly), and only as far as the questions need: Exact(p) resumes it until F(p)
// can no longer improve (F(p) + octile(p, target) <= smallest open key); LowerBound(p) resumes
// it for a bounded number of expansions and otherwise answers with the frontier's bound. On an
// open map the frontier bound is exact on every cell of an optimal path to the target, so a
// forward A* that follows those paths pays little more than one 2D A* per task segment.
//
// Lazy seeds: a seed's value may be only a cheap lower bound of V (the heuristic's eq. 5 g of
// the seed's region). With a refiner, whenever the search is about to expand a seed it asks
// the refiner for a better lower bound of V at that cell (the cost-to-go of the next task
// segment there), as high as needed to put the seed behind the next entry, and if that is
// higher puts the seed back with it, until the refiner says its answer is final: a seed whose
// region only looked cheap then costs a few questions instead of a flood of the area around
// it. The field is then F under the refined seeds, still a lower bound of every product path
// (the refined values are), and the frontier bounds stay valid and growing, since a seed's key
// only rises before the seed is expanded.
//
// Complexity: O(S + E) queue operations for S seeds and E cells expanded (at most the
// reachable cells, one full Dijkstra flood), each O(1) amortised plus its moves between the
// radix heap's buckets (radix_heap.h: at most 64 each), plus the refiner's cost, once per
// seed expanded; memory: 9 bytes per cell in pages of 256 cells allocated on first touch, so
// proportional to what the questions explored (small pages set up little memory that the
// searches never visit; 1024-cell pages cost gen2000/P4/disj about 5 % more search).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "core/plan/grid_graph.h"
#include "core/plan/radix_heap.h"
#include "core/plan/search_key.h"

namespace ltlcg::plan {

class CostToGoField {
 public:
  enum class Kind : std::uint8_t { kPass, kTerminal, kBlocked };
  struct Seed {
    PaddedIndex cell;
    double value;  // V of a terminal cell (finite; terminal cells without a seed are blocked)
  };

  // A lower bound of V at a seed cell, asked when the seed is about to be expanded: `value`
  // below the seed's own is ignored, +inf drops the seed (no accepting path from there).
  // Unless `final`, the refiner may be asked again the next time the seed comes up, so each
  // answer can be cheap and partial; it must answer `final` after finitely many questions
  // (the heuristic's does: its own search runs out of cells).
  struct Refined {
    double value;
    bool final;
  };
  // `need`: the value past which the seed would no longer be next in line; the refiner may
  // stop once its bound reaches it.
  using SeedRefiner = std::function<Refined(PaddedIndex seed, double need)>;

  // class_kind[k] classifies the cells of class k; terminal cells not listed in `seeds` act as
  // blocked. `target` steers the search: the cell the first question will be about, or one
  // central to the cells the questions will be about.
  CostToGoField(const GridGraph& graph, Connectivity connectivity,
                std::span<const std::int32_t> cell_class, std::vector<Kind> class_kind,
                std::span<const Seed> seeds, PaddedIndex target, SeedRefiner refiner = {});

  // Exact F(p) for a cell p of the grid (+inf: no terminal cell is reachable through
  // pass-through cells).
  double Exact(PaddedIndex p) {
    if (!graph_->Safe(p)) return std::numeric_limits<double>::infinity();
    double& f = F(p);
    if (!open_.empty() && open_.TopKey() < FixedSearchKey(f + TargetDistance(p))) Resume(p, -1);
    return f;
  }

  // A lower bound of F(p) after at most `budget` more expansions: F(p) once settled, else
  // the A* frontier bound smallest open key - octile(p, target), which every unsettled cell
  // obeys. At any moment these values form a consistent heuristic over the moves that keep
  // the state (settled neighbours: exact; settled next to unsettled: F(p) + octile(p, target)
  // <= smallest key; unsettled pairs: octile is 1-Lipschitz), and each cell's value only
  // grows as the search goes on (the smallest key never decreases, an unsettled cell's bound
  // stays below its exact value), so a value read earlier never exceeds one read later plus
  // the move between them.
  double LowerBound(PaddedIndex p, std::int64_t budget) {
    if (!graph_->Safe(p)) return std::numeric_limits<double>::infinity();
    const double h = TargetDistance(p);
    if (budget > 0 && !Settled(p, h)) Resume(p, budget);
    return BoundAt(p, h);
  }

  // LowerBound(p, 0), without touching memory: a cell this search never reached has no page,
  // and reading its bound must not give it one (the heuristic reads every search of a state).
  double CurrentBound(PaddedIndex p) const {
    if (!graph_->Safe(p)) return std::numeric_limits<double>::infinity();
    return BoundAt(p, TargetDistance(p));
  }

  // A lower bound of F(p) that is at least `need` unless it is exact: resumes until p is
  // settled or the frontier bound at p reaches `need`.
  double BoundAtLeast(PaddedIndex p, double need) {
    if (!graph_->Safe(p)) return std::numeric_limits<double>::infinity();
    const double h = TargetDistance(p);
    const double f = StoredF(p);
    if (open_.empty() || open_.TopKey() >= FixedSearchKey(std::min(f, need) + h)) {
      return FrontierBound(p, h);
    }
    Resume(p, -1, need);
    return FrontierBound(p, h);
  }

  // A copy of this search steered at `target` instead: its settled cells, its frontier and
  // its seeds as refined so far, the queue re-keyed for the new target. Settled values stay
  // exact and the frontier bound stays valid under any consistent steering, so the copy goes
  // on from where this search is rather than flooding again from the seeds; and since its
  // seeds start at least as high as this search's, it is a consistent field on its own. Its
  // expanded() counts only its own expansions. O(pages + open entries).
  std::unique_ptr<CostToGoField> SteeredAt(PaddedIndex target) const;

  // F(p) can no longer change (Exact(p) would return at once). `target_distance` is
  // TargetDistance(p). Reads without touching memory: a cell this search never reached has no
  // page, and asking whether it is settled must not give it one.
  bool Settled(PaddedIndex p, double target_distance) const {
    return open_.empty() || open_.TopKey() >= FixedSearchKey(StoredF(p) + target_distance);
  }
  bool Settled(PaddedIndex p) const { return Settled(p, TargetDistance(p)); }
  // Octile (4-connected: Manhattan) distance from p to the target cell. Inline: every queued
  // cell pays it.
  double TargetDistance(PaddedIndex p) const {
    const auto stride = static_cast<PaddedIndex>(graph_->stride());
    return TargetDistanceAt(static_cast<std::int32_t>(p % stride),
                            static_cast<std::int32_t>(p / stride));
  }
  // TargetDistance of the cell in padded column `col`, row `row`, for callers that step from
  // a cell's coordinates to its neighbours' (Resume) or ask several searches about one cell,
  // instead of dividing for each.
  double TargetDistanceAt(std::int32_t col, std::int32_t row) const {
    const double dx = std::abs(col - target_col_);
    const double dy = std::abs(row - target_row_);
    return FreeGridDistance(dx, dy, connectivity_);
  }

  std::int64_t expanded() const { return expanded_; }
  std::int64_t pages() const { return pages_allocated_; }

 private:
  static constexpr int kPageBits = 8;
  static constexpr std::uint32_t kPageMask = (1u << kPageBits) - 1;
  // closed[]: kOpen, kClosed (expanded), or kRefined (a seed whose refinement is final: it is
  // expanded when it next comes up, without asking again).
  enum : std::uint8_t { kOpen, kClosed, kRefined };
  // How far (cells) past the next entry a refinement is asked to push a seed: smaller steps
  // ask again more often, larger ones refine further than needed. Over the bench suite, 4
  // against 1 expands 0.7 % more reverse cells but asks fewer questions: search 358-374 ->
  // 346-352 ms, gen1000/P64/seq8 total/flood 1.53-1.58 -> 1.41-1.44 (three interleaved
  // pairs); 8 refines too far (gen2000/P4/disj 0.88-0.91 -> 1.00-1.01), 0.25 asks too often.
  static constexpr double kRefineStep = 4;
  struct Page {
    double f[1u << kPageBits];
    std::uint8_t closed[1u << kPageBits];
  };
  // What the queue holds: a pass-through cell, whose value is its F when it comes out (a cell
  // queued again after F improved comes out first with the lower key, and its older entries
  // then find it closed), or kSeedTag | i for seeds_[i], whose value is the seed's. Four bytes
  // instead of a cell and a value: the queue's entries move between the radix heap's buckets,
  // and their size is most of that cost. Padded indices stay below 2^31 (the map cell limit).
  using QueueItem = std::uint32_t;
  static constexpr QueueItem kSeedTag = QueueItem{1} << 31;

  double& F(PaddedIndex p) { return PageOf(p).f[p & kPageMask]; }
  // F(p) as stored, +inf for a cell without a page; allocates nothing.
  double StoredF(PaddedIndex p) const {
    const Page* page = pages_[p >> kPageBits].get();
    return page != nullptr ? page->f[p & kPageMask] : std::numeric_limits<double>::infinity();
  }
  Page& PageOf(PaddedIndex p) {
    std::unique_ptr<Page>& page = pages_[p >> kPageBits];
    if (!page) NewPage(page);
    return *page;
  }
  void NewPage(std::unique_ptr<Page>& page);
  // The one place a pass-through cell's key is formed; Resume passes the target distance it
  // stepped to from the expanded cell's coordinates. Forced inline: left to -O2, the call
  // from Resume's move loop stopped inlining the heap's Push, and search time rose 15 to 30 %.
  [[gnu::always_inline]] void PushCell(PaddedIndex p, double f, double target_distance) {
    open_.Push(FixedSearchKey(f + target_distance), p);
  }
  void PushSeed(std::uint32_t i) {
    open_.Push(FixedSearchKey(seeds_[i].value + TargetDistance(seeds_[i].cell)), kSeedTag | i);
  }
  // Expands until F(p) is settled, its frontier bound reaches `need`, or `budget` cells were
  // expanded (budget < 0: no limit).
  void Resume(PaddedIndex p, std::int64_t budget,
              double need = std::numeric_limits<double>::infinity());
  // The current lower bound of a safe cell p: F(p) once settled, else the frontier bound.
  double BoundAt(PaddedIndex p, double target_distance) const {
    return Settled(p, target_distance) ? StoredF(p) : FrontierBound(p, target_distance);
  }
  double FrontierBound(PaddedIndex p, double target_distance) const {
    const double f = StoredF(p);
    if (open_.empty()) return f;
    return std::max(0.0, std::min(f, FixedKeyValue(open_.TopKey()) - target_distance));
  }

  const GridGraph* graph_;
  Connectivity connectivity_;
  std::span<const std::int32_t> cell_class_;
  std::vector<Kind> class_kind_;
  SeedRefiner refiner_;
  std::int32_t target_col_, target_row_;  // padded coordinates
  std::vector<std::unique_ptr<Page>> pages_;
  std::vector<Seed> seeds_;  // as refined so far
  RadixHeap<QueueItem> open_;
  std::int64_t expanded_ = 0, pages_allocated_ = 0;
};

}  // namespace ltlcg::plan
