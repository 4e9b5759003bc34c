// Label map by per-proposition windowed EDTs folded into per-cell label ids (see labels.h).
#include "core/map/labels.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/map/distance_transform.h"

namespace ltlcg::map {
namespace {

constexpr std::uint32_t kUnmapped = std::numeric_limits<std::uint32_t>::max();

struct Box {
  std::int32_t col0 = std::numeric_limits<std::int32_t>::max(), row0 = col0;
  std::int32_t col1 = -1, row1 = -1;  // inclusive
  bool empty() const { return col1 < col0; }
  void Add(Cell c) {
    col0 = std::min(col0, c.col);
    row0 = std::min(row0, c.row);
    col1 = std::max(col1, c.col);
    row1 = std::max(row1, c.row);
  }
};

// Folds one proposition into the label map: every cell within the radius of a seed gets
// label_sets[old] + {p}. Seeds are given by a predicate over grid cells inside `box`.
class LabelFolder {
 public:
  LabelFolder(const SemanticGrid& grid, LabelMap& labels) : grid_(grid), labels_(labels) {}

  template <typename IsSeed>
  void Fold(std::uint32_t p, Box box, double radius_m, IsSeed is_seed) {
    if (box.empty()) return;
    const double thr = RadiusThresholdCells2(radius_m, grid_.resolution());
    // Dilate by the largest whole number of cells within the radius, clipped to the map.
    const double reach = std::floor(std::sqrt(thr));
    const std::int64_t m =
        static_cast<std::int64_t>(std::min(reach, static_cast<double>(grid_.width()) +
                                                      grid_.height()));
    const std::int32_t c0 = static_cast<std::int32_t>(std::max<std::int64_t>(0, box.col0 - m));
    const std::int32_t r0 = static_cast<std::int32_t>(std::max<std::int64_t>(0, box.row0 - m));
    const std::int32_t c1 = static_cast<std::int32_t>(
        std::min<std::int64_t>(grid_.width() - 1, box.col1 + m));
    const std::int32_t r1 = static_cast<std::int32_t>(
        std::min<std::int64_t>(grid_.height() - 1, box.row1 + m));
    const std::int32_t bw = c1 - c0 + 1, bh = r1 - r0 + 1;
    const std::size_t area = static_cast<std::size_t>(bw) * bh;

    remap_.assign(labels_.label_sets.size(), kUnmapped);
    seeds_.assign(area, 0);
    for (std::int32_t r = r0; r <= r1; ++r) {
      for (std::int32_t c = c0; c <= c1; ++c) {
        seeds_[static_cast<std::size_t>(r - r0) * bw + (c - c0)] = is_seed(Cell{c, r}) ? 1 : 0;
      }
    }
    if (m == 0) {
      // Radius below one cell: only the seeds themselves are near; no transform needed.
      for (std::size_t i = 0; i < area; ++i) {
        if (seeds_[i]) Add(p, c0, r0, bw, i);
      }
      return;
    }
    dist_.resize(area);
    SquaredDistanceTransform(bw, bh, seeds_, dist_);
    for (std::size_t i = 0; i < area; ++i) {
      if (dist_[i] != kEdtInfinity && static_cast<double>(dist_[i]) <= thr) Add(p, c0, r0, bw, i);
    }
  }

 private:
  void Add(std::uint32_t p, std::int32_t c0, std::int32_t r0, std::int32_t bw, std::size_t i) {
    const Cell cell{c0 + static_cast<std::int32_t>(i % bw), r0 + static_cast<std::int32_t>(i / bw)};
    std::uint32_t& label = labels_.cell_label[static_cast<std::size_t>(grid_.Index(cell))];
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
  std::vector<std::uint32_t> remap_;
  std::vector<std::uint8_t> seeds_;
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

  // One pass over the map for the bounding box of every class (indexed like classes()).
  const auto& classes = grid.classes();
  std::vector<Box> class_box(classes.size());
  for (std::int32_t r = 0; r < grid.height(); ++r) {
    for (std::int32_t c = 0; c < grid.width(); ++c) {
      const SemanticClass& cls = grid.ClassById(grid.ClassIdAt({c, r}));
      class_box[static_cast<std::size_t>(&cls - classes.data())].Add({c, r});
    }
  }

  LabelFolder folder(grid, labels);
  std::uint32_t p = 0;
  for (std::size_t k = 0; k < classes.size(); ++k) {
    const SemanticClass& cls = classes[k];
    if (cls.reserved != Reserved::kNone) continue;
    const std::int32_t id = cls.id;
    folder.Fold(p++, class_box[k], cls.radius,
                [&](Cell c) { return grid.ClassIdAt(c) == id; });
  }
  std::vector<std::uint8_t> mark;
  for (const ObjectInstance& o : grid.objects()) {
    Box box;
    for (Cell c : o.cells) box.Add(c);
    if (!box.empty()) {
      // The object's cells as a mask over its own bounding box only.
      const std::int32_t bw = box.col1 - box.col0 + 1;
      mark.assign(static_cast<std::size_t>(bw) * (box.row1 - box.row0 + 1), 0);
      for (Cell c : o.cells) {
        mark[static_cast<std::size_t>(c.row - box.row0) * bw + (c.col - box.col0)] = 1;
      }
      folder.Fold(p, box, o.radius, [&](Cell c) {
        return c.col >= box.col0 && c.col <= box.col1 && c.row >= box.row0 &&
               c.row <= box.row1 &&
               mark[static_cast<std::size_t>(c.row - box.row0) * bw + (c.col - box.col0)];
      });
    }
    ++p;
  }
  Compact(labels);
  return labels;
}

}  // namespace ltlcg::map
