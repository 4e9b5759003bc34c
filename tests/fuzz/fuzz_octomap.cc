// libFuzzer target for the OctoMap importer (.bt and .ot, OcTree and ColorOcTree). Corrupt,
// truncated or hostile octree files must give an error, never a crash, an abort inside
// OctoMap, unbounded recursion or an oversized grid. With a palette, so the ColorOcTree path
// runs too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/map/octomap_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ltlcg::map;
  static const OctomapImportOptions* options = [] {
    auto* o = new OctomapImportOptions;
    o->limits.max_cells = 1 << 16;
    o->max_nodes = 1 << 16;
    o->projection.z_ground = -1e9;
    o->projection.z_ceiling = 1e9;
    auto table = ParseClassTableYaml(
        "classes:\n  - {id: 1, name: chair, color: [255, 0, 0]}\n"
        "  - {id: 2, name: table, color: [0, 255, 0]}\ncolor_tolerance: 20\n");
    if (!table.ok()) std::abort();
    o->classes = *table;
    return o;
  }();
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  auto grid = ImportOctomap(input, *options);
  if (grid.ok() && grid->num_cells() > options->limits.max_cells) std::abort();
  return 0;
}
