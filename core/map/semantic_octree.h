// A semantic octree fused from labelled point clouds (the SSMI-style mapping of paper IV-A):
// occupancy in an octomap::OcTree (free space carved by ray casting from the sensor origin
// with OcTree::insertPointCloud), and per voxel key the vote counts of the classes its points
// carried; a voxel's class is the class with most votes (ties: the smaller id). The null class
// (the table's "null", or any reserved id) votes for "occupied, class unknown".
//
// Every scan is validated before it changes anything (finite coordinates inside the tree's
// addressable cube, known class ids, size limit, ray-casting budget), so a bad scan is
// rejected whole.
// Cost per scan: OctoMap's ray casting, O(points x range / resolution), plus O(points) votes.
// RayCastVoxels bounds the first term before any of it is spent; max_ray_voxels_per_scan caps
// it, so a hostile scan (millions of points kilometres away at centimetre voxels) is refused
// instead of taking hours.
// Not thread-safe; callers serialise access (a session owns one).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "core/map/class_table.h"
#include "core/map/projection.h"
#include "core/map/semantic_grid.h"

namespace octomap {
class OcTree;
}  // namespace octomap

namespace ltlcg::map {

struct LabelledPoint {
  double x = 0, y = 0, z = 0;
  std::int32_t class_id = 0;
};

struct SemanticOctreeOptions {
  double resolution = 0.1;             // voxel edge (m)
  std::vector<SemanticClass> classes;  // class table (radii for the projected grid)
  double max_range = -1;               // metres; < 0: unlimited (OctoMap's convention)
  std::int64_t max_points_per_scan = 5'000'000;
  // Upper bound of the voxel steps one scan's ray casting may take (RayCastVoxels). OctoMap
  // walks some 20 to 50 million voxel steps per second, so the default is seconds of work; a
  // 64-beam lidar scan (130 k points, 50 m at 10 cm) needs about 7 x 10^7.
  std::int64_t max_ray_voxels_per_scan = 200'000'000;
};

// An upper bound of the voxels OctoMap's ray casting visits for `points` seen from `origin`
// with voxel edge `resolution` (rays cut at max_range > 0): per ray one voxel per boundary
// crossed on each axis, plus the first. O(points); +inf-free (points are not validated here,
// a non-finite point counts as the most a ray can cost).
std::int64_t RayCastVoxels(const std::vector<LabelledPoint>& points,
                           const std::array<double, 3>& origin, double resolution,
                           double max_range);

class SemanticOctree {
 public:
  static absl::StatusOr<SemanticOctree> Create(const SemanticOctreeOptions& options);
  SemanticOctree(SemanticOctree&&) noexcept;
  SemanticOctree& operator=(SemanticOctree&&) noexcept;
  ~SemanticOctree();
  // A deep copy (occupancy tree and votes): fuse into the copy, publish it when every scan was
  // accepted, so a failed stream leaves the original untouched. O(voxels).
  SemanticOctree Clone() const;

  // Fuses one scan taken from `origin`.
  absl::Status InsertScan(const std::vector<LabelledPoint>& points,
                          const std::array<double, 3>& origin);

  // Observation state of the voxel containing (x, y, z).
  enum class VoxelState { kUnknown, kFree, kOccupied };
  VoxelState StateAt(double x, double y, double z) const;
  // The voted class of an occupied voxel (nullopt if not occupied or never hit by a point).
  std::optional<std::int32_t> ClassAt(double x, double y, double z) const;
  // Vote counts (class id -> hits) of the voxel containing the point.
  std::vector<std::pair<std::int32_t, std::uint32_t>> VotesAt(double x, double y, double z) const;

  const octomap::OcTree& octree() const { return *tree_; }
  const SemanticOctreeOptions& options() const { return options_; }

  VoxelSource Voxels() const;
  absl::StatusOr<SemanticGrid> Project(const ProjectionOptions& options,
                                       const MapLimits& limits = {}) const;

 private:
  SemanticOctree() = default;
  static std::uint64_t PackKey(std::uint16_t a, std::uint16_t b, std::uint16_t c) {
    return a | (std::uint64_t{b} << 16) | (std::uint64_t{c} << 32);
  }
  std::optional<std::int32_t> Winner(std::uint64_t key) const;

  SemanticOctreeOptions options_;
  ImportClasses classes_;
  std::unique_ptr<octomap::OcTree> tree_;
  // Key -> (class id, count) pairs; a voxel sees few distinct classes, so a vector suffices.
  absl::flat_hash_map<std::uint64_t, std::vector<std::pair<std::int32_t, std::uint32_t>>> votes_;
};

}  // namespace ltlcg::map
