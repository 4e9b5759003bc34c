#include "core/plan/cost_to_go_field.h"

#include <algorithm>
#include <cmath>

namespace ltlcg::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

CostToGoField::CostToGoField(const GridGraph& graph, Connectivity connectivity,
                             std::span<const std::int32_t> cell_class, std::vector<Kind> class_kind,
                             std::span<const Seed> seeds, PaddedIndex target, SeedRefiner refiner)
    : graph_(&graph),
      connectivity_(connectivity),
      cell_class_(cell_class),
      class_kind_(std::move(class_kind)),
      refiner_(std::move(refiner)),
      target_col_(static_cast<std::int32_t>(target % graph.stride())),
      target_row_(static_cast<std::int32_t>(target / graph.stride())),
      pages_((graph.padded_size() >> kPageBits) + 1) {
  seeds_.reserve(seeds.size());
  for (const Seed& s : seeds) {
    if (std::isfinite(s.value)) seeds_.push_back(s);
  }
  for (std::uint32_t i = 0; i < seeds_.size(); ++i) PushSeed(i);
}

std::unique_ptr<CostToGoField> CostToGoField::SteeredAt(PaddedIndex target) const {
  auto copy = std::make_unique<CostToGoField>(*graph_, connectivity_, cell_class_, class_kind_,
                                              std::span<const Seed>{}, target, refiner_);
  for (std::size_t i = 0; i < pages_.size(); ++i) {
    if (pages_[i] == nullptr) continue;
    copy->pages_[i] = std::make_unique<Page>(*pages_[i]);
    ++copy->pages_allocated_;
  }
  copy->seeds_ = seeds_;
  open_.ForEach([&](std::uint64_t /*key*/, QueueItem item) {
    // Entries of closed cells (Resume would skip them) are left behind. A seed's page may not
    // exist yet: the constructor queues seeds without touching their cells.
    if (item & kSeedTag) {
      const std::uint32_t seed = item & ~kSeedTag;
      const PaddedIndex cell = seeds_[seed].cell;
      const Page* page = pages_[cell >> kPageBits].get();
      if (page == nullptr || page->closed[cell & kPageMask] != kClosed) copy->PushSeed(seed);
      return;
    }
    const Page& page = *pages_[item >> kPageBits];
    const std::uint32_t off = item & kPageMask;
    if (page.closed[off] != kClosed) copy->PushCell(item, page.f[off], copy->TargetDistance(item));
  });
  return copy;
}

void CostToGoField::NewPage(std::unique_ptr<Page>& page) {
  page = std::make_unique_for_overwrite<Page>();
  std::fill(std::begin(page->f), std::end(page->f), kInf);
  std::fill(std::begin(page->closed), std::end(page->closed), std::uint8_t{kOpen});
  ++pages_allocated_;
}

void CostToGoField::Resume(PaddedIndex query, std::int64_t budget, double need) {
  const double query_h = TargetDistance(query);
  const auto stride = static_cast<PaddedIndex>(graph_->stride());
  const std::int64_t stop_at = budget < 0 ? -1 : expanded_ + budget;
  while (!open_.empty() && expanded_ != stop_at) {
    // F(query) can no longer improve, or its bound is as high as asked.
    if (open_.TopKey() >= FixedSearchKey(std::min(F(query), need) + query_h)) return;
    const QueueItem item = open_.Top();
    open_.Pop();
    Seed* const seed = item & kSeedTag ? &seeds_[item & ~kSeedTag] : nullptr;
    const PaddedIndex cell = seed ? seed->cell : item;
    Page& page = PageOf(cell);
    const std::uint32_t off = cell & kPageMask;
    if (page.closed[off] == kClosed) continue;
    const double value = seed ? seed->value : page.f[off];
    if (seed && refiner_ && page.closed[off] == kOpen) {
      // Worth refining only up to where the seed would be behind the next entry or past what
      // this question needs (plus a step, so a seed is not asked again for every expansion).
      const double next = open_.empty() ? kInf : FixedKeyValue(open_.TopKey());
      const double enough = std::min(next, std::min(F(query), need) + query_h);
      const double seed_need = enough - TargetDistance(cell) + kRefineStep;
      const Refined refined = refiner_(cell, seed_need);  // may resume other states' fields
      if (refined.final) page.closed[off] = kRefined;
      if (refined.value > value) {
        seed->value = refined.value;
        if (refined.value < kInf) PushSeed(item & ~kSeedTag);
        continue;
      }
    }
    page.closed[off] = kClosed;
    ++expanded_;
    const std::int32_t col = static_cast<std::int32_t>(cell % stride);
    const std::int32_t row = static_cast<std::int32_t>(cell / stride);
    // Moves are symmetric (grid_graph.h), so the predecessors of a cell are its neighbours.
    graph_->ForEachMove(cell, connectivity_, [&](PaddedIndex x, int dir) {
      const double fx = value + GridGraph::StepCost(dir);
      double& cur = F(x);
      if (fx >= cur) return;
      cur = fx;
      if (class_kind_[cell_class_[x]] != Kind::kPass) return;
      PushCell(x, fx, TargetDistanceAt(col + GridGraph::kDx[dir], row + GridGraph::kDy[dir]));
    });
  }
}

}  // namespace ltlcg::plan
