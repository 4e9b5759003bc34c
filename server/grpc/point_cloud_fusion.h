// StreamPointCloud's fusion step (no gRPC): the scans of one stream fused into the session's
// semantic octree (FusedPointCloud, session_store.h), so successive streams accumulate as a
// robot maps its surroundings.
//
// The scans go into a copy of the session's octree (a new octree for the first stream, after
// an upload of a whole map, or with options.reset), and the caller swaps the copy in only once
// the projected map is published: a stream with any bad scan changes nothing.
// Cost: O(voxels) for the copy plus the ray casting of the scans (semantic_octree.h).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "core/map/semantic_octree.h"
#include "core/util/cancel.h"
#include "ltlcodegen/v1/planner.pb.h"

namespace ltlcg::server {

struct Scan {
  std::vector<map::LabelledPoint> points;
  std::array<double, 3> origin{};
};

// `current` is the session's octree (null if none). Options of a later stream must agree with
// the octree they fuse into: voxel_size 0 or equal, projection.classes empty or equal; else
// INVALID_ARGUMENT naming the mismatch and `reset`. RESOURCE_EXHAUSTED, before any work, when
// the scans' rays together may cross more than `max_ray_voxels` voxels (map::RayCastVoxels).
// Errors of a scan (InsertScan) pass through; CANCELLED / DEADLINE_EXCEEDED from `cancel`
// between scans.
absl::StatusOr<std::unique_ptr<map::SemanticOctree>> FuseScans(
    const map::SemanticOctree* current, const ::ltlcodegen::v1::PointCloudOptions& options,
    const std::vector<Scan>& scans, std::int64_t max_ray_voxels, const CancelToken& cancel);

}  // namespace ltlcg::server
