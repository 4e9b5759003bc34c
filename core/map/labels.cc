// Label map by boundary-run disc stamping or windowed EDTs into per-cell proposition bit masks,
// interned in one pass (see labels.h).
#include "core/map/labels.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "absl/status/status.h"
#include "core/map/distance_transform.h"

namespace ltlcg::map {
namespace {

using Mask = std::uint64_t;
constexpr std::size_t kMaskBits = 64;

// Rough per-cell instruction costs of the two plans, for choosing between them: an EDT window
// cell costs a seed test, a column pass and a lower-envelope step; a stamped cell is one OR.
constexpr double kEdtCellCost = 16;
constexpr double kStampCellCost = 1;
constexpr double kStampSpanCost = 8;

struct Rect {
  std::int32_t c0, r0, c1, r1;  // inclusive
  std::int64_t area() const { return std::int64_t{c1 - c0 + 1} * (r1 - r0 + 1); }
};

// The seeds of one proposition that matter away from the seeds themselves: every non-seed cell's
// nearest seed y has, towards it, a 4-neighbour that is no seed (else that neighbour would be
// nearer), so only seeds with an in-map non-seed 4-neighbour ("boundary seeds") are stamped;
// the seeds themselves get their own bit separately (r >= 0).
//
// Sets the bit of one proposition on every cell within the threshold of a boundary seed, by the
// cheaper of two exact plans:
//  - stamping: per run of consecutive boundary seeds in a row, for every row offset dy the union
//    of their discs is one column span (all discs share the half-widths hw[|dy|], and adjacent
//    centres' spans touch), so a run costs (2m+1) spans;
//  - windowed EDT: the boundary seeds' bounding box dilated by the reach m, or, for sparse
//    seeds, only the tiles of side T >= 2m within m of a seed, each transformed over itself
//    dilated by m (every seed within m of a tile cell lies in that window).
class PropositionStamper {
 public:
  PropositionStamper(const SemanticGrid& grid, Mask* masks)
      : grid_(grid), w_(grid.width()), h_(grid.height()), masks_(masks) {}

  // boundary: sorted, distinct boundary seed indices; is_seed(index) for the EDT windows.
  template <typename IsSeed>
  void Stamp(Mask bit, const std::vector<std::int64_t>& boundary, double thr, std::int64_t m,
             IsSeed is_seed) {
    if (boundary.empty() || m == 0) return;
    // Stamping cost: (2m+1) spans per run, each of run length + 2 hw cells.
    double stamp_cost = 0;
    Rect box{grid_.width(), grid_.height(), -1, -1};
    for (std::size_t k = 0; k < boundary.size();) {
      std::size_t e = RunEnd(boundary, k);
      stamp_cost += static_cast<double>(2 * m + 1) *
                    (kStampSpanCost + kStampCellCost * static_cast<double>(e - k + 2 * m));
      const Cell a = grid_.CellOf(boundary[k]), b = grid_.CellOf(boundary[e - 1]);
      box = {std::min(box.c0, a.col), std::min(box.r0, a.row), std::max(box.c1, b.col),
             std::max(box.r1, a.row)};
      k = e;
    }
    const Rect whole = Dilate(box, m);
    const std::int64_t t = std::max<std::int64_t>(64, 2 * m);
    // Tiles cover at least one window of side t + 2m: when stamping beats that and the whole
    // box, there is no need to find the tiles.
    const double one_tile = static_cast<double>(t + 2 * m) * static_cast<double>(t + 2 * m);
    if (stamp_cost <= kEdtCellCost * std::min(static_cast<double>(whole.area()), one_tile)) {
      StampRuns(bit, boundary, thr, m);
      return;
    }
    const double tiled_area = TiledArea(boundary, m, t);
    const double edt_cost = kEdtCellCost * std::min(static_cast<double>(whole.area()), tiled_area);
    if (stamp_cost <= edt_cost) {
      StampRuns(bit, boundary, thr, m);
    } else if (static_cast<double>(whole.area()) <= tiled_area) {
      Window(bit, whole, whole, thr, is_seed);
    } else {
      const std::int64_t tiles_x = (w_ + t - 1) / t;
      for (std::int64_t id : tiles_) {
        const auto tc0 = static_cast<std::int32_t>((id % tiles_x) * t);
        const auto tr0 = static_cast<std::int32_t>((id / tiles_x) * t);
        const Rect tile{tc0, tr0,
                        static_cast<std::int32_t>(std::min<std::int64_t>(w_ - 1, tc0 + t - 1)),
                        static_cast<std::int32_t>(std::min<std::int64_t>(h_ - 1, tr0 + t - 1))};
        Window(bit, tile, Dilate(tile, m), thr, is_seed);
      }
    }
  }

 private:
  // End (exclusive) of the run of consecutive indices in one row starting at boundary[k].
  std::size_t RunEnd(const std::vector<std::int64_t>& boundary, std::size_t k) const {
    std::size_t e = k + 1;
    while (e < boundary.size() && boundary[e] == boundary[e - 1] + 1 && boundary[e] % w_ != 0) ++e;
    return e;
  }

  // Fills tiles_ with the tiles (side t) within m of a seed; returns their summed window area.
  double TiledArea(const std::vector<std::int64_t>& seeds, std::int64_t m, std::int64_t t) {
    const std::int64_t tiles_x = (w_ + t - 1) / t;
    tiles_.clear();
    for (std::int64_t i : seeds) {
      const Cell c = grid_.CellOf(i);
      const std::int64_t tx0 = std::max<std::int64_t>(0, c.col - m) / t;
      const std::int64_t tx1 = std::min<std::int64_t>(w_ - 1, c.col + m) / t;
      const std::int64_t ty0 = std::max<std::int64_t>(0, c.row - m) / t;
      const std::int64_t ty1 = std::min<std::int64_t>(h_ - 1, c.row + m) / t;
      for (std::int64_t ty = ty0; ty <= ty1; ++ty) {
        for (std::int64_t tx = tx0; tx <= tx1; ++tx) tiles_.push_back(ty * tiles_x + tx);
      }
    }
    std::sort(tiles_.begin(), tiles_.end());
    tiles_.erase(std::unique(tiles_.begin(), tiles_.end()), tiles_.end());
    const double side = static_cast<double>(t + 2 * m);
    return static_cast<double>(tiles_.size()) * side * side;
  }

  void StampRuns(Mask bit, const std::vector<std::int64_t>& boundary, double thr, std::int64_t m) {
    // hw[dy] = the largest dx with dx^2 + dy^2 within the threshold (same test as the EDT).
    hw_.assign(static_cast<std::size_t>(m) + 1, 0);
    std::int64_t dx = m;
    for (std::int64_t dy = 0; dy <= m; ++dy) {
      while (dx > 0 && static_cast<double>(dx * dx + dy * dy) > thr) --dx;
      hw_[static_cast<std::size_t>(dy)] = dx;
    }
    for (std::size_t k = 0; k < boundary.size();) {
      const std::size_t e = RunEnd(boundary, k);
      const Cell a = grid_.CellOf(boundary[k]);
      const std::int64_t last_col = a.col + static_cast<std::int64_t>(e - k) - 1;
      const std::int64_t r0 = std::max<std::int64_t>(0, a.row - m);
      const std::int64_t r1 = std::min<std::int64_t>(h_ - 1, a.row + m);
      for (std::int64_t r = r0; r <= r1; ++r) {
        const std::int64_t half = hw_[static_cast<std::size_t>(std::abs(r - a.row))];
        const std::int64_t c0 = std::max<std::int64_t>(0, a.col - half);
        const std::int64_t c1 = std::min<std::int64_t>(w_ - 1, last_col + half);
        Mask* row = masks_ + r * w_;
        for (std::int64_t c = c0; c <= c1; ++c) row[c] |= bit;
      }
      k = e;
    }
  }

  Rect Dilate(Rect r, std::int64_t m) const {
    return {static_cast<std::int32_t>(std::max<std::int64_t>(0, r.c0 - m)),
            static_cast<std::int32_t>(std::max<std::int64_t>(0, r.r0 - m)),
            static_cast<std::int32_t>(std::min<std::int64_t>(w_ - 1, r.c1 + m)),
            static_cast<std::int32_t>(std::min<std::int64_t>(h_ - 1, r.r1 + m))};
  }

  // EDT over `window`; cells of `assign` (inside window) within the threshold get the bit.
  template <typename IsSeed>
  void Window(Mask bit, Rect assign, Rect window, double thr, IsSeed is_seed) {
    const std::int32_t bw = window.c1 - window.c0 + 1, bh = window.r1 - window.r0 + 1;
    const std::size_t area = static_cast<std::size_t>(window.area());
    seed_.resize(area);
    for (std::int32_t r = window.r0; r <= window.r1; ++r) {
      std::uint8_t* row = seed_.data() + static_cast<std::size_t>(r - window.r0) * bw;
      const std::int64_t base = std::int64_t{r} * w_;
      for (std::int32_t c = window.c0; c <= window.c1; ++c) {
        row[c - window.c0] = is_seed(base + c) ? 1 : 0;
      }
    }
    dist_.resize(area);
    SquaredDistanceTransform(bw, bh, seed_, dist_);
    for (std::int32_t r = assign.r0; r <= assign.r1; ++r) {
      const std::int64_t* row = dist_.data() + static_cast<std::size_t>(r - window.r0) * bw;
      Mask* out = masks_ + std::int64_t{r} * w_;
      for (std::int32_t c = assign.c0; c <= assign.c1; ++c) {
        const std::int64_t d = row[c - window.c0];
        if (d != kEdtInfinity && static_cast<double>(d) <= thr) out[c] |= bit;
      }
    }
  }

  const SemanticGrid& grid_;
  const std::int64_t w_, h_;
  Mask* const masks_;
  std::vector<std::int64_t> tiles_, hw_;
  std::vector<std::uint8_t> seed_;
  std::vector<std::int64_t> dist_;
};

// Labels of one 64-proposition word: interns (previous label, mask) pairs in index order, so
// label ids follow the first cell holding each set; the left and upper neighbours usually share
// the pair and skip the hash lookup. Without kRefine (the first word) every previous label is 0.
template <bool kRefine>
void InternWord(std::size_t p0, const Mask* masks, std::int64_t w, LabelMap& labels,
                std::vector<std::uint32_t>& next_label) {
  const std::size_t n = labels.cell_label.size();
  const std::uint32_t* prev = labels.cell_label.data();
  std::uint32_t* out = kRefine ? next_label.data() : labels.cell_label.data();
  std::vector<std::vector<std::uint32_t>> sets;
  sets.emplace_back();  // (0, 0) = {} stays label 0
  absl::flat_hash_map<std::pair<std::uint32_t, Mask>, std::uint32_t> intern;
  intern[{0, 0}] = 0;
  const std::size_t up = static_cast<std::size_t>(w);
  auto same = [&](std::size_t i, std::size_t j) {
    return masks[i] == masks[j] && (!kRefine || prev[i] == prev[j]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && same(i, i - 1)) {
      out[i] = out[i - 1];
      continue;
    }
    if (i >= up && same(i, i - up)) {
      out[i] = out[i - up];
      continue;
    }
    const std::uint32_t old = kRefine ? prev[i] : 0;
    auto [it, fresh] = intern.try_emplace({old, masks[i]}, static_cast<std::uint32_t>(sets.size()));
    if (fresh) {
      std::vector<std::uint32_t> set = labels.label_sets[old];
      for (Mask rest = masks[i]; rest != 0; rest &= rest - 1) {
        set.push_back(static_cast<std::uint32_t>(p0) +
                      static_cast<std::uint32_t>(std::countr_zero(rest)));
      }
      sets.push_back(std::move(set));
    }
    out[i] = it->second;
  }
  if (kRefine) labels.cell_label.swap(next_label);
  labels.label_sets = std::move(sets);
}

}  // namespace

double RadiusThresholdCells2(double radius_m, double resolution) {
  const double r = radius_m / resolution;
  return r * r * (1 + 1e-9);
}

absl::StatusOr<LabelMap> ComputeLabels(const SemanticGrid& grid) {
  LabelMap labels;
  labels.propositions = grid.Propositions();
  labels.label_sets.emplace_back();  // label 0 = {}
  const std::size_t n = static_cast<std::size_t>(grid.num_cells());
  labels.cell_label.assign(n, 0);
  const std::size_t num_props = labels.propositions.size();
  if (num_props == 0 || n == 0) return labels;

  const std::int64_t w = grid.width(), h = grid.height();
  const std::vector<std::int32_t>& cells = grid.cells();
  // Per proposition: threshold and reach m (whole cells, capped by the map size).
  std::vector<double> thr(num_props);
  std::vector<std::int64_t> reach(num_props);
  auto set_radius = [&](std::size_t p, double radius) {
    thr[p] = RadiusThresholdCells2(radius, grid.resolution());
    reach[p] = static_cast<std::int64_t>(
        std::min(std::floor(std::sqrt(thr[p])), static_cast<double>(w + h)));
  };
  // Dense class id -> proposition index (-1: reserved class, no proposition).
  std::int32_t min_id = std::numeric_limits<std::int32_t>::max();
  std::int32_t max_id = std::numeric_limits<std::int32_t>::min();
  for (const SemanticClass& c : grid.classes()) {
    min_id = std::min(min_id, c.id);
    max_id = std::max(max_id, c.id);
  }
  const std::size_t slots = static_cast<std::size_t>(max_id - min_id) + 1;
  std::vector<std::int32_t> prop_of(slots, -1);
  std::vector<std::int32_t> class_id_of;  // proposition index -> class id, for class props
  for (const SemanticClass& c : grid.classes()) {
    if (c.reserved != Reserved::kNone) continue;
    const std::size_t p = class_id_of.size();
    prop_of[static_cast<std::size_t>(c.id - min_id)] = static_cast<std::int32_t>(p);
    class_id_of.push_back(c.id);
    set_radius(p, c.radius);
  }
  const std::size_t num_class_props = class_id_of.size();
  for (std::size_t o = 0; o < grid.objects().size(); ++o) {
    set_radius(num_class_props + o, grid.objects()[o].radius);
  }

  // Every cell's mask is written by the class pass of each word before anything is ORed in.
  std::unique_ptr<Mask[]> masks(new Mask[n]);
  std::vector<Mask> own_bit(slots);          // class slot -> own bit in the current word
  std::vector<std::uint8_t> collect(slots);  // class slot -> gather its boundary seeds
  std::vector<std::vector<std::int64_t>> boundary(kMaskBits);  // by bit, in index order
  std::vector<std::uint8_t> member;  // object cells, while that object is stamped
  std::vector<std::int64_t> object_cells;
  std::vector<std::uint32_t> next_label(num_props > kMaskBits ? n : 0);
  PropositionStamper stamper(grid, masks.get());

  // Propositions are processed 64 at a time (one word); each word's masks refine the labels of
  // the previous words, so label sets stay sorted and distinct.
  for (std::size_t p0 = 0; p0 < num_props; p0 += kMaskBits) {
    const std::size_t p1 = std::min(num_props, p0 + kMaskBits);
    std::fill(own_bit.begin(), own_bit.end(), Mask{0});
    std::fill(collect.begin(), collect.end(), std::uint8_t{0});
    for (std::size_t p = p0; p < std::min(p1, num_class_props); ++p) {
      const std::size_t slot = static_cast<std::size_t>(class_id_of[p] - min_id);
      own_bit[slot] = Mask{1} << (p - p0);
      collect[slot] = reach[p] > 0;
      boundary[p - p0].clear();
    }
    // Class pass by runs of equal class in a row: the run gets its class's own bit, and its
    // boundary seeds (ends, and cells whose upper or lower neighbour differs) are gathered.
    for (std::int64_t r = 0; r < h; ++r) {
      const std::int32_t* row = cells.data() + r * w;
      Mask* out = masks.get() + r * w;
      for (std::int64_t c = 0; c < w;) {
        const std::int32_t id = row[c];
        std::int64_t e = c + 1;
        while (e < w && row[e] == id) ++e;
        const std::size_t slot = static_cast<std::size_t>(id - min_id);
        const Mask bit = own_bit[slot];
        std::fill(out + c, out + e, bit);
        if (collect[slot]) {
          std::vector<std::int64_t>& b = boundary[static_cast<std::size_t>(std::countr_zero(bit))];
          for (std::int64_t x = c; x < e; ++x) {
            if ((x == c && c > 0) || (x + 1 == e && e < w) || (r > 0 && row[x - w] != id) ||
                (r + 1 < h && row[x + w] != id)) {
              b.push_back(r * w + x);
            }
          }
        }
        c = e;
      }
    }
    for (std::size_t p = p0; p < std::min(p1, num_class_props); ++p) {
      const std::int32_t id = class_id_of[p];
      stamper.Stamp(Mask{1} << (p - p0), boundary[p - p0], thr[p], reach[p],
                    [&](std::int64_t i) { return cells[static_cast<std::size_t>(i)] == id; });
    }
    for (std::size_t p = std::max(p0, num_class_props); p < p1; ++p) {
      const Mask bit = Mask{1} << (p - p0);
      const ObjectInstance& o = grid.objects()[p - num_class_props];
      if (o.cells.empty()) continue;
      if (member.empty()) member.assign(n, 0);
      object_cells.clear();
      for (Cell c : o.cells) object_cells.push_back(grid.Index(c));
      std::sort(object_cells.begin(), object_cells.end());
      object_cells.erase(std::unique(object_cells.begin(), object_cells.end()), object_cells.end());
      for (std::int64_t i : object_cells) {
        member[static_cast<std::size_t>(i)] = 1;
        masks[static_cast<std::size_t>(i)] |= bit;
      }
      std::vector<std::int64_t>& b = boundary[p - p0];
      b.clear();
      if (reach[p] > 0) {
        auto out = [&](std::int64_t j) { return member[static_cast<std::size_t>(j)] == 0; };
        for (std::int64_t i : object_cells) {
          const std::int64_t c = i % w, r = i / w;
          if ((c > 0 && out(i - 1)) || (c + 1 < w && out(i + 1)) || (r > 0 && out(i - w)) ||
              (r + 1 < h && out(i + w))) {
            b.push_back(i);
          }
        }
      }
      stamper.Stamp(bit, b, thr[p], reach[p],
                    [&](std::int64_t i) { return member[static_cast<std::size_t>(i)] != 0; });
      for (std::int64_t i : object_cells) member[static_cast<std::size_t>(i)] = 0;
    }
    if (p0 == 0) {
      InternWord<false>(p0, masks.get(), w, labels, next_label);
    } else {
      InternWord<true>(p0, masks.get(), w, labels, next_label);
    }
  }
  return labels;
}

}  // namespace ltlcg::map
