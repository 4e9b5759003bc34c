// OctoMap import: .bt (binary OcTree, occupancy only) and .ot (full format, OcTree or
// ColorOcTree), projected to a 2D semantic grid by projection.h (paper IV-A rules 1-4).
//
// Hostile input: OctoMap's own readers trust their input (unbounded recursion, reads past the
// end, messages on stderr), so the header and the whole node stream are validated here first,
// iteratively and with bounded depth (the 16 levels of an OcTree), node counts checked against
// the header's "size", log-odds values checked finite. Only validated bytes reach OctoMap, and
// any exception is caught at this boundary. A failed import changes nothing.
//
// Semantics: occupied leaves of an OcTree are NULL (occupied, class unknown). In a ColorOcTree
// an occupied leaf's colour is looked up in the palette (ClassTable colours; MatchColor: exact
// match, else the nearest colour within color_tolerance); a match to a non-reserved class labels
// the voxel with it, anything else (no match, or a reserved class) leaves it NULL.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/map/class_table.h"
#include "core/map/projection.h"
#include "core/map/semantic_grid.h"

namespace octomap {
class AbstractOccupancyOcTree;
}  // namespace octomap

namespace ltlcg::map {

struct OctomapImportOptions {
  ProjectionOptions projection;
  ClassTable classes;  // semantic classes and the colour palette (ColorOcTree)
  MapLimits limits;
  std::int64_t max_nodes = 64'000'000;
};

enum class OctreeFormat { kBinary /* .bt */, kFull /* .ot */ };

// Validated reader: an octomap::OcTree or octomap::ColorOcTree. The format is recognised from
// the first header line ("# Octomap OcTree binary file" or "# Octomap OcTree file").
absl::StatusOr<std::unique_ptr<octomap::AbstractOccupancyOcTree>> ReadOctree(
    std::string_view bytes, std::int64_t max_nodes = 64'000'000);

// The voxel source of a tree read by ReadOctree (the tree must outlive it).
VoxelSource OctreeVoxels(const octomap::AbstractOccupancyOcTree& tree,
                         const OctomapImportOptions& options);

// ReadOctree + ProjectToGrid.
absl::StatusOr<SemanticGrid> ImportOctomap(std::string_view bytes,
                                           const OctomapImportOptions& options = {});

absl::StatusOr<SemanticGrid> LoadOctomapFile(const std::string& path,
                                             const OctomapImportOptions& options = {});

}  // namespace ltlcg::map
