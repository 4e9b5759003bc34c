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
      pages_((graph.padded_size() >> kPageBits) + 1) {
  if (target == kNoTarget) {
    steered_ = false;
  } else {
    const map::Cell t = graph.Unpad(target);
    target_col_ = t.col;
    target_row_ = t.row;
  }
  open_.Reserve(seeds.size());
  for (const Seed& s : seeds) {
    if (std::isfinite(s.value)) open_.Push(s.value + TargetDistance(s.cell), {s.value, s.cell});
  }
}

std::unique_ptr<CostToGoField> CostToGoField::SteeredAt(PaddedIndex target) const {
  auto copy = std::make_unique<CostToGoField>(*graph_, connectivity_, cell_class_, class_kind_,
                                              std::span<const Seed>{}, target, refiner_);
  for (std::size_t i = 0; i < pages_.size(); ++i) {
    if (pages_[i] == nullptr) continue;
    copy->pages_[i] = std::make_unique<Page>(*pages_[i]);
    ++copy->pages_allocated_;
  }
  copy->open_.Reserve(open_.size());
  open_.ForEach([&](double /*key*/, const Entry& e) {
    // Stale entries (Resume would skip them) are left behind. A seed's page may not exist
    // yet: the constructor queues seeds without touching their cells.
    if (const Page* page = pages_[e.cell >> kPageBits].get()) {
      const std::uint32_t off = e.cell & kPageMask;
      if (page->closed[off] == kClosed) return;
      if (class_kind_[cell_class_[e.cell]] == Kind::kPass && e.value > page->f[off]) return;
    }
    copy->open_.Push(e.value + copy->TargetDistance(e.cell), e);
  });
  return copy;
}

void CostToGoField::NewPage(std::unique_ptr<Page>& page) {
  page = std::make_unique_for_overwrite<Page>();
  std::fill(std::begin(page->f), std::end(page->f), kInf);
  std::fill(std::begin(page->closed), std::end(page->closed), std::uint8_t{kOpen});
  ++pages_allocated_;
}

double CostToGoField::TargetDistance(PaddedIndex p) const {
  if (!steered_) return 0;
  const std::int32_t stride = graph_->stride();
  const double dx = std::abs(static_cast<std::int32_t>(p % stride) - 1 - target_col_);
  const double dy = std::abs(static_cast<std::int32_t>(p / stride) - 1 - target_row_);
  return FreeGridDistance(dx, dy, connectivity_);
}

void CostToGoField::Push(PaddedIndex p, double value) {
  open_.Push(value + TargetDistance(p), {value, p});
}

void CostToGoField::Resume(PaddedIndex query, std::int64_t budget, double need) {
  const double query_h = TargetDistance(query);
  const std::int64_t stop_at = budget < 0 ? -1 : expanded_ + budget;
  while (!open_.empty() && expanded_ != stop_at) {
    // F(query) can no longer improve, or its bound is as high as asked.
    if (open_.TopKey() >= std::min(F(query), need) + query_h) return;
    const Entry e = open_.Top();
    open_.Pop();
    Page& page = PageOf(e.cell);
    const std::uint32_t off = e.cell & kPageMask;
    // Entries of pass-through cells carry F, superseded when F improved since; terminal
    // entries carry the seed, pushed once and again each time a refinement raised it.
    if (page.closed[off] == kClosed) continue;
    const Kind kind = class_kind_[cell_class_[e.cell]];
    if (kind == Kind::kPass && e.value > page.f[off]) continue;
    if (kind == Kind::kTerminal && refiner_ && page.closed[off] == kOpen) {
      // Worth refining only up to where the seed would be behind the next entry or past what
      // this question needs (plus a step, so a seed is not asked again for every expansion).
      const double next = open_.empty() ? kInf : open_.TopKey();
      const double enough = std::min(next, std::min(F(query), need) + query_h);
      const double seed_need = enough - TargetDistance(e.cell) + kRefineStep;
      const Refined refined = refiner_(e.cell, seed_need);  // may resume other states' fields
      if (refined.final) page.closed[off] = kRefined;
      if (refined.value > e.value) {
        if (refined.value < kInf) Push(e.cell, refined.value);
        continue;
      }
    }
    page.closed[off] = kClosed;
    ++expanded_;
    // Moves are symmetric (grid_graph.h), so the predecessors of e.cell are its neighbours.
    graph_->ForEachMove(e.cell, connectivity_, [&](PaddedIndex x, int dir) {
      const double fx = e.value + GridGraph::StepCost(dir);
      double& cur = F(x);
      if (fx >= cur) return;
      cur = fx;
      if (class_kind_[cell_class_[x]] == Kind::kPass) Push(x, fx);
    });
  }
}

}  // namespace ltlcg::plan
