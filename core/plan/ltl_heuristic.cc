#include "core/plan/ltl_heuristic.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <queue>

#include "core/plan/grid_search.h"
#include "core/plan/octile_distance.h"

namespace ltlcg::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kUnknownCost = -1;  // label_cost_ entry not computed yet

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool IsEvent(const LetterClasses& lc, StateId q, std::int32_t k) {
  if (lc.IsSink(q)) return false;
  const StateId q2 = lc.Next(q, k);
  return !lc.IsSink(q2) && (q2 != q || lc.Stop(q2, k));
}

}  // namespace

float LtlHeuristic::RoundDown(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

absl::StatusOr<LtlHeuristic> LtlHeuristic::Build(const ProductProblem& problem,
                                                 const CancelToken& cancel) {
  if (absl::Status s = ValidateProblem(problem); !s.ok()) return s;
  const auto t0 = std::chrono::steady_clock::now();
  LtlHeuristic h;
  h.problem_ = &problem;
  h.classes_ = problem.classes;
  const LetterClasses& lc = *problem.classes;
  const GridGraph& graph = *problem.graph;

  // Event classes, their regions (8-connected components of safe event cells of one class)
  // and each region's boundary: the closest pair of two disjoint regions always lies on their
  // boundaries (the cell after the first one on a shortest octile path would otherwise be a
  // closer member).
  // Only states the search can reach matter (successors of reachable states are reachable,
  // so the bound stays consistent on them); this keeps the pre-read initial state, for which
  // every letter is an event, out of the tables.
  h.reachable_.assign(lc.num_states, 0);
  std::vector<StateId> todo = {problem.start_state};
  h.reachable_[problem.start_state] = 1;
  while (!todo.empty()) {
    const StateId q = todo.back();
    todo.pop_back();
    for (std::int32_t k = 0; k < lc.num_classes; ++k) {
      const StateId q2 = lc.Next(q, k);
      if (!h.reachable_[q2]) {
        h.reachable_[q2] = 1;
        todo.push_back(q2);
      }
    }
  }
  // A state where stopping is accepted on every class makes every node a goal (h = 0); its
  // events would only add useless regions (often the whole free space), so it is skipped as
  // a source. Its potential is 0 on every region anyway.
  for (StateId q = 0; q < lc.num_states; ++q) {
    bool all_stop = true;
    for (std::int32_t k = 0; k < lc.num_classes && all_stop; ++k) all_stop = lc.Stop(q, k);
    if (all_stop) h.reachable_[q] = 0;
  }
  h.is_event_.assign(lc.num_classes, 0);
  // Classes that change the state somewhere are split into regions; classes that are events
  // only by ending the task where the robot is (T(q, k) = q, Stop) have potential 0 there, so
  // one region per class loses nothing and keeps free space a single region.
  std::vector<std::uint8_t> progress(lc.num_classes, 0);
  h.entered_by_change_.assign(static_cast<std::size_t>(lc.num_states) * lc.num_classes, 0);
  for (StateId q = 0; q < lc.num_states; ++q) {
    if (!h.reachable_[q]) continue;
    for (std::int32_t k = 0; k < lc.num_classes; ++k) {
      if (!IsEvent(lc, q, k)) continue;
      h.is_event_[k] = 1;
      progress[k] |= lc.Next(q, k) != q;
      if (lc.Next(q, k) != q) {
        h.entered_by_change_[static_cast<std::size_t>(lc.Next(q, k)) * lc.num_classes + k] = 1;
      }
    }
  }
  std::vector<std::int32_t> class_region(lc.num_classes, -1);
  const std::int32_t w = graph.stride();
  const std::int32_t offsets[8] = {1, -1, w, -w, w + 1, w - 1, -w + 1, -w - 1};
  auto in_class = [&](PaddedIndex n, std::int32_t k) {
    return graph.Safe(n) && problem.cell_class[n] == k;
  };
  h.region_of_.assign(graph.padded_size(), -1);
  std::vector<std::vector<PaddedIndex>> region_boundary;
  std::vector<PaddedIndex> stack;
  bool whole_classes = false;
  for (std::int32_t r = 0; r < graph.height() && !whole_classes; ++r) {
    if (r % 256 == 0) {
      if (absl::Status s = cancel.Check(); !s.ok()) return s;
    }
    for (PaddedIndex p = graph.Pad({0, r}), end = p + graph.width(); p < end; ++p) {
      if (!graph.Safe(p) || h.region_of_[p] >= 0) continue;
      const std::int32_t k = problem.cell_class[p];
      if (!h.is_event_[k]) continue;
      if (!progress[k]) {
        if (class_region[k] < 0) {
          class_region[k] = static_cast<std::int32_t>(h.region_class_.size());
          h.region_class_.push_back(k);
          region_boundary.emplace_back();
        }
        h.region_of_[p] = class_region[k];
        for (std::int32_t off : offsets) {
          if (!in_class(p + off, k)) {
            region_boundary[class_region[k]].push_back(p);
            break;
          }
        }
        continue;
      }
      if (static_cast<std::int32_t>(h.region_class_.size()) == kMaxRegions) {
        whole_classes = true;  // too fragmented: fall back to one region per class
        break;
      }
      const std::int32_t id = static_cast<std::int32_t>(h.region_class_.size());
      h.region_class_.push_back(k);
      region_boundary.emplace_back();
      h.region_of_[p] = id;
      stack.assign(1, p);
      while (!stack.empty()) {
        const PaddedIndex x = stack.back();
        stack.pop_back();
        bool on_boundary = false;
        for (std::int32_t off : offsets) {
          const PaddedIndex n = x + off;
          if (!in_class(n, k)) {
            on_boundary = true;
          } else if (h.region_of_[n] < 0) {
            h.region_of_[n] = id;
            stack.push_back(n);
          }
        }
        if (on_boundary) region_boundary[id].push_back(x);
      }
    }
  }
  if (whole_classes) {
    class_region.assign(lc.num_classes, -1);
    h.region_class_.clear();
    region_boundary.clear();
    for (PaddedIndex p = 0; p < graph.padded_size(); ++p) {
      h.region_of_[p] = -1;
      if (!graph.Safe(p) || !h.is_event_[problem.cell_class[p]]) continue;
      const std::int32_t k = problem.cell_class[p];
      if (class_region[k] < 0) {
        class_region[k] = static_cast<std::int32_t>(h.region_class_.size());
        h.region_class_.push_back(k);
        region_boundary.emplace_back();
      }
      h.region_of_[p] = class_region[k];
      for (std::int32_t off : offsets) {
        if (!in_class(p + off, k)) {
          region_boundary[class_region[k]].push_back(p);
          break;
        }
      }
    }
  }
  // Each region's cells (the seeds of the per-state fields), in one pass.
  const std::size_t num_regions = h.region_class_.size();
  h.region_start_.assign(num_regions + 1, 0);
  for (std::int32_t r : h.region_of_) {
    if (r >= 0) ++h.region_start_[r + 1];
  }
  for (std::size_t r = 0; r < num_regions; ++r) h.region_start_[r + 1] += h.region_start_[r];
  h.region_cells_.resize(h.region_start_[num_regions]);
  {
    std::vector<std::uint32_t> fill(h.region_start_.begin(), h.region_start_.end() - 1);
    for (PaddedIndex p = 0; p < graph.padded_size(); ++p) {
      if (h.region_of_[p] >= 0) h.region_cells_[fill[h.region_of_[p]]++] = p;
    }
  }
  h.PrepareLabelCosts(std::move(region_boundary));
  if (absl::Status s = cancel.Check(); !s.ok()) return s;
  h.ComputePotentials();
  if (absl::Status s = h.TightenChainCosts(cancel); !s.ok()) return s;
  h.state_.assign(lc.num_states, kUnknown);
  h.fields_.resize(lc.num_states);
  h.kinds_.resize(lc.num_states);
  h.seeds_.resize(lc.num_states);
  h.build_ms_ = MsSince(t0);
  return h;
}

void LtlHeuristic::PrepareLabelCosts(std::vector<std::vector<PaddedIndex>> boundary) {
  const GridGraph& graph = *problem_->graph;
  const std::size_t n = region_class_.size();
  label_cost_.assign(n * n, kUnknownCost);
  boundary_ = std::move(boundary);
  boundary_coords_.assign(n, {});
  boxes_.clear();
  for (std::size_t a = 0; a < n; ++a) {
    label_cost_[a * n + a] = 0;
    CellBox& box = boxes_.emplace_back();
    for (PaddedIndex x : boundary_[a]) {
      const map::Cell c = graph.Unpad(x);
      boundary_coords_[a].push_back(c);
      box.Add(c);
    }
  }
}

double LtlHeuristic::LabelCost(std::size_t a, std::size_t b) {
  const std::size_t n = region_class_.size();
  double& memo = label_cost_[a * n + b];
  if (memo != kUnknownCost) return memo;
  const GridGraph& graph = *problem_->graph;
  // A region with a long boundary (free space, a big room) gets one distance transform, which
  // gives its distance to every other region at once; two small regions are compared
  // boundary cell by boundary cell. Only pairs the eq. 5 relaxation asks for are computed.
  constexpr std::size_t kLargeBoundary = 1024;
  const std::size_t large = boundary_[a].size() > kLargeBoundary   ? a
                            : boundary_[b].size() > kLargeBoundary ? b
                                                                   : n;
  if (large < n) {
    scratch_.assign(graph.padded_size(), kInf);
    for (PaddedIndex x : boundary_[large]) scratch_[x] = 0;
    OctileDistanceTransform(scratch_, graph.width(), graph.height());
    for (std::size_t o = 0; o < n; ++o) {
      if (o == large || label_cost_[large * n + o] != kUnknownCost) continue;  // keep tightened
      double best = kInf;
      for (PaddedIndex y : boundary_[o]) best = std::min(best, scratch_[y]);
      label_cost_[large * n + o] = label_cost_[o * n + large] = best;
    }
    return memo;
  }
  // Any lower bound of the cells' distance keeps the heuristic consistent (see the header);
  // when the exact scan would be long, the octile gap of the bounding boxes is used (tight for
  // the compact regions objects and doorways make).
  if (boundary_coords_[a].size() * boundary_coords_[b].size() > kMaxExactPairs) {
    const double gap = BoxGap(boxes_[a], boxes_[b], Connectivity::k8);
    label_cost_[a * n + b] = label_cost_[b * n + a] = gap;
    return gap;
  }
  double best = kInf;
  for (const map::Cell& x : boundary_coords_[a]) {
    for (const map::Cell& y : boundary_coords_[b]) {
      const int dx = std::abs(x.col - y.col), dy = std::abs(x.row - y.row);
      best = std::min(best, FreeGridDistance(dx, dy, Connectivity::k8));
    }
  }
  label_cost_[a * n + b] = label_cost_[b * n + a] = best;
  return best;
}

void LtlHeuristic::ComputePotentials() {
  const LetterClasses& lc = *classes_;
  const std::int32_t num_q = lc.num_states;
  const std::int32_t n = static_cast<std::int32_t>(region_class_.size());
  potential_.assign(static_cast<std::size_t>(n) * num_q, kInf);
  // Reverse edges of the (region, state) graph: (r, q) -> (r2, T(q, k(r2))) costs c(r, r2)
  // for every r, so per target node we only store the source states q.
  std::vector<std::vector<StateId>> preds(static_cast<std::size_t>(n) * num_q);
  for (StateId q = 0; q < num_q; ++q) {
    if (!reachable_[q]) continue;
    for (std::int32_t r2 = 0; r2 < n; ++r2) {
      const std::int32_t k2 = region_class_[r2];
      if (IsEvent(lc, q, k2)) preds[r2 * num_q + lc.Next(q, k2)].push_back(q);
    }
  }
  using Item = std::pair<double, std::int32_t>;  // (g, r * Q + q)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (std::int32_t r = 0; r < n; ++r) {
    for (StateId q = 0; q < num_q; ++q) {
      if (!lc.IsSink(q) && lc.Stop(q, region_class_[r])) {
        potential_[r * num_q + q] = 0;
        queue.push({0.0, r * num_q + q});
      }
    }
  }
  while (!queue.empty()) {
    const auto [d, node] = queue.top();
    queue.pop();
    if (d > potential_[node]) continue;
    const std::int32_t r2 = node / num_q;
    for (StateId q : preds[node]) {
      for (std::int32_t r = 0; r < n; ++r) {
        if (lc.Stop(q, region_class_[r])) continue;  // potential 0 already
        double& cur = potential_[r * num_q + q];
        if (d >= cur) continue;  // c >= 0 cannot improve it
        const double nd = d + LabelCost(r, r2);
        if (nd < cur) {
          cur = nd;
          queue.push({nd, r * num_q + q});
        }
      }
    }
  }
}

absl::Status LtlHeuristic::TightenChainCosts(const CancelToken& cancel) {
  const LetterClasses& lc = *classes_;
  const GridGraph& graph = *problem_->graph;
  const std::size_t n = region_class_.size();
  const std::size_t num_q = static_cast<std::size_t>(lc.num_states);
  const PaddedIndex start = problem_->start;
  const StateId q_start = problem_->start_state;
  if (n == 0 || !graph.Safe(start) || lc.IsSink(q_start) ||
      lc.Stop(q_start, problem_->cell_class[start])) {
    return absl::OkStatus();
  }
  // The first hop, start -> region: octile to the region's box until tightened.
  const map::Cell s = graph.Unpad(start);
  std::vector<double> start_cost(n);
  std::vector<std::uint8_t> start_tight(n, 0);
  for (std::size_t r = 0; r < n; ++r) {
    start_cost[r] = BoxGap(CellBox::Of(s), boxes_[r], problem_->connectivity);
  }
  std::vector<std::uint8_t> tight(n * n, 0);
  for (std::size_t r = 0; r < n; ++r) tight[r * n + r] = 1;
  GridAStar search(graph, problem_->connectivity);
  std::int64_t budget = static_cast<std::int64_t>(graph.padded_size() / 2);
  // Tightens one cost to the grid distance (or the search's bound when a budget runs out).
  auto tighten = [&](std::span<const PaddedIndex> from, std::size_t to,
                     double& cost) -> absl::Status {
    const std::int64_t before = search.expanded();
    // A hop whose detour would flood a whole room keeps the search's partial bound instead.
    const auto cap = static_cast<std::int64_t>(kTighteningCellsPerStep * (cost + 16));
    absl::StatusOr<GridAStar::SetCost> d =
        search.Cost(from, boundary_[to], std::min(budget, cap), cancel);
    if (!d.ok()) return d.status();
    budget -= search.expanded() - before;
    tightening_expanded_ += search.expanded() - before;
    cost = std::max(cost, d->cost);
    return absl::OkStatus();
  };
  for (std::int32_t round = 0; round < kMaxTighteningRounds && budget > 0; ++round) {
    bool tightened = false;
    // The cheapest chain under the current costs, hop by hop along eq. 5's minima.
    std::size_t r = n;
    double best = kInf;
    for (std::size_t r1 = 0; r1 < n; ++r1) {
      const std::int32_t k = region_class_[r1];
      if (!IsEvent(lc, q_start, k)) continue;
      const double v = start_cost[r1] + potential_[r1 * num_q + lc.Next(q_start, k)];
      if (v < best) best = v, r = r1;
    }
    if (r == n) break;
    if (region_of_[start] == static_cast<std::int32_t>(r)) {
      start_cost[r] = 0, start_tight[r] = 1;  // already inside
    } else if (!start_tight[r]) {
      if (absl::Status st = tighten({&start, 1}, r, start_cost[r]); !st.ok()) return st;
      start_tight[r] = 1;
      tightened = true;
    }
    StateId q = lc.Next(q_start, region_class_[r]);
    for (std::size_t hops = 0; !lc.Stop(q, region_class_[r]) && hops < n * num_q && budget > 0;
         ++hops) {
      std::size_t next = n;
      best = kInf;
      for (std::size_t r2 = 0; r2 < n; ++r2) {
        const std::int32_t k2 = region_class_[r2];
        if (!IsEvent(lc, q, k2)) continue;
        const double v = LabelCost(r, r2) + potential_[r2 * num_q + lc.Next(q, k2)];
        if (v < best) best = v, next = r2;
      }
      if (next == n) break;
      if (!tight[r * n + next]) {
        double& c = label_cost_[r * n + next];
        if (absl::Status st = tighten(boundary_[r], next, c); !st.ok()) return st;
        label_cost_[next * n + r] = c;
        tight[r * n + next] = tight[next * n + r] = 1;
        tightened = true;
      }
      q = lc.Next(q, region_class_[next]);
      r = next;
    }
    if (!tightened) break;
    ComputePotentials();
  }
  return absl::OkStatus();
}

double LtlHeuristic::Potential(PaddedIndex p, StateId q) const {
  const std::int32_t r = region_of_[p];
  if (r < 0) return kInf;
  return potential_[static_cast<std::size_t>(r) * classes_->num_states + q];
}

void LtlHeuristic::StartState(StateId q) {
  const LetterClasses& lc = *classes_;
  state_[q] = kDead;
  if (lc.IsSink(q)) return;
  // Classes of q: into a sink (blocked), events (terminal, seeded with g after the change, 0
  // where the task ends), the rest keep the state (pass-through).
  std::vector<CostToGoField::Kind>& kind = kinds_[q];
  kind.assign(lc.num_classes, CostToGoField::Kind::kPass);
  for (std::int32_t k = 0; k < lc.num_classes; ++k) {
    if (lc.IsSink(lc.Next(q, k))) {
      kind[k] = CostToGoField::Kind::kBlocked;
    } else if (IsEvent(lc, q, k)) {
      kind[k] = CostToGoField::Kind::kTerminal;
    }
  }
  std::vector<CostToGoField::Seed>& seeds = seeds_[q];
  for (std::size_t r = 0; r < region_class_.size(); ++r) {
    const std::int32_t k = region_class_[r];
    if (kind[k] != CostToGoField::Kind::kTerminal) continue;
    const double v = potential_[r * lc.num_states + lc.Next(q, k)];
    if (!std::isfinite(v)) continue;
    for (std::uint32_t i = region_start_[r]; i < region_start_[r + 1]; ++i) {
      seeds.push_back({region_cells_[i], v});
    }
  }
  if (!seeds.empty()) state_[q] = kReady;
}

double LtlHeuristic::FieldValue(PaddedIndex p, StateId q, std::int32_t k) {
  if (state_[q] == kUnknown) StartState(q);
  if (state_[q] == kDead) return kInf;
  std::vector<std::unique_ptr<CostToGoField>>& fields = fields_[q];
  auto start_field = [&](PaddedIndex target) -> CostToGoField& {
    fields.push_back(std::make_unique<CostToGoField>(*problem_->graph, problem_->connectivity,
                                                     problem_->cell_class, kinds_[q], seeds_[q],
                                                     target));
    ++fields_computed_;
    return *fields.back();
  };
  if (fields.empty()) start_field(p);
  if (entered_by_change_[static_cast<std::size_t>(q) * classes_->num_classes + k]) {
    // Exact, from a search where p is settled, else from the search steered nearest to p, or
    // if that is far, from a new search steered at p (one steered elsewhere would flood the
    // area between: entering another chair than the first one the search met).
    CostToGoField* best = nullptr;
    for (const auto& f : fields) {
      if (f->Settled(p)) return f->Exact(p);
      if (best == nullptr || f->TargetDistance(p) < best->TargetDistance(p)) best = f.get();
    }
    if (best->TargetDistance(p) > kNewFieldDistance && fields.size() < kMaxFieldsPerState) {
      best = &start_field(p);
    }
    return best->Exact(p);
  }
  // The largest of the searches' lower bounds (a max of consistent, growing bounds is one);
  // only the newest, steered at the latest entry, is resumed.
  double v = fields.back()->LowerBound(p, kFieldBudget);
  for (std::size_t i = 0; i + 1 < fields.size() && std::isfinite(v); ++i) {
    v = std::max(v, fields[i]->LowerBound(p, 0));
  }
  return v;
}

std::int64_t LtlHeuristic::field_expanded() const {
  std::int64_t n = tightening_expanded_;
  for (const auto& state_fields : fields_) {
    for (const auto& f : state_fields) n += f->expanded();
  }
  return n;
}

}  // namespace ltlcg::plan
