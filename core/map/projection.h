// 3D -> 2D projection of a semantic occupancy map, exactly as paper IV-A rules 1-4, over the
// vertical band Z = { z : z_ground < z < z_ceiling } (a voxel is in the band iff its centre
// is; a pruned octree leaf is split into its native-resolution voxels for this test):
//   1) UNKNOWN if no voxel of the column in Z is observed;
//   2) FREE if the observed voxels of the column in Z are all free;
//   3) NULL if every occupied voxel of the column in Z is NULL (occupied, no semantic class);
//   4) otherwise the non-reserved class of the occupied voxel with the largest z (ties: the
//      smaller class id).
// A column is the set of voxels whose xy footprint overlaps the output cell (open overlap), so a
// coarser output resolution keeps every obstacle (union) and an equal one maps voxel to cell.
// Bounds: the source's metric bounding box; origin = its lower corner; width/height = the box
// size / resolution rounded up. Classes: ImportClasses (class_table.h) of the source's table.
//
// Complexity: O(sum over voxels of the cells they cover + cells).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/map/semantic_grid.h"

namespace ltlcg::map {

struct ProjectionOptions {
  // Defaults: a ground robot's band, above floor voxels (which straddle z = 0) and below a
  // typical door lintel.
  double z_ground = 0.1;
  double z_ceiling = 2.0;
  std::optional<double> resolution;  // output cell size; default the source's voxel size
};

// An observed voxel (axis-aligned cube) of a 3D semantic map.
struct Voxel {
  double x = 0, y = 0, z = 0;  // centre (m)
  double size = 0;             // edge (m); a multiple of the source resolution
  bool occupied = false;
  bool labelled = false;      // occupied with a semantic (non-reserved) class
  std::int32_t class_id = 0;  // meaningful iff labelled
};

struct VoxelSource {
  double resolution = 0;                              // native voxel edge (m)
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // metric bounds of all voxels
  std::vector<SemanticClass> classes;  // semantic class table (reserved names allowed)
  // Calls the visitor once per observed voxel (in any order; a voxel may be visited twice, e.g.
  // once unlabelled and once labelled: rules 1-4 are insensitive to repeats).
  std::function<void(const std::function<void(const Voxel&)>&)> for_each_voxel;
};

absl::Status ValidateProjectionOptions(const ProjectionOptions& options);

absl::StatusOr<SemanticGrid> ProjectToGrid(const VoxelSource& source,
                                           const ProjectionOptions& options,
                                           const MapLimits& limits = {});

}  // namespace ltlcg::map
