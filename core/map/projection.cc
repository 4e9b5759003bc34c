// Paper IV-A projection rules 1-4; see projection.h.
#include "core/map/projection.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/map/class_table.h"

namespace ltlcg::map {
namespace {

// Tolerance for voxel faces that coincide with cell edges up to floating-point noise.
constexpr double kEdgeEps = 1e-9;

struct Column {
  bool observed = false;
  bool occupied = false;
  double top_z = -std::numeric_limits<double>::infinity();  // highest labelled voxel in band
  std::int32_t top_class = 0;
};

// Largest native sub-voxel centre of [z0, z0 + n * res) inside (z_ground, z_ceiling), if any.
std::optional<double> TopInBand(double z0, std::int64_t n, double res, double zg, double zc) {
  auto centre = [&](std::int64_t j) { return z0 + res * (static_cast<double>(j) + 0.5); };
  double jf = std::floor((zc - z0) / res - 0.5);
  if (!(jf >= 0)) jf = -1;  // also catches NaN
  std::int64_t j = static_cast<std::int64_t>(std::min(jf, static_cast<double>(n - 1)));
  // Correct the estimate by exact comparisons: the answer is the largest j with centre < zc.
  while (j >= 0 && !(centre(j) < zc)) --j;
  while (j + 1 <= n - 1 && centre(j + 1) < zc) ++j;
  if (j < 0 || !(centre(j) > zg)) return std::nullopt;
  return centre(j);
}

}  // namespace

absl::Status ValidateProjectionOptions(const ProjectionOptions& o) {
  if (std::isnan(o.z_ground) || std::isnan(o.z_ceiling) || !(o.z_ground < o.z_ceiling)) {
    return absl::InvalidArgumentError(absl::StrCat("projection: need z_ground < z_ceiling, got ",
                                                   o.z_ground, " and ", o.z_ceiling));
  }
  if (o.resolution && (!std::isfinite(*o.resolution) || *o.resolution <= 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("projection: resolution must be finite and positive, got ", *o.resolution));
  }
  return absl::OkStatus();
}

absl::StatusOr<SemanticGrid> ProjectToGrid(const VoxelSource& src, const ProjectionOptions& opt,
                                           const MapLimits& limits) {
  if (absl::Status s = ValidateProjectionOptions(opt); !s.ok()) return s;
  if (!std::isfinite(src.resolution) || src.resolution <= 0) {
    return absl::InvalidArgumentError("projection: source resolution must be finite and positive");
  }
  const double res = opt.resolution.value_or(src.resolution);
  if (!std::isfinite(src.min_x) || !std::isfinite(src.min_y) || !std::isfinite(src.max_x) ||
      !std::isfinite(src.max_y) || src.max_x < src.min_x || src.max_y < src.min_y) {
    return absl::InvalidArgumentError("projection: the 3D map has no finite bounding box");
  }
  const double wf = std::max(1.0, std::ceil((src.max_x - src.min_x) / res - kEdgeEps));
  const double hf = std::max(1.0, std::ceil((src.max_y - src.min_y) / res - kEdgeEps));
  if (wf * hf > static_cast<double>(limits.max_cells)) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "projection: ", wf, " x ", hf, " cells, over the limit of ", limits.max_cells));
  }
  const auto w = static_cast<std::int32_t>(wf), h = static_cast<std::int32_t>(hf);
  const double ox = src.min_x, oy = src.min_y;
  std::vector<Column> cols(static_cast<std::size_t>(w) * h);

  src.for_each_voxel([&](const Voxel& v) {
    if (!(v.size > 0) || !std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      return;
    }
    const std::int64_t n =
        std::max<std::int64_t>(1, std::llround(std::min(v.size / src.resolution, 1e9)));
    const double half = v.size / 2;
    const auto top = TopInBand(v.z - half, n, src.resolution, opt.z_ground, opt.z_ceiling);
    if (!top) return;
    const double c0 = std::floor((v.x - half - ox) / res + kEdgeEps);
    const double c1 = std::ceil((v.x + half - ox) / res - kEdgeEps) - 1;
    const double r0 = std::floor((v.y - half - oy) / res + kEdgeEps);
    const double r1 = std::ceil((v.y + half - oy) / res - kEdgeEps) - 1;
    const auto cl = static_cast<std::int32_t>(std::max(0.0, c0));
    const auto ch = static_cast<std::int32_t>(std::min<double>(w - 1, c1));
    const auto rl = static_cast<std::int32_t>(std::max(0.0, r0));
    const auto rh = static_cast<std::int32_t>(std::min<double>(h - 1, r1));
    for (std::int32_t r = rl; r <= rh; ++r) {
      for (std::int32_t c = cl; c <= ch; ++c) {
        Column& col = cols[static_cast<std::size_t>(r) * w + c];
        col.observed = true;
        if (!v.occupied) continue;
        col.occupied = true;
        if (v.labelled && (*top > col.top_z || (*top == col.top_z && v.class_id < col.top_class))) {
          col.top_z = *top;
          col.top_class = v.class_id;
        }
      }
    }
  });

  ImportClasses classes = MakeImportClasses(src.classes);
  std::vector<std::int32_t> cells(cols.size());
  for (std::size_t i = 0; i < cols.size(); ++i) {
    const Column& c = cols[i];
    if (!c.observed) {
      cells[i] = classes.unknown_id;  // rule 1
    } else if (!c.occupied) {
      cells[i] = classes.free_id;  // rule 2
    } else if (c.top_z == -std::numeric_limits<double>::infinity()) {
      cells[i] = classes.null_id;  // rule 3
    } else {
      cells[i] = c.top_class;  // rule 4
    }
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cols[i].top_z != -std::numeric_limits<double>::infinity() &&
        !classes.IsSemantic(cells[i])) {
      return absl::InvalidArgumentError(absl::StrCat("projection: voxel class id ", cells[i],
                                                     " is not a semantic class of the table"));
    }
  }
  auto grid = SemanticGrid::Create(w, h, res, ox, oy, std::move(classes.classes), std::move(cells),
                                   {}, limits);
  if (!grid.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("projection: ", grid.status().message()));
  }
  return grid;
}

}  // namespace ltlcg::map
