// A semantic class table in YAML, shared by the ROS map importer (semantic layer) and the
// OctoMap importer (ColorOcTree palette):
//
//   classes:
//     - {id: 0, name: free}
//     - {id: 3, name: chair, traversable: false, radius: 1.0, color: [255, 0, 0]}
//   color_tolerance: 0      # optional, see MatchColor
//
// A top-level sequence (just the list) is accepted too. Defaults as in the map JSON:
// traversable true only for "free"; radius 1.5 x the resolution of the map it is applied to.
// "color" puts the class in the colour palette.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "absl/container/flat_hash_set.h"
#include "absl/status/statusor.h"
#include "core/map/semantic_grid.h"

namespace ltlcg::map {

using Rgb = std::array<std::uint8_t, 3>;

struct PaletteEntry {
  Rgb color{};
  std::int32_t class_id = 0;
};

struct ClassSpec {
  SemanticClass cls;
  std::optional<double> radius;  // absent: 1.5 x resolution
  std::optional<Rgb> color;
};

struct ClassTable {
  std::vector<ClassSpec> specs;
  double color_tolerance = 0;

  // The classes with radii resolved for a map of this resolution (table order).
  std::vector<SemanticClass> Resolve(double resolution) const;
  // The colour -> class entries, in table order.
  std::vector<PaletteEntry> Palette() const;
  // Entry for this id, or nullptr.
  const ClassSpec* Find(std::int32_t id) const;
};

// Parses and checks the table (ids integers, names non-empty strings, unique ids and names,
// colours three integers in 0..255, tolerance finite >= 0). Errors name the entry.
absl::StatusOr<ClassTable> ParseClassTableYaml(std::string_view yaml);

// The class list of an imported grid: FREE, NULL and UNKNOWN first (taking the ids and specs of
// the table's classes of those names when present, else the smallest unused non-negative ids;
// FREE traversable, the others not), then the table's other classes in table order.
struct ImportClasses {
  std::vector<SemanticClass> classes;
  std::int32_t free_id = 0, null_id = 0, unknown_id = 0;
  // True for ids of the table's non-reserved classes (those a voxel or pixel may carry).
  bool IsSemantic(std::int32_t id) const;
  absl::flat_hash_set<std::int32_t> semantic_ids;
};
ImportClasses MakeImportClasses(const std::vector<SemanticClass>& table);

// Colour -> class: an exact match wins; otherwise the nearest palette colour (Euclidean
// distance in RGB) if within `tolerance`, ties to the earlier entry; otherwise nullopt.
// Tolerance 0 means exact matching only.
std::optional<std::int32_t> MatchColor(const std::vector<PaletteEntry>& palette, Rgb color,
                                       double tolerance);

}  // namespace ltlcg::map
