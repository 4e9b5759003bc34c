// Label map by per-proposition windowed EDTs folded into per-cell label ids (see labels.h).
#include "core/map/labels.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/container/flat_hash_set.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/map/distance_transform.h"

namespace ltlcg::map {
namespace {

constexpr std::uint32_t kUnmapped = std::numeric_limits<std::uint32_t>::max();

struct Rect {
  std::int32_t c0, r0, c1, r1;  // inclusive
  std::int64_t area() const { return std::int64_t{c1 - c0 + 1} * (r1 - r0 + 1); }
};

// Folds one proposition into the label map: every cell within the radius of a seed gets
// label_sets[old] + {p}. Seeds are given as sorted, distinct cell indices plus the same set as a
// predicate (for building windowed masks).
//
// Windows: the seeds' bounding box dilated by the radius m (in whole cells) is the baseline.
// When the seeds are sparse, square tiles of side T >= 2m are used instead: a tile is active if
// it lies within m of a seed, and each active tile runs the EDT over itself dilated by m. Every
// cell within m of a seed lies in an active tile, and every seed within m of a cell lies in that
// tile's dilated window, so the result is exact; the cheaper of the two plans is used, so the
// cost never exceeds the dilated bounding box.
class LabelFolder {
 public:
  LabelFolder(const SemanticGrid& grid, LabelMap& labels) : grid_(grid), labels_(labels) {}

  template <typename IsSeed>
  void Fold(std::uint32_t p, const std::vector<std::int64_t>& seeds, double radius_m,
            IsSeed is_seed) {
    if (seeds.empty()) return;
    remap_.assign(labels_.label_sets.size(), kUnmapped);
    const double thr = RadiusThresholdCells2(radius_m, grid_.resolution());
    // The largest whole number of cells within the radius, capped by the map size.
    const std::int64_t w = grid_.width(), h = grid_.height();
    const std::int64_t m =
        static_cast<std::int64_t>(std::min(std::floor(std::sqrt(thr)), static_cast<double>(w + h)));
    if (m == 0) {
      // Radius below one cell: only the seeds themselves are near; no transform needed.
      for (std::int64_t i : seeds) Add(p, i);
      return;
    }
    Rect box{grid_.width(), grid_.height(), -1, -1};
    for (std::int64_t i : seeds) {
      const Cell c = grid_.CellOf(i);
      box = {std::min(box.c0, c.col), std::min(box.r0, c.row), std::max(box.c1, c.col),
             std::max(box.r1, c.row)};
    }
    const Rect whole = Dilate(box, m);
    const std::int64_t t = std::max<std::int64_t>(64, 2 * m);
    const std::int64_t tiles_x = (w + t - 1) / t;
    tiles_.clear();
    for (std::int64_t i : seeds) {
      const Cell c = grid_.CellOf(i);
      const std::int64_t tx0 = std::max<std::int64_t>(0, c.col - m) / t;
      const std::int64_t tx1 = std::min<std::int64_t>(w - 1, c.col + m) / t;
      const std::int64_t ty0 = std::max<std::int64_t>(0, c.row - m) / t;
      const std::int64_t ty1 = std::min<std::int64_t>(h - 1, c.row + m) / t;
      for (std::int64_t ty = ty0; ty <= ty1; ++ty) {
        for (std::int64_t tx = tx0; tx <= tx1; ++tx) tiles_.push_back(ty * tiles_x + tx);
      }
    }
    std::sort(tiles_.begin(), tiles_.end());
    tiles_.erase(std::unique(tiles_.begin(), tiles_.end()), tiles_.end());
    const std::int64_t tiled_cost =
        static_cast<std::int64_t>(tiles_.size()) * (t + 2 * m) * (t + 2 * m);
    if (tiled_cost >= whole.area()) {
      Window(p, whole, whole, thr, is_seed);
      return;
    }
    for (std::int64_t id : tiles_) {
      const auto tc0 = static_cast<std::int32_t>((id % tiles_x) * t);
      const auto tr0 = static_cast<std::int32_t>((id / tiles_x) * t);
      const Rect tile{tc0, tr0,
                      static_cast<std::int32_t>(std::min<std::int64_t>(w - 1, tc0 + t - 1)),
                      static_cast<std::int32_t>(std::min<std::int64_t>(h - 1, tr0 + t - 1))};
      Window(p, tile, Dilate(tile, m), thr, is_seed);
    }
  }

 private:
  Rect Dilate(Rect r, std::int64_t m) const {
    return {static_cast<std::int32_t>(std::max<std::int64_t>(0, r.c0 - m)),
            static_cast<std::int32_t>(std::max<std::int64_t>(0, r.r0 - m)),
            static_cast<std::int32_t>(std::min<std::int64_t>(grid_.width() - 1, r.c1 + m)),
            static_cast<std::int32_t>(std::min<std::int64_t>(grid_.height() - 1, r.r1 + m))};
  }

  // EDT over `window`; cells of `assign` (inside window) within the threshold get p.
  template <typename IsSeed>
  void Window(std::uint32_t p, Rect assign, Rect window, double thr, IsSeed is_seed) {
    const std::int32_t bw = window.c1 - window.c0 + 1, bh = window.r1 - window.r0 + 1;
    const std::size_t area = static_cast<std::size_t>(window.area());
    mask_.resize(area);
    for (std::int32_t r = window.r0; r <= window.r1; ++r) {
      std::uint8_t* row = mask_.data() + static_cast<std::size_t>(r - window.r0) * bw;
      for (std::int32_t c = window.c0; c <= window.c1; ++c) {
        row[c - window.c0] = is_seed(Cell{c, r}) ? 1 : 0;
      }
    }
    dist_.resize(area);
    SquaredDistanceTransform(bw, bh, mask_, dist_);
    for (std::int32_t r = assign.r0; r <= assign.r1; ++r) {
      const std::int64_t* row = dist_.data() + static_cast<std::size_t>(r - window.r0) * bw;
      for (std::int32_t c = assign.c0; c <= assign.c1; ++c) {
        const std::int64_t d = row[c - window.c0];
        if (d != kEdtInfinity && static_cast<double>(d) <= thr) Add(p, grid_.Index({c, r}));
      }
    }
  }

  void Add(std::uint32_t p, std::int64_t index) {
    std::uint32_t& label = labels_.cell_label[static_cast<std::size_t>(index)];
    std::uint32_t& to = remap_[label];
    if (to == kUnmapped) {
      // Propositions are folded in increasing index order, so appending keeps sets sorted, and
      // each new set is fresh: it is the only set holding p that extends label_sets[label].
      std::vector<std::uint32_t> set = labels_.label_sets[label];
      set.push_back(p);
      to = static_cast<std::uint32_t>(labels_.label_sets.size());
      labels_.label_sets.push_back(std::move(set));
    }
    label = to;
  }

  const SemanticGrid& grid_;
  LabelMap& labels_;
  std::vector<std::uint32_t> remap_;  // old label id -> new id, for the current proposition
  std::vector<std::int64_t> tiles_;
  std::vector<std::uint8_t> mask_;
  std::vector<std::int64_t> dist_;
};

// Drops the label sets no cell uses (a set is orphaned when every cell holding it gained the
// next proposition), keeping label 0 = {} and the creation order of the rest.
void Compact(LabelMap& labels) {
  std::vector<std::uint8_t> used(labels.label_sets.size(), 0);
  used[0] = 1;
  for (std::uint32_t l : labels.cell_label) used[l] = 1;
  std::vector<std::uint32_t> renumber(labels.label_sets.size(), kUnmapped);
  std::vector<std::vector<std::uint32_t>> kept;
  for (std::size_t i = 0; i < labels.label_sets.size(); ++i) {
    if (!used[i]) continue;
    renumber[i] = static_cast<std::uint32_t>(kept.size());
    kept.push_back(std::move(labels.label_sets[i]));
  }
  if (kept.size() == labels.label_sets.size()) {
    labels.label_sets = std::move(kept);
    return;
  }
  for (std::uint32_t& l : labels.cell_label) l = renumber[l];
  labels.label_sets = std::move(kept);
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
  labels.cell_label.assign(static_cast<std::size_t>(grid.num_cells()), 0);

  // One pass over the map collects the cells of every class (indexed like classes()).
  const auto& classes = grid.classes();
  std::vector<std::vector<std::int64_t>> class_cells(classes.size());
  for (std::int64_t i = 0; i < grid.num_cells(); ++i) {
    const SemanticClass& cls = grid.ClassById(grid.cells()[static_cast<std::size_t>(i)]);
    if (cls.reserved == Reserved::kNone) {
      class_cells[static_cast<std::size_t>(&cls - classes.data())].push_back(i);
    }
  }

  LabelFolder folder(grid, labels);
  std::uint32_t p = 0;
  for (std::size_t k = 0; k < classes.size(); ++k) {
    const SemanticClass& cls = classes[k];
    if (cls.reserved != Reserved::kNone) continue;
    const std::int32_t id = cls.id;
    folder.Fold(p++, class_cells[k], cls.radius, [&](Cell c) { return grid.ClassIdAt(c) == id; });
    std::vector<std::int64_t>().swap(class_cells[k]);
  }
  absl::flat_hash_set<std::int64_t> members;
  std::vector<std::int64_t> seeds;
  for (const ObjectInstance& o : grid.objects()) {
    seeds.clear();
    for (Cell c : o.cells) seeds.push_back(grid.Index(c));
    std::sort(seeds.begin(), seeds.end());
    seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
    members.clear();
    members.insert(seeds.begin(), seeds.end());
    folder.Fold(p++, seeds, o.radius, [&](Cell c) { return members.contains(grid.Index(c)); });
  }
  Compact(labels);
  return labels;
}

}  // namespace ltlcg::map
