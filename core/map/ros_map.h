// ROS map_server maps: a YAML file plus an occupancy image, as written by map_saver.
//
//   image: map.pgm              # PGM (P2/P5, 8/16-bit) or PPM (channels averaged, as ROS)
//   resolution: 0.05            # metres per pixel
//   origin: [-10.0, -10.0, 0.0] # lower-left pixel corner and yaw; yaw must be 0 (rotated
//                               # maps are rejected rather than silently misplaced)
//   negate: 0                   # optional, default 0
//   occupied_thresh: 0.65       # optional, default 0.65
//   free_thresh: 0.196          # optional, default 0.196
//   mode: trinary               # optional: trinary (default) | scale | raw
//
// Classification exactly as map_server: with brightness b = value / maxval (1 - b if negate),
// occupancy p = 1 - b; p > occupied_thresh -> NULL (occupied, class unknown); p < free_thresh
// -> FREE; otherwise UNKNOWN. "scale" classifies the same way (its intermediate probabilities
// have no place in a FREE/NULL/UNKNOWN grid, so they become UNKNOWN). "raw" reads the value as
// an OccupancyGrid cell: 0..100 thresholded as p = value / 100, anything above 100 UNKNOWN.
//
// Optional semantic layer (this project's extension, ignored by ROS):
//   semantic_image: labels.pgm  # same size; PGM of class ids, or 8-bit PPM of colours
//   semantic_classes: classes.yaml   # a class table (class_table.h): a file name, or inline
// A semantic pixel naming a non-reserved class sets the cell to that class (a traversable class
// such as a carpet stays drivable; a chair becomes an obstacle); a pixel naming a reserved
// class (free/null/unknown) keeps the occupancy result. Ids that are not in the table, and
// colours the palette does not match (exact, or within color_tolerance), are errors.
//
// Image row 0 is the TOP of the picture; grid row 0 is at origin y, so rows are flipped.
// Relative image paths are relative to the YAML file's directory, as in ROS.
// Output classes: free, null, unknown (ids from the class table when it names them, else the
// smallest unused ids), then the table's other classes in table order.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/map/pnm.h"
#include "core/map/semantic_grid.h"

namespace ltlcg::map {

// Fetches a file named in the YAML (the name as written there).
using FileReader = std::function<absl::StatusOr<std::string>(const std::string& name)>;

// O(pixels). Every problem is an INVALID_ARGUMENT (or the reader's error) naming the field.
absl::StatusOr<SemanticGrid> ParseRosMap(std::string_view yaml, const FileReader& read,
                                         const MapLimits& limits = {});

// Reads yaml_path and the files it names from disk.
absl::StatusOr<SemanticGrid> LoadRosMap(const std::string& yaml_path, const MapLimits& limits = {});

}  // namespace ltlcg::map
