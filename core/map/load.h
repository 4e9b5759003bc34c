// One entry point for map files, used by the CLI and the server: dispatches on the extension.
//   .json         map interchange JSON (map_json.h)
//   .yaml / .yml  ROS map_server YAML + PGM/PPM (ros_map.h)
//   .bt / .ot     OctoMap binary / full octree (octomap_import.h), projected to 2D with the
//                 default OctomapImportOptions (z band, no palette) unless options are given
#pragma once

#include <string>

#include "absl/status/statusor.h"
#include "core/map/octomap_import.h"
#include "core/map/semantic_grid.h"

namespace ltlcg::map {

absl::StatusOr<SemanticGrid> LoadMapFile(const std::string& path, const MapLimits& limits = {});

// Same, with the octree import options (palette, z band, output resolution) for .bt/.ot files;
// options.limits is used for every format.
absl::StatusOr<SemanticGrid> LoadMapFile(const std::string& path,
                                         const OctomapImportOptions& options);

// Reads a whole file: NOT_FOUND / INVALID_ARGUMENT when it cannot be read, RESOURCE_EXHAUSTED
// when it is larger than max_bytes.
absl::StatusOr<std::string> ReadFileBytes(const std::string& path,
                                          std::int64_t max_bytes = std::int64_t{1} << 31);

}  // namespace ltlcg::map
