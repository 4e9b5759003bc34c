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
    const std::vector<Scan>& scans, const CancelToken& cancel) {
  const map::SemanticOctreeOptions wanted = OctreeOptionsFromProto(options);
  std::unique_ptr<map::SemanticOctree> octree;
  if (current != nullptr && !options.reset()) {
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
