// LoadMapFile: extension dispatch to the map readers; see load.h.
#include "core/map/load.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "core/map/map_json.h"
#include "core/map/ros_map.h"
#include "core/util/status_macros.h"

namespace ltlcg::map {

absl::StatusOr<std::string> ReadFileBytes(const std::string& path, std::int64_t max_bytes) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) {
    const int err = errno;
    if (err == ENOENT) return absl::NotFoundError(absl::StrCat(path, ": no such file"));
    return absl::InvalidArgumentError(absl::StrCat(path, ": cannot open: ", std::strerror(err)));
  }
  const std::streamoff size = in.tellg();
  if (size < 0) return absl::InvalidArgumentError(absl::StrCat(path, ": cannot read"));
  if (size > max_bytes) {
    return absl::ResourceExhaustedError(
        absl::StrCat(path, ": ", size, " bytes, over the limit of ", max_bytes));
  }
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), size)) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": read failed"));
  }
  return bytes;
}

absl::StatusOr<SemanticGrid> LoadMapFile(const std::string& path, const MapLimits& limits) {
  OctomapImportOptions options;
  options.limits = limits;
  return LoadMapFile(path, options);
}

absl::StatusOr<SemanticGrid> LoadMapFile(const std::string& path,
                                         const OctomapImportOptions& options) {
  const std::string lower = absl::AsciiStrToLower(path);
  if (absl::EndsWith(lower, ".json")) {
    // A JSON cell costs at least two bytes ("0,"), so the cell limit bounds the file size.
    LTLCG_ASSIGN_OR_RETURN(
        std::string bytes,
        ReadFileBytes(path, std::min<std::int64_t>(options.limits.max_cells * 16 + (1 << 20),
                                                   std::int64_t{1} << 32)));
    auto grid = ParseMapJson(bytes, options.limits);
    if (!grid.ok())
      return absl::InvalidArgumentError(absl::StrCat(path, ": ", grid.status().message()));
    return grid;
  }
  absl::StatusOr<SemanticGrid> grid = absl::InvalidArgumentError("");
  if (absl::EndsWith(lower, ".yaml") || absl::EndsWith(lower, ".yml")) {
    grid = LoadRosMap(path, options.limits);
  } else if (absl::EndsWith(lower, ".bt") || absl::EndsWith(lower, ".ot")) {
    grid = LoadOctomapFile(path, options);
  } else {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": unknown map format (expected .json, .yaml/.yml ROS map, or .bt/.ot OctoMap)"));
  }
  if (!grid.ok() && grid.status().code() == absl::StatusCode::kInvalidArgument) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": ", grid.status().message()));
  }
  return grid;
}

}  // namespace ltlcg::map
