// ROS map_server YAML + image importer; see ros_map.h for the format and the rules.
#include "core/map/ros_map.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "core/map/class_table.h"
#include "core/map/load.h"
#include "core/util/status_macros.h"
#include "yaml-cpp/yaml.h"

namespace ltlcg::map {
namespace {

enum class Mode { kTrinary, kScale, kRaw };

struct RosParams {
  std::string image;
  double resolution = 0;
  double origin_x = 0, origin_y = 0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  Mode mode = Mode::kTrinary;
  std::string semantic_image;
  std::optional<ClassTable> classes;
  std::string classes_file;
};

absl::Status YamlError(const std::string& field, const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat("ROS map YAML: ", field, ": ", what));
}

absl::StatusOr<double> Number(const YAML::Node& root, const char* key) {
  const YAML::Node n = root[key];
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
    return YamlError(key, "expected a number");
  }
  if (!std::isfinite(v)) return YamlError(key, "must be finite");
  return v;
}

absl::StatusOr<RosParams> ParseParams(std::string_view text) {
  RosParams p;
  try {
    const YAML::Node root = YAML::Load(std::string(text));
    if (!root.IsMap()) return YamlError("(top level)", "expected a map of keys");
    if (!root["image"] || !root["image"].IsScalar() || root["image"].Scalar().empty()) {
      return YamlError("image", "missing (the occupancy image file)");
    }
    p.image = root["image"].Scalar();
    if (!root["resolution"]) return YamlError("resolution", "missing");
    LTLCG_ASSIGN_OR_RETURN(p.resolution, Number(root, "resolution"));
    if (p.resolution <= 0) return YamlError("resolution", "must be positive");
    const YAML::Node origin = root["origin"];
    if (!origin) return YamlError("origin", "missing");
    if (!origin.IsSequence() || origin.size() != 3) {
      return YamlError("origin", "expected [x, y, yaw]");
    }
    double o[3];
    for (std::size_t i = 0; i < 3; ++i) {
      if (!origin[i].IsScalar() || !YAML::convert<double>::decode(origin[i], o[i]) ||
          !std::isfinite(o[i])) {
        return YamlError(absl::StrCat("origin[", i, "]"), "expected a finite number");
      }
    }
    if (std::abs(o[2]) > 1e-9) {
      return YamlError("origin",
                       absl::StrCat("yaw ", o[2], " is not 0: rotated maps are not supported"));
    }
    p.origin_x = o[0];
    p.origin_y = o[1];
    if (root["negate"]) {
      LTLCG_ASSIGN_OR_RETURN(double negate, Number(root, "negate"));
      if (negate != 0 && negate != 1) return YamlError("negate", "expected 0 or 1");
      p.negate = negate == 1;
    }
    if (root["occupied_thresh"]) {
      LTLCG_ASSIGN_OR_RETURN(p.occupied_thresh, Number(root, "occupied_thresh"));
    }
    if (root["free_thresh"]) {
      LTLCG_ASSIGN_OR_RETURN(p.free_thresh, Number(root, "free_thresh"));
    }
    if (p.free_thresh < 0 || p.occupied_thresh > 1 || p.free_thresh > p.occupied_thresh) {
      return YamlError("free_thresh/occupied_thresh",
                       absl::StrCat("need 0 <= free_thresh <= occupied_thresh <= 1, got ",
                                    p.free_thresh, " and ", p.occupied_thresh));
    }
    if (const YAML::Node mode = root["mode"]) {
      const std::string m = mode.IsScalar() ? absl::AsciiStrToLower(mode.Scalar()) : "";
      if (m == "trinary") {
        p.mode = Mode::kTrinary;
      } else if (m == "scale") {
        p.mode = Mode::kScale;
      } else if (m == "raw") {
        p.mode = Mode::kRaw;
      } else {
        return YamlError("mode", "expected trinary, scale or raw");
      }
    }
    if (const YAML::Node si = root["semantic_image"]) {
      if (!si.IsScalar() || si.Scalar().empty())
        return YamlError("semantic_image", "expected a file name");
      p.semantic_image = si.Scalar();
    }
    if (const YAML::Node sc = root["semantic_classes"]) {
      if (sc.IsScalar()) {
        p.classes_file = sc.Scalar();
      } else {
        LTLCG_ASSIGN_OR_RETURN(p.classes, ParseClassTableYaml(YAML::Dump(sc)));
      }
    }
    if (!p.semantic_image.empty() && !p.classes && p.classes_file.empty()) {
      return YamlError("semantic_classes", "required with semantic_image");
    }
  } catch (const std::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat("ROS map YAML: invalid YAML: ", e.what()));
  }
  return p;
}

enum class Occ : std::uint8_t { kFree, kOccupied, kUnknown };

Occ Classify(const RosParams& p, const PnmImage& img, std::int32_t col, std::int32_t row) {
  // Channels are averaged, as map_server does for colour images.
  double sum = 0;
  for (std::int32_t k = 0; k < img.channels; ++k) sum += img.at(col, row, k);
  const double value = sum / img.channels;
  if (p.mode == Mode::kRaw) {
    if (value > 100) return Occ::kUnknown;
    const double occ = value / 100;
    if (occ > p.occupied_thresh) return Occ::kOccupied;
    if (occ < p.free_thresh) return Occ::kFree;
    return Occ::kUnknown;
  }
  double brightness = value / img.maxval;
  if (p.negate) brightness = 1 - brightness;
  const double occ = 1 - brightness;
  if (occ > p.occupied_thresh) return Occ::kOccupied;
  if (occ < p.free_thresh) return Occ::kFree;
  return Occ::kUnknown;
}

}  // namespace

absl::StatusOr<SemanticGrid> ParseRosMap(std::string_view yaml, const FileReader& read,
                                         const MapLimits& limits) {
  LTLCG_ASSIGN_OR_RETURN(RosParams p, ParseParams(yaml));
  LTLCG_ASSIGN_OR_RETURN(std::string image_bytes, read(p.image));
  auto image = ParsePnm(image_bytes, limits.max_cells);
  if (!image.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("ROS map ", p.image, ": ", image.status().message()));
  }
  if (!p.classes_file.empty()) {
    LTLCG_ASSIGN_OR_RETURN(std::string text, read(p.classes_file));
    auto table = ParseClassTableYaml(text);
    if (!table.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("ROS map ", p.classes_file, ": ", table.status().message()));
    }
    p.classes = *std::move(table);
  }
  std::optional<PnmImage> semantic;
  if (!p.semantic_image.empty()) {
    LTLCG_ASSIGN_OR_RETURN(std::string bytes, read(p.semantic_image));
    auto s = ParsePnm(bytes, limits.max_cells);
    if (!s.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("ROS map ", p.semantic_image, ": ", s.status().message()));
    }
    if (s->width != image->width || s->height != image->height) {
      return absl::InvalidArgumentError(absl::StrCat("ROS map: semantic image is ", s->width, " x ",
                                                     s->height, ", occupancy image is ",
                                                     image->width, " x ", image->height));
    }
    if (s->channels == 3 && s->maxval > 255) {
      return absl::InvalidArgumentError("ROS map: 16-bit PPM semantic images are not supported");
    }
    semantic = *std::move(s);
  }

  std::vector<SemanticClass> table_classes;
  if (p.classes) table_classes = p.classes->Resolve(p.resolution);
  ImportClasses classes = MakeImportClasses(table_classes);
  absl::flat_hash_map<std::int32_t, bool> semantic_class;  // id in table -> non-reserved
  for (const SemanticClass& c : table_classes) semantic_class[c.id] = classes.IsSemantic(c.id);
  std::vector<PaletteEntry> palette;
  if (p.classes) palette = p.classes->Palette();

  const std::int32_t w = image->width, h = image->height;
  std::vector<std::int32_t> cells(static_cast<std::size_t>(w) * h);
  for (std::int32_t row = 0; row < h; ++row) {
    for (std::int32_t col = 0; col < w; ++col) {
      const std::int32_t grid_row = h - 1 - row;  // image row 0 is the top
      std::int32_t id = 0;
      switch (Classify(p, *image, col, row)) {
        case Occ::kFree:
          id = classes.free_id;
          break;
        case Occ::kOccupied:
          id = classes.null_id;
          break;
        case Occ::kUnknown:
          id = classes.unknown_id;
          break;
      }
      if (semantic) {
        std::optional<std::int32_t> sid;
        if (semantic->channels == 1) {
          sid = semantic->at(col, row);
          if (!semantic_class.contains(*sid)) {
            return absl::InvalidArgumentError(absl::StrCat(
                "ROS map: semantic image pixel (x ", col, ", y ", row, " from the top): value ",
                *sid, " is not a class id in the class table"));
          }
        } else {
          const Rgb rgb = {static_cast<std::uint8_t>(semantic->at(col, row, 0)),
                           static_cast<std::uint8_t>(semantic->at(col, row, 1)),
                           static_cast<std::uint8_t>(semantic->at(col, row, 2))};
          sid = MatchColor(palette, rgb, p.classes->color_tolerance);
          if (!sid) {
            return absl::InvalidArgumentError(absl::StrCat(
                "ROS map: semantic image pixel (x ", col, ", y ", row, " from the top): colour (",
                rgb[0], ", ", rgb[1], ", ", rgb[2], ") matches no palette entry"));
          }
        }
        if (semantic_class[*sid]) id = *sid;
      }
      cells[static_cast<std::size_t>(grid_row) * w + col] = id;
    }
  }
  auto grid = SemanticGrid::Create(w, h, p.resolution, p.origin_x, p.origin_y,
                                   std::move(classes.classes), std::move(cells), {}, limits);
  if (!grid.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("ROS map: ", grid.status().message()));
  }
  return grid;
}

absl::StatusOr<SemanticGrid> LoadRosMap(const std::string& yaml_path, const MapLimits& limits) {
  LTLCG_ASSIGN_OR_RETURN(std::string yaml, ReadFileBytes(yaml_path, 1 << 20));
  const std::filesystem::path dir = std::filesystem::path(yaml_path).parent_path();
  // Images can be large; the pixel limit is enforced again when the header is read.
  const std::int64_t max_bytes =
      std::min<std::int64_t>(limits.max_cells * 20 + 4096, std::int64_t{1} << 32);
  return ParseRosMap(
      yaml,
      [&](const std::string& name) {
        std::filesystem::path path(name);
        if (path.is_relative()) path = dir / path;
        return ReadFileBytes(path.string(), max_bytes);
      },
      limits);
}

}  // namespace ltlcg::map
