#include "core/plan/ltl_heuristic.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <queue>

#include "core/plan/octile_distance.h"

namespace ltlcg::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool IsEvent(const LetterClasses& lc, StateId q, std::int32_t k) {
  if (lc.IsSink(q)) return false;
  const StateId q2 = lc.Next(q, k);
  return !lc.IsSink(q2) && (q2 != q || lc.Stop(q2, k));
}

double Octile(const GridGraph& g, PaddedIndex a, PaddedIndex b) {
  const map::Cell ca = g.Unpad(a), cb = g.Unpad(b);
  const double dx = std::abs(ca.col - cb.col), dy = std::abs(ca.row - cb.row);
  return std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
}

// Float copy rounded towards -inf, so the stored bound never exceeds the exact one.
float RoundDown(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

}  // namespace

absl::StatusOr<LtlHeuristic> LtlHeuristic::Build(const ProductProblem& problem,
                                                 const CancelToken& cancel) {
  if (absl::Status s = ValidateProblem(problem); !s.ok()) return s;
  const auto t0 = std::chrono::steady_clock::now();
  LtlHeuristic h;
  h.problem_ = &problem;
  h.classes_ = problem.classes;
  const LetterClasses& lc = *problem.classes;
  const GridGraph& graph = *problem.graph;

  // Event classes, then the boundary of each event class's safe region: the closest pair of
  // two disjoint regions always lies on their boundaries (the cell after the first one on a
  // shortest octile path would otherwise be a closer member).
  std::vector<std::uint8_t> is_event(lc.num_classes, 0);
  for (StateId q = 0; q < lc.num_states; ++q) {
    for (std::int32_t k = 0; k < lc.num_classes; ++k) is_event[k] |= IsEvent(lc, q, k);
  }
  std::vector<std::vector<PaddedIndex>> boundary(lc.num_classes);
  std::vector<std::uint8_t> has_safe(lc.num_classes, 0);
  const std::int32_t w = graph.stride();
  const std::int32_t offsets[8] = {1, -1, w, -w, w + 1, w - 1, -w + 1, -w - 1};
  for (std::int32_t r = 0; r < graph.height(); ++r) {
    if (r % 256 == 0) {
      if (absl::Status s = cancel.Check(); !s.ok()) return s;
    }
    for (PaddedIndex p = graph.Pad({0, r}), end = p + graph.width(); p < end; ++p) {
      if (!graph.Safe(p)) continue;
      const std::int32_t k = problem.cell_class[p];
      if (!is_event[k]) continue;
      has_safe[k] = 1;
      for (std::int32_t off : offsets) {
        const PaddedIndex n = p + off;
        if (!graph.Safe(n) || problem.cell_class[n] != k) {
          boundary[k].push_back(p);
          break;
        }
      }
    }
  }
  h.event_index_.assign(lc.num_classes, -1);
  std::vector<std::vector<PaddedIndex>> event_boundary;
  for (std::int32_t k = 0; k < lc.num_classes; ++k) {
    if (!is_event[k] || !has_safe[k]) continue;
    h.event_index_[k] = static_cast<std::int32_t>(h.events_.size());
    h.events_.push_back(k);
    event_boundary.push_back(std::move(boundary[k]));
  }
  h.ComputeLabelCosts(event_boundary);
  if (absl::Status s = cancel.Check(); !s.ok()) return s;
  h.ComputePotentials();
  h.state_.assign(lc.num_states, kUnknown);
  h.fields_.resize(lc.num_states);
  h.build_ms_ = MsSince(t0);
  return h;
}

void LtlHeuristic::ComputeLabelCosts(const std::vector<std::vector<PaddedIndex>>& boundary) {
  const GridGraph& graph = *problem_->graph;
  const std::size_t n = events_.size();
  label_cost_.assign(n * n, kInf);
  std::size_t total_boundary = 0;
  for (const auto& b : boundary) total_boundary += b.size();
  for (std::size_t a = 0; a < n; ++a) {
    label_cost_[a * n + a] = 0;
    // Per source class: brute force over boundary pairs, or one distance transform from the
    // source boundary when that is cheaper (large regions such as "nothing holds").
    const double brute = static_cast<double>(boundary[a].size()) * total_boundary;
    const double transform = 4.0 * static_cast<double>(graph.padded_size());
    if (brute <= transform) {
      for (std::size_t b = a + 1; b < n; ++b) {
        double best = kInf;
        for (PaddedIndex x : boundary[a]) {
          for (PaddedIndex y : boundary[b]) best = std::min(best, Octile(graph, x, y));
        }
        label_cost_[a * n + b] = std::min(label_cost_[a * n + b], best);
        label_cost_[b * n + a] = label_cost_[a * n + b];
      }
    } else {
      scratch_.assign(graph.padded_size(), kInf);
      for (PaddedIndex x : boundary[a]) scratch_[x] = 0;
      OctileDistanceTransform(scratch_, graph.width(), graph.height());
      for (std::size_t b = 0; b < n; ++b) {
        if (b == a) continue;
        double best = kInf;
        for (PaddedIndex y : boundary[b]) best = std::min(best, scratch_[y]);
        label_cost_[a * n + b] = std::min(label_cost_[a * n + b], best);
        label_cost_[b * n + a] = label_cost_[a * n + b];
      }
    }
  }
}

void LtlHeuristic::ComputePotentials() {
  const LetterClasses& lc = *classes_;
  const std::int32_t num_q = lc.num_states;
  const std::int32_t n = static_cast<std::int32_t>(events_.size());
  potential_.assign(static_cast<std::size_t>(n) * num_q, kInf);
  // Reverse edges of the (event class, state) graph: (e, q) -> (e', T(q, k')) costs
  // c(e, e') for every e, so per target node we only store the source states q.
  std::vector<std::vector<StateId>> preds(static_cast<std::size_t>(n) * num_q);
  for (StateId q = 0; q < num_q; ++q) {
    for (std::int32_t e2 = 0; e2 < n; ++e2) {
      const std::int32_t k2 = events_[e2];
      if (IsEvent(lc, q, k2)) preds[e2 * num_q + lc.Next(q, k2)].push_back(q);
    }
  }
  using Item = std::pair<double, std::int32_t>;  // (g, e * Q + q)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (std::int32_t e = 0; e < n; ++e) {
    for (StateId q = 0; q < num_q; ++q) {
      if (!lc.IsSink(q) && lc.Stop(q, events_[e])) {
        potential_[e * num_q + q] = 0;
        queue.push({0.0, e * num_q + q});
      }
    }
  }
  while (!queue.empty()) {
    const auto [d, node] = queue.top();
    queue.pop();
    if (d > potential_[node]) continue;
    const std::int32_t e2 = node / num_q;
    for (StateId q : preds[node]) {
      for (std::int32_t e = 0; e < n; ++e) {
        const double nd = d + label_cost_[e * n + e2];
        double& cur = potential_[e * num_q + q];
        if (nd < cur && !(lc.Stop(q, events_[e]))) {
          cur = nd;
          queue.push({nd, e * num_q + q});
        }
      }
    }
  }
}

double LtlHeuristic::LabelCost(std::int32_t k1, std::int32_t k2) const {
  const std::int32_t a = event_index_[k1], b = event_index_[k2];
  if (a < 0 || b < 0) return kInf;
  return label_cost_[a * events_.size() + b];
}

double LtlHeuristic::Potential(std::int32_t k, StateId q) const {
  const std::int32_t e = event_index_[k];
  if (e < 0) return kInf;
  return potential_[static_cast<std::size_t>(e) * classes_->num_states + q];
}

void LtlHeuristic::ComputeField(StateId q) {
  const auto t0 = std::chrono::steady_clock::now();
  const LetterClasses& lc = *classes_;
  const GridGraph& graph = *problem_->graph;
  // Seed value per class: g(k, T(q, k)) for event classes of q.
  std::vector<double> seed(lc.num_classes, kInf);
  bool any = false;
  for (std::int32_t k = 0; k < lc.num_classes; ++k) {
    if (event_index_[k] < 0 || !IsEvent(lc, q, k)) continue;
    seed[k] = Potential(k, lc.Next(q, k));
    any |= std::isfinite(seed[k]);
  }
  if (!any) {
    state_[q] = kDead;
    field_ms_ += MsSince(t0);
    return;
  }
  scratch_.assign(graph.padded_size(), kInf);
  const std::uint8_t* safe = graph.padded_safe().data();
  for (std::size_t p = 0; p < scratch_.size(); ++p) {
    if (safe[p]) scratch_[p] = seed[problem_->cell_class[p]];
  }
  OctileDistanceTransform(scratch_, graph.width(), graph.height());
  auto field = std::make_unique_for_overwrite<float[]>(scratch_.size());
  for (std::size_t p = 0; p < scratch_.size(); ++p) field[p] = RoundDown(scratch_[p]);
  fields_[q] = std::move(field);
  state_[q] = kReady;
  ++fields_computed_;
  field_ms_ += MsSince(t0);
}

}  // namespace ltlcg::plan
