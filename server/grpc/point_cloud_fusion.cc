#include "server/grpc/point_cloud_fusion.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "server/grpc/convert.h"

namespace ltlcg::server {
namespace {

bool SameClasses(const std::vector<map::SemanticClass>& a,
                 const std::vector<map::SemanticClass>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const map::SemanticClass& x, const map::SemanticClass& y) {
                      return x.id == y.id && x.name == y.name && x.traversable == y.traversable &&
                             x.radius == y.radius;
                    });
}

}  // namespace

absl::StatusOr<std::unique_ptr<map::SemanticOctree>> FuseScans(
    const map::SemanticOctree* current, const ::ltlcodegen::v1::PointCloudOptions& options,
    const std::vector<Scan>& scans, std::int64_t max_ray_voxels, const CancelToken& cancel) {
  map::SemanticOctreeOptions wanted = OctreeOptionsFromProto(options);
  wanted.max_ray_voxels_per_scan = max_ray_voxels;
  const bool keep = current != nullptr && !options.reset();
  {
    // The whole stream's ray-casting budget, checked before the copy and before any scan.
    const map::SemanticOctreeOptions& voxels = keep ? current->options() : wanted;
    std::int64_t total = 0;
    for (const Scan& scan : scans) {
      total += map::RayCastVoxels(scan.points, scan.origin, voxels.resolution, voxels.max_range);
      if (total > max_ray_voxels) {
        return absl::ResourceExhaustedError(absl::StrCat(
            "the scans' rays would cross more than ", max_ray_voxels,
            " voxels (--max_ray_voxels); use a larger voxel_size, a max_range, or fewer or "
            "nearer points"));
      }
    }
  }
  std::unique_ptr<map::SemanticOctree> octree;
  if (keep) {
    const map::SemanticOctreeOptions& have = current->options();
    if (options.voxel_size() > 0 && options.voxel_size() != have.resolution) {
      return absl::InvalidArgumentError(
          absl::StrCat("voxel_size ", options.voxel_size(), " differs from the session's octree (",
                       have.resolution, " m); set options.reset to start a new octree"));
    }
    if (!wanted.classes.empty() && !SameClasses(wanted.classes, have.classes)) {
      return absl::InvalidArgumentError(
          "projection.classes differ from the session's octree; send none to keep them, or set "
          "options.reset to start a new octree");
    }
    octree = std::make_unique<map::SemanticOctree>(current->Clone());
  } else {
    auto created = map::SemanticOctree::Create(wanted);
    if (!created.ok()) return created.status();
    octree = std::make_unique<map::SemanticOctree>(std::move(*created));
  }
  for (const Scan& scan : scans) {
    if (absl::Status s = cancel.Check(); !s.ok()) return s;
    if (absl::Status s = octree->InsertScan(scan.points, scan.origin); !s.ok()) return s;
  }
  return octree;
}

}  // namespace ltlcg::server
