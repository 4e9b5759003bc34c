#include "core/plan/ltl_heuristic.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <functional>

namespace ltlcg::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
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

  // Event classes and their regions (8-connected components of safe event cells of one
  // class).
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
  // A state all of whose nodes are goals has h = 0 everywhere: stopping is accepted on every
  // class the search can enter it with (from any reachable state, or as the start). Its events
  // would only add useless regions, often the whole free space (once the F part of F(...) & G !e
  // is done, every class but e is a stop event), so it is skipped as a source. Seeds that lead
  // into it are 0: the classes entering it stop there, and g is 0 on those regions.
  std::vector<std::uint8_t> finished(lc.num_states, 0);
  for (StateId q = 0; q < lc.num_states; ++q) finished[q] = h.reachable_[q] && !lc.IsSink(q);
  for (StateId q = 0; q < lc.num_states; ++q) {
    if (!h.reachable_[q]) continue;
    for (std::int32_t k = 0; k < lc.num_classes; ++k) {
      if (!lc.Stop(lc.Next(q, k), k)) finished[lc.Next(q, k)] = 0;
    }
  }
  if (!lc.Stop(problem.start_state, problem.ClassAt(problem.start))) {
    finished[problem.start_state] = 0;
  }
  // h is 0 on every node of a finished state, and on every goal. (A finished state's nodes
  // that the search can create are all goals; 0 on the rest keeps h consistent there too.)
  h.zero_.assign(static_cast<std::size_t>(lc.num_states) * lc.num_classes, 0);
  for (StateId q = 0; q < lc.num_states; ++q) {
    if (finished[q]) h.reachable_[q] = 0;
    for (std::int32_t k = 0; k < lc.num_classes; ++k) {
      h.zero_[static_cast<std::size_t>(q) * lc.num_classes + k] = finished[q] || lc.Stop(q, k);
    }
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
  const std::int32_t w = graph.stride();
  const std::int32_t offsets[8] = {1, -1, w, -w, w + 1, w - 1, -w + 1, -w - 1};
  // Cells the robot can stand on and reach: safe, and in the start's component when known.
  const std::int32_t start_component =
      problem.component.empty() ? -1 : problem.component[problem.start];
  // The usable event cells in row-major order, the order regions are numbered and listed in.
  // They come from the event letters' cell lists (a formula about a few objects costs their
  // cells, not a pass over the map), through one bit per cell, which also marks the cells no
  // region holds yet.
  std::vector<std::uint64_t> unclaimed((graph.padded_size() + 63) / 64, 0);
  const CellLetters& letters = *problem.letters;
  for (std::size_t a = 0; a < letters.num_letters(); ++a) {
    if (!h.is_event_[lc.class_of_letter[a]]) continue;
    letters.ForEachSafeCell(graph, a, [&](PaddedIndex p) {
      if (start_component < 0 || problem.component[p] == start_component) {
        unclaimed[p >> 6] |= std::uint64_t{1} << (p & 63);
      }
    });
  }
  std::vector<PaddedIndex> event_cells;
  for (std::size_t i = 0; i < unclaimed.size(); ++i) {
    for (std::uint64_t bits = unclaimed[i]; bits != 0; bits &= bits - 1) {
      event_cells.push_back(static_cast<PaddedIndex>(i * 64 + std::countr_zero(bits)));
    }
  }
  auto is_unclaimed = [&](PaddedIndex p) { return (unclaimed[p >> 6] >> (p & 63) & 1) != 0; };
  auto claim = [&](PaddedIndex p) { unclaimed[p >> 6] &= ~(std::uint64_t{1} << (p & 63)); };
  h.class_region_.assign(lc.num_classes, -1);
  // Each split region's cells (the seeds of the per-state fields, region r's at
  // region_cells_[region_start_[r], region_start_[r + 1])) and bounding box come from its flood
  // fill; whole-class regions are listed by ListRegionCells.
  h.region_start_.assign(1, 0);
  std::vector<PaddedIndex> stack;
  bool whole_classes = false, stop_only_regions = false;
  for (std::size_t i = 0; i < event_cells.size() && !whole_classes; ++i) {
    if ((i & 0xffff) == 0) {
      if (absl::Status s = cancel.Check(); !s.ok()) return s;
    }
    const PaddedIndex p = event_cells[i];
    const std::int32_t k = problem.ClassAt(p);
    if (!progress[k]) {
      if (h.class_region_[k] < 0) {
        h.class_region_[k] = static_cast<std::int32_t>(h.region_class_.size());
        h.region_class_.push_back(k);
        h.region_start_.push_back(h.region_start_.back());  // listed by ListRegionCells
        h.boxes_.emplace_back();
      }
      stop_only_regions = true;
      continue;
    }
    if (!is_unclaimed(p)) continue;  // in a region flooded from an earlier cell
    if (static_cast<std::int32_t>(h.region_class_.size()) == kMaxRegions) {
      whole_classes = true;  // too fragmented: fall back to one region per class
      break;
    }
    h.region_class_.push_back(k);
    claim(p);
    CellBox box;
    stack.assign(1, p);
    while (!stack.empty()) {
      const PaddedIndex x = stack.back();
      stack.pop_back();
      h.region_cells_.push_back(x);
      box.Add(graph.Unpad(x));
      for (std::int32_t off : offsets) {
        const PaddedIndex n = x + off;
        if (is_unclaimed(n) && problem.ClassAt(n) == k) {
          claim(n);
          stack.push_back(n);
        }
      }
    }
    h.region_start_.push_back(static_cast<std::uint32_t>(h.region_cells_.size()));
    h.boxes_.push_back(box);
  }
  if (whole_classes) {
    h.class_region_.assign(lc.num_classes, -1);
    h.region_class_.clear();
    for (PaddedIndex p : event_cells) {
      const std::int32_t k = problem.ClassAt(p);
      if (h.class_region_[k] < 0) {
        h.class_region_[k] = static_cast<std::int32_t>(h.region_class_.size());
        h.region_class_.push_back(k);
      }
    }
    h.region_start_.assign(h.region_class_.size() + 1, 0);
    h.region_cells_.clear();
    h.boxes_.assign(h.region_class_.size(), CellBox{});
  }
  if (whole_classes || stop_only_regions) h.ListRegionCells(graph, event_cells);
  if (absl::Status s = cancel.Check(); !s.ok()) return s;
  h.potential_ = RegionPotentials(lc, h.reachable_, h.region_class_, h.boxes_);
  h.state_.assign(lc.num_states, kUnknown);
  h.busy_.assign(lc.num_states, 0);
  h.refines_seeds_.assign(lc.num_states, 0);
  h.latest_.assign(lc.num_states, 0);
  h.fields_.resize(lc.num_states);
  h.kinds_.resize(lc.num_states);
  h.seeds_.resize(lc.num_states);
  h.build_ms_ = MsSince(t0);
  return h;
}

void LtlHeuristic::ListRegionCells(const GridGraph& graph,
                                   const std::vector<PaddedIndex>& event_cells) {
  // Regions split by Build's flood fills keep their cells, sorted into row-major order like the
  // whole-class regions' (the order their seeds are queued in). Event cells are visited as runs
  // of one whole-class region along a row (two passes, so a hostile map of one-cell runs costs
  // no memory beyond the cells): a stop-only region can be most of the map, and per-cell
  // counter and box updates would be chains of dependent loads and stores.
  auto for_each_run = [&](auto&& visit) {
    for (std::size_t i = 0; i < event_cells.size();) {
      const PaddedIndex first = event_cells[i];
      const std::int32_t r = class_region_[problem_->ClassAt(first)];
      std::size_t j = i + 1;
      while (j < event_cells.size() && event_cells[j] == first + (j - i) &&
             class_region_[problem_->ClassAt(event_cells[j])] == r) {
        ++j;
      }
      if (r >= 0) visit(r, first, static_cast<std::int32_t>(j - i));
      i = j;
    }
  };
  const std::size_t num_regions = region_class_.size();
  std::vector<std::uint32_t> start(num_regions + 1, 0);
  for (std::size_t r = 0; r < num_regions; ++r) {
    if (class_region_[region_class_[r]] < 0) start[r + 1] = region_start_[r + 1] - region_start_[r];
  }
  for_each_run([&](std::int32_t r, PaddedIndex, std::int32_t n) {
    start[r + 1] += static_cast<std::uint32_t>(n);
  });
  for (std::size_t r = 0; r < num_regions; ++r) start[r + 1] += start[r];
  std::vector<PaddedIndex> cells(start[num_regions]);
  for (std::size_t r = 0; r < num_regions; ++r) {
    if (class_region_[region_class_[r]] >= 0) continue;
    PaddedIndex* out = cells.data() + start[r];
    std::copy(region_cells_.begin() + region_start_[r],
              region_cells_.begin() + region_start_[r + 1], out);
    std::sort(out, out + (start[r + 1] - start[r]));
  }
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for_each_run([&](std::int32_t r, PaddedIndex first, std::int32_t n) {
    PaddedIndex* out = cells.data() + fill[r];
    for (std::int32_t c = 0; c < n; ++c) *out++ = first + c;
    fill[r] += static_cast<std::uint32_t>(n);
    const map::Cell a = graph.Unpad(first);
    boxes_[r].Add(a);
    boxes_[r].Add({a.col + n - 1, a.row});
  });
  region_start_ = std::move(start);
  region_cells_ = std::move(cells);
}

std::int32_t LtlHeuristic::RegionOf(PaddedIndex p) const {
  const std::int32_t k = problem_->ClassAt(p);
  std::int32_t r = class_region_[k];
  if (r < 0) {
    for (std::size_t i = 0; i < region_class_.size() && r < 0; ++i) {
      if (region_class_[i] != k) continue;
      const auto first = region_cells_.begin() + region_start_[i];
      const auto last = region_cells_.begin() + region_start_[i + 1];
      if (std::find(first, last, p) != last) r = static_cast<std::int32_t>(i);
    }
  } else if (!std::binary_search(region_cells_.begin() + region_start_[r],
                                 region_cells_.begin() + region_start_[r + 1], p)) {
    r = -1;  // unsafe, or outside the start's component
  }
  return r;
}

double LtlHeuristic::Potential(PaddedIndex p, StateId q) const {
  const std::int32_t r = RegionOf(p);
  if (r < 0) return kInf;
  return potential_[static_cast<std::size_t>(r) * classes_->num_states + q];
}

void LtlHeuristic::StartState(StateId q) {
  const LetterClasses& lc = *classes_;
  state_[q] = kDead;
  if (lc.IsSink(q)) return;
  // Classes of q: into a sink (blocked), events (terminal, seeded with g after the change, 0
  // where the task ends), the rest keep the state (pass-through). The fields read cells by
  // letter (the problem's array), so they get the kinds per letter.
  std::vector<CostToGoField::Kind> kind(lc.num_classes, CostToGoField::Kind::kPass);
  for (std::int32_t k = 0; k < lc.num_classes; ++k) {
    if (lc.IsSink(lc.Next(q, k))) {
      kind[k] = CostToGoField::Kind::kBlocked;
    } else if (IsEvent(lc, q, k)) {
      kind[k] = CostToGoField::Kind::kTerminal;
      if (!Zero(lc.Next(q, k), k)) refines_seeds_[q] = 1;
    }
  }
  kinds_[q].resize(lc.class_of_letter.size());
  for (std::size_t a = 0; a < lc.class_of_letter.size(); ++a) {
    kinds_[q][a] = kind[lc.class_of_letter[a]];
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

CostToGoField::Refined LtlHeuristic::RefinedSeed(StateId q, PaddedIndex y, double need) {
  // The seed's g bounds the cost after the change from below; the next state's field at y is
  // a tighter such bound (exact once settled). It is resumed only until its bound at y passes
  // `need`, so a seed that merely looked cheap costs a few expansions of the next segment,
  // and one that stays cheap is asked again when it next comes up. A state whose fields are
  // running further up the stack (a cycle in the automaton) keeps g.
  const std::int32_t k = problem_->ClassAt(y);
  const StateId q2 = classes_->Next(q, k);
  if (Zero(q2, k) || busy_[q2]) return {-kInf, true};
  if (!Live(q2)) return {kInf, true};
  busy_[q2] = 1;
  CostToGoField& field = FieldAt(q2, y, /*forward=*/false);
  const double v = field.BoundAtLeast(y, need);
  const bool final = field.Settled(y);
  busy_[q2] = 0;
  return {v, final};
}

double LtlHeuristic::FieldValue(PaddedIndex p, StateId q, std::int32_t k) {
  if (!Live(q)) return kInf;
  // Marks q's fields as running: refining their seeds resumes other states' fields, which must
  // not come back into these.
  busy_[q] = 1;
  std::vector<std::unique_ptr<CostToGoField>>& fields = fields_[q];
  double v;
  std::size_t resumed;
  if (entered_by_change_[static_cast<std::size_t>(q) * classes_->num_classes + k]) {
    CostToGoField& field = FieldAt(q, p, /*forward=*/true);
    v = field.Exact(p);
    resumed = latest_[q];  // FieldAt made `field` the latest
  } else {
    // Only the search steered at the product search's latest entry into q is resumed.
    if (fields.empty()) StartField(q, p);
    resumed = latest_[q];
    v = fields[resumed]->LowerBound(p, kFieldBudget);
  }
  // The largest of all the searches' current bounds: each is a consistent, growing lower
  // bound, and so is their maximum. Their seeds may have been refined differently, so even
  // their exact values can differ; taking the maximum everywhere keeps h one function.
  for (std::size_t i = 0; i < fields.size() && std::isfinite(v); ++i) {
    if (i != resumed) v = std::max(v, fields[i]->CurrentBound(p));
  }
  busy_[q] = 0;
  return v;
}

CostToGoField& LtlHeuristic::StartField(StateId q, PaddedIndex target) {
  if (fields_[q].empty()) latest_[q] = 0;
  fields_[q].push_back(std::make_unique<CostToGoField>(
      *problem_->graph, problem_->connectivity, problem_->letters->of_cell, kinds_[q], seeds_[q],
      target, [this, q](PaddedIndex y, double need) { return RefinedSeed(q, y, need); }));
  ++fields_computed_;
  return *fields_[q].back();
}

CostToGoField& LtlHeuristic::FieldAt(StateId q, PaddedIndex p, bool forward) {
  // A search where p is settled; else the search steered nearest to p, or if that is far, a new
  // search steered at p (one steered elsewhere would flood the area between: entering another
  // chair than the first one the search met).
  std::vector<std::unique_ptr<CostToGoField>>& fields = fields_[q];
  const std::int32_t stride = problem_->graph->stride();
  const std::int32_t col = static_cast<std::int32_t>(p % stride);
  const std::int32_t row = static_cast<std::int32_t>(p / stride);
  std::size_t best = fields.size(), nearest = fields.size();
  double nearest_distance = kInf;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const double d = fields[i]->TargetDistanceAt(col, row);
    if (fields[i]->Settled(p, d)) {
      best = i;
      break;
    }
    if (d < nearest_distance) {
      nearest = i;
      nearest_distance = d;
    }
  }
  auto target = [&] { return forward ? p : RefinementTarget(q, p); };
  if (best == fields.size()) {
    best = nearest;
    if (best == fields.size()) {
      StartField(q, target());
      best = fields.size() - 1;
    } else if (nearest_distance > kNewFieldDistance && fields.size() < kMaxFieldsPerState) {
      // The new search starts as a copy of the nearest one, re-steered: what that search
      // settled is not flooded again.
      fields.push_back(fields[best]->SteeredAt(target()));
      ++fields_computed_;
      best = fields.size() - 1;
    }
  }
  // The product search's lower-bound questions in q resume the search it last asked about an
  // entry into q (seed refinement asks elsewhere and must not move it).
  if (forward) latest_[q] = best;
  return *fields[best];
}

PaddedIndex LtlHeuristic::RefinementTarget(StateId q, PaddedIndex p) const {
  // A search steered at p answers later questions about the region's other cells only after
  // raising its whole frontier by their distance from p: an ellipse around the segment from
  // q's seeds to p for every such question. Steered at the region's centre, no cell of the
  // region is more than half its extent away. A search that refines its own seeds stays at
  // p: steered elsewhere, it takes its seeds in another order and asks the next state about
  // other regions (with every refinement search at a centre, gen100/P64/seq8's last state
  // went from 632 to 3,568 reverse expansions). Whole-class regions keep p too: their box can
  // span the map.
  if (refines_seeds_[q] || class_region_[problem_->ClassAt(p)] >= 0) return p;
  const std::int32_t r = RegionOf(p);
  if (r < 0) return p;
  const CellBox& box = boxes_[r];
  return problem_->graph->Pad({(box.min_col + box.max_col) / 2, (box.min_row + box.max_row) / 2});
}

std::int64_t LtlHeuristic::field_expanded() const {
  std::int64_t n = 0;
  for (const auto& state_fields : fields_) {
    for (const auto& f : state_fields) n += f->expanded();
  }
  return n;
}

}  // namespace ltlcg::plan
