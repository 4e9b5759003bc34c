// libFuzzer target for the ROS map_server importer (YAML + PGM/PPM, optional semantic layer).
// The input is split at NUL bytes into: the YAML text, the occupancy image ("map.pgm"), the
// semantic image ("sem.pgm") and a class table ("classes.yaml"); missing parts are absent
// files. Import must give a valid grid or an error, never crash or throw.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/map/pnm.h"
#include "core/map/ros_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ltlcg::map;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (parts.size() < 3) {
    const std::size_t nul = input.find('\0', start);
    if (nul == std::string_view::npos) break;
    parts.emplace_back(input.substr(start, nul - start));
    start = nul + 1;
  }
  parts.emplace_back(input.substr(start));
  const char* const names[] = {"", "map.pgm", "sem.pgm", "classes.yaml"};
  FileReader read = [&](const std::string& name) -> absl::StatusOr<std::string> {
    for (std::size_t i = 1; i < parts.size(); ++i) {
      if (name == names[i]) return parts[i];
    }
    return absl::NotFoundError(name + ": no such file");
  };
  MapLimits limits;
  limits.max_cells = 1 << 14;
  auto grid = ParseRosMap(parts[0], read, limits);
  if (grid.ok() && grid->num_cells() > limits.max_cells) std::abort();
  // The image reader on its own, on the whole input.
  auto image = ParsePnm(input, 1 << 14);
  if (image.ok() && image->samples.size() !=
                        static_cast<std::size_t>(image->width) * image->height * image->channels) {
    std::abort();
  }
  return 0;
}
