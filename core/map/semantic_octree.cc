// Semantic octree fusion by ray casting and per-voxel class votes; see semantic_octree.h.
#include "core/map/semantic_octree.h"

#include <cmath>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "octomap/OcTree.h"

namespace ltlcg::map {
namespace {

// OctoMap's coordToKeyChecked converts coordinate / resolution to int before its range check:
// undefined behaviour for coordinates beyond INT_MAX voxels (found by fuzz_point_cloud). Points
// are checked against the tree's addressable cube, [-32768, 32768) voxels per axis, first.
bool Addressable(const octomap::OcTree& tree, double x, double y, double z) {
  const double half = tree.getResolution() * 32768.0;
  for (double v : {x, y, z}) {
    if (!(v >= -half && v < half)) return false;  // also false for NaN
  }
  return true;
}

// OctoMap's ray casting collects a ray's voxels in a KeyRay of sizeMax() (100000) keys
// without a bounds check, so a longer ray overflows the heap (found by fuzz_point_cloud: a
// point 3 km away at 5 cm voxels). A ray visits at most one voxel per boundary it crosses on each
// axis plus the first; insertPointCloud first cuts a ray at max_range (> 0), so this does too.
std::size_t KeyRayCapacity() {
  static const std::size_t capacity = octomap::KeyRay().sizeMax();  // maxSize is private
  return capacity;
}

// Voxels a ray from origin to end may visit (one per boundary crossed on each axis, plus the
// first), after insertPointCloud's cut at max_range (> 0).
double RayVoxels(const octomap::point3d& origin, const octomap::point3d& end, double max_range,
                 double resolution) {
  octomap::point3d d = end - origin;
  const double length = d.norm();
  if (max_range > 0 && length > max_range) d *= static_cast<float>(max_range / length);
  double keys = 1;
  for (int i = 0; i < 3; ++i) keys += std::fabs(d(i)) / resolution + 1;
  return keys;
}

bool RayFitsKeyRay(const octomap::point3d& origin, const octomap::point3d& end, double max_range,
                   double resolution) {
  return RayVoxels(origin, end, max_range, resolution) < static_cast<double>(KeyRayCapacity());
}

// OctoMap computes a ray's length in float: between points closer than ~1e-19 m (possible only
// next to 0, e.g. x = 1e-29 and x = -1e-29, which lie in different voxels) it underflows to 0, the
// ray's direction becomes NaN and its voxel walk never ends, overflowing the KeyRay (found by
// fuzz_point_cloud). Coordinates within 1e-9 m of 0, far below any voxel (>= 1e-4 m), are 0.
float Snap(double v) { return std::fabs(v) < 1e-9 ? 0.0f : static_cast<float>(v); }

}  // namespace

std::int64_t RayCastVoxels(const std::vector<LabelledPoint>& points,
                           const std::array<double, 3>& origin, double resolution,
                           double max_range) {
  const octomap::point3d o(Snap(origin[0]), Snap(origin[1]), Snap(origin[2]));
  // A ray never costs more than OctoMap's KeyRay holds (longer ones are refused anyway), which
  // also keeps a non-finite or huge coordinate from overflowing the sum.
  const double cap = static_cast<double>(KeyRayCapacity());
  double total = 0;
  for (const LabelledPoint& p : points) {
    const double v =
        RayVoxels(o, octomap::point3d(Snap(p.x), Snap(p.y), Snap(p.z)), max_range, resolution);
    total += v < cap ? v : cap;  // false for NaN, which counts as the cap
  }
  return static_cast<std::int64_t>(std::ceil(total));
}

SemanticOctree::SemanticOctree(SemanticOctree&&) noexcept = default;
SemanticOctree& SemanticOctree::operator=(SemanticOctree&&) noexcept = default;
SemanticOctree::~SemanticOctree() = default;

SemanticOctree SemanticOctree::Clone() const {
  SemanticOctree copy;
  copy.options_ = options_;
  copy.classes_ = classes_;
  copy.tree_ = std::make_unique<octomap::OcTree>(*tree_);
  copy.votes_ = votes_;
  return copy;
}

absl::StatusOr<SemanticOctree> SemanticOctree::Create(const SemanticOctreeOptions& options) {
  if (!std::isfinite(options.resolution) || options.resolution < 1e-4 || options.resolution > 1e3) {
    return absl::InvalidArgumentError(absl::StrCat(
        "semantic octree: resolution must be in [1e-4, 1e3] metres, got ", options.resolution));
  }
  if (std::isnan(options.max_range)) {
    return absl::InvalidArgumentError("semantic octree: max_range is NaN");
  }
  // OctoMap cuts a longer ray at max_range; a cut shorter than a voxel can end next to the
  // origin in another voxel with a length that underflows in float, and that ray's voxel walk
  // never ends (found by fuzz_proto_handlers: max_range 1e-33).
  if (options.max_range > 0 && options.max_range < options.resolution) {
    return absl::InvalidArgumentError(absl::StrCat("semantic octree: max_range ", options.max_range,
                                                   " m is shorter than a voxel (",
                                                   options.resolution, " m)"));
  }
  // Validate the class table the same way a grid would (unique ids and names, radii).
  ImportClasses classes = MakeImportClasses(options.classes);
  auto check = SemanticGrid::Create(1, 1, options.resolution, 0, 0, classes.classes,
                                    {classes.unknown_id}, {});
  if (!check.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("semantic octree: class table: ", check.status().message()));
  }
  SemanticOctree t;
  t.options_ = options;
  t.classes_ = std::move(classes);
  t.tree_ = std::make_unique<octomap::OcTree>(options.resolution);
  return t;
}

absl::Status SemanticOctree::InsertScan(const std::vector<LabelledPoint>& points,
                                        const std::array<double, 3>& origin) {
  if (static_cast<std::int64_t>(points.size()) > options_.max_points_per_scan) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "scan has ", points.size(), " points, over the limit of ", options_.max_points_per_scan));
  }
  // Cheap to compute, so it runs before the per-point validation and bounds what follows.
  const std::int64_t ray_voxels =
      RayCastVoxels(points, origin, tree_->getResolution(), options_.max_range);
  if (ray_voxels > options_.max_ray_voxels_per_scan) {
    return absl::ResourceExhaustedError(
        absl::StrCat("scan: its rays would cross up to ", ray_voxels, " voxels, over the limit of ",
                     options_.max_ray_voxels_per_scan,
                     "; use a larger voxel_size, a max_range, or fewer or nearer points"));
  }
  octomap::OcTreeKey key;
  const octomap::point3d o(Snap(origin[0]), Snap(origin[1]), Snap(origin[2]));
  if (!Addressable(*tree_, o.x(), o.y(), o.z()) || !tree_->coordToKeyChecked(o, key)) {
    return absl::InvalidArgumentError(absl::StrCat("scan: sensor origin (", origin[0], ", ",
                                                   origin[1], ", ", origin[2],
                                                   ") is not finite or outside the octree"));
  }
  absl::flat_hash_set<std::int32_t> known;
  for (const SemanticClass& c : classes_.classes) known.insert(c.id);
  octomap::Pointcloud cloud;
  cloud.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const LabelledPoint& p = points[i];
    const octomap::point3d q(Snap(p.x), Snap(p.y), Snap(p.z));
    if (!Addressable(*tree_, q.x(), q.y(), q.z()) || !tree_->coordToKeyChecked(q, key)) {
      return absl::InvalidArgumentError(absl::StrCat("scan: point ", i, " (", p.x, ", ", p.y, ", ",
                                                     p.z, ") is not finite or outside the octree"));
    }
    if (!RayFitsKeyRay(o, q, options_.max_range, tree_->getResolution())) {
      return absl::ResourceExhaustedError(absl::StrCat(
          "scan: the ray to point ", i, " (", p.x, ", ", p.y, ", ", p.z, ") crosses more than ",
          KeyRayCapacity(), " voxels; use a larger voxel_size or a max_range"));
    }
    if (!known.contains(p.class_id)) {
      return absl::InvalidArgumentError(
          absl::StrCat("scan: point ", i, " has unknown class id ", p.class_id));
    }
    cloud.push_back(q);
  }
  // All checks passed: from here on the scan is applied in full.
  tree_->insertPointCloud(cloud, o, options_.max_range, /*lazy_eval=*/false,
                          /*discretize=*/false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const octomap::point3d& q = cloud[i];
    // Beyond max_range OctoMap only carves free space; such points mark nothing occupied.
    if (options_.max_range > 0 && (q - o).norm() > options_.max_range) continue;
    key = tree_->coordToKey(q);
    auto& v = votes_[PackKey(key[0], key[1], key[2])];
    bool found = false;
    for (auto& [id, count] : v) {
      if (id == points[i].class_id) {
        ++count;
        found = true;
        break;
      }
    }
    if (!found) v.emplace_back(points[i].class_id, 1);
  }
  return absl::OkStatus();
}

std::optional<std::int32_t> SemanticOctree::Winner(std::uint64_t key) const {
  auto it = votes_.find(key);
  if (it == votes_.end()) return std::nullopt;
  std::optional<std::pair<std::int32_t, std::uint32_t>> best;
  for (const auto& [id, count] : it->second) {
    if (!best || count > best->second || (count == best->second && id < best->first)) {
      best = {id, count};
    }
  }
  return best->first;
}

SemanticOctree::VoxelState SemanticOctree::StateAt(double x, double y, double z) const {
  if (!Addressable(*tree_, x, y, z)) return VoxelState::kUnknown;
  const octomap::OcTreeNode* n = tree_->search(x, y, z);
  if (!n) return VoxelState::kUnknown;
  return tree_->isNodeOccupied(n) ? VoxelState::kOccupied : VoxelState::kFree;
}

std::optional<std::int32_t> SemanticOctree::ClassAt(double x, double y, double z) const {
  octomap::OcTreeKey key;
  if (!Addressable(*tree_, x, y, z) || !tree_->coordToKeyChecked(x, y, z, key)) return std::nullopt;
  const octomap::OcTreeNode* n = tree_->search(key);
  if (!n || !tree_->isNodeOccupied(n)) return std::nullopt;
  return Winner(PackKey(key[0], key[1], key[2]));
}

std::vector<std::pair<std::int32_t, std::uint32_t>> SemanticOctree::VotesAt(double x, double y,
                                                                            double z) const {
  octomap::OcTreeKey key;
  if (!Addressable(*tree_, x, y, z) || !tree_->coordToKeyChecked(x, y, z, key)) return {};
  auto it = votes_.find(PackKey(key[0], key[1], key[2]));
  if (it == votes_.end()) return {};
  return it->second;
}

VoxelSource SemanticOctree::Voxels() const {
  VoxelSource src;
  src.resolution = tree_->getResolution();
  double min_z = 0, max_z = 0;
  tree_->getMetricMin(src.min_x, src.min_y, min_z);
  tree_->getMetricMax(src.max_x, src.max_y, max_z);
  src.classes = options_.classes;
  src.for_each_voxel = [this](const std::function<void(const Voxel&)>& visit) {
    // Occupancy from the leaves (pruned leaves included) ...
    for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
      Voxel v;
      v.x = it.getX();
      v.y = it.getY();
      v.z = it.getZ();
      v.size = it.getSize();
      v.occupied = tree_->isNodeOccupied(*it);
      visit(v);
    }
    // ... and the classes from the votes, at full resolution, for voxels still occupied (later
    // rays may have carved a voxel free; its old votes then no longer count).
    for (const auto& [packed, counts] : votes_) {
      const std::optional<std::int32_t> id = Winner(packed);
      if (!id || !classes_.IsSemantic(*id)) continue;
      const octomap::OcTreeKey key(static_cast<std::uint16_t>(packed & 0xffff),
                                   static_cast<std::uint16_t>((packed >> 16) & 0xffff),
                                   static_cast<std::uint16_t>((packed >> 32) & 0xffff));
      const octomap::OcTreeNode* n = tree_->search(key);
      if (!n || !tree_->isNodeOccupied(n)) continue;
      const octomap::point3d c = tree_->keyToCoord(key);
      Voxel v;
      v.x = c.x();
      v.y = c.y();
      v.z = c.z();
      v.size = tree_->getResolution();
      v.occupied = true;
      v.labelled = true;
      v.class_id = *id;
      visit(v);
    }
  };
  return src;
}

absl::StatusOr<SemanticGrid> SemanticOctree::Project(const ProjectionOptions& options,
                                                     const MapLimits& limits) const {
  if (tree_->size() == 0) {
    return absl::FailedPreconditionError("semantic octree: no scan has been fused yet");
  }
  return ProjectToGrid(Voxels(), options, limits);
}

}  // namespace ltlcg::map
