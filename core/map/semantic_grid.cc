// SemanticGrid validation and accessors. Create checks every invariant the rest of the code
// relies on (so the planner can index without bounds checks) and names the first violation.
#include "core/map/semantic_grid.h"

#include <cmath>
#include <limits>
#include <utility>

#include "absl/container/flat_hash_map.h"
#include "absl/container/flat_hash_set.h"
#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "core/map/label_map.h"

namespace ltlcg::map {
namespace {

// Class ids index a dense table; this bounds its size so a table {0, 2^31-1} cannot make the
// lookup table huge. Real maps use small ids (the paper's class tables have tens of classes).
constexpr std::int64_t kMaxClassIdSpan = 1 << 20;

Reserved ReservedByName(const std::string& name) {
  const std::string lower = absl::AsciiStrToLower(name);
  if (lower == "free") return Reserved::kFree;
  if (lower == "null") return Reserved::kNull;
  if (lower == "unknown") return Reserved::kUnknown;
  return Reserved::kNone;
}

}  // namespace

absl::StatusOr<SemanticGrid> SemanticGrid::Create(
    std::int32_t width, std::int32_t height, double resolution, double origin_x, double origin_y,
    std::vector<SemanticClass> classes, std::vector<std::int32_t> cells,
    std::vector<ObjectInstance> objects, const MapLimits& limits) {
  if (width <= 0 || height <= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("map dimensions must be positive, got width ", width, " height ", height));
  }
  // Both factors are < 2^31, so the product fits in int64 without overflow.
  const std::int64_t n = static_cast<std::int64_t>(width) * height;
  if (n > limits.max_cells) {
    return absl::ResourceExhaustedError(absl::StrCat("map has ", width, " x ", height, " = ", n,
                                                     " cells, over the limit of ",
                                                     limits.max_cells));
  }
  if (!std::isfinite(resolution) || resolution <= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("resolution must be finite and positive, got ", resolution));
  }
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
    return absl::InvalidArgumentError(
        absl::StrCat("origin must be finite, got (", origin_x, ", ", origin_y, ")"));
  }
  if (static_cast<std::int64_t>(cells.size()) != n) {
    return absl::InvalidArgumentError(
        absl::StrCat("cells has ", cells.size(), " entries, expected width x height = ", n));
  }
  if (classes.empty()) return absl::InvalidArgumentError("class table is empty");
  if (static_cast<std::int64_t>(classes.size()) > limits.max_classes) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "class table has ", classes.size(), " classes, over the limit of ", limits.max_classes));
  }
  if (static_cast<std::int64_t>(objects.size()) > limits.max_objects) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "map has ", objects.size(), " objects, over the limit of ", limits.max_objects));
  }

  absl::flat_hash_set<std::int32_t> ids;
  absl::flat_hash_set<std::string> class_names;  // lower-case: "Chair" and "chair" collide
  absl::flat_hash_set<std::string> propositions;
  std::int32_t min_id = std::numeric_limits<std::int32_t>::max();
  std::int32_t max_id = std::numeric_limits<std::int32_t>::min();
  for (std::size_t i = 0; i < classes.size(); ++i) {
    SemanticClass& c = classes[i];
    const std::string where = absl::StrCat("classes[", i, "]");
    if (c.name.empty()) return absl::InvalidArgumentError(absl::StrCat(where, ": empty name"));
    if (!ids.insert(c.id).second) {
      return absl::InvalidArgumentError(absl::StrCat(where, ": duplicate class id ", c.id));
    }
    if (!class_names.insert(absl::AsciiStrToLower(c.name)).second) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": duplicate class name '", c.name, "'"));
    }
    if (!std::isfinite(c.radius) || c.radius < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, " ('", c.name, "'): radius must be finite and >= 0, got ", c.radius));
    }
    // Reserved classes are recognised by name only, so the JSON form round-trips.
    c.reserved = ReservedByName(c.name);
    if (c.reserved == Reserved::kNone) propositions.insert(c.name);
    min_id = std::min(min_id, c.id);
    max_id = std::max(max_id, c.id);
  }
  const std::int64_t span = static_cast<std::int64_t>(max_id) - min_id + 1;
  if (span > kMaxClassIdSpan) {
    return absl::InvalidArgumentError(absl::StrCat("class ids span ", min_id, "..", max_id,
                                                   ": the span must be at most ", kMaxClassIdSpan));
  }
  std::vector<std::int32_t> slot(static_cast<std::size_t>(span), -1);
  for (std::size_t i = 0; i < classes.size(); ++i) {
    slot[static_cast<std::size_t>(classes[i].id - min_id)] = static_cast<std::int32_t>(i);
  }
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t id = cells[i];
    if (id < min_id || id > max_id || slot[static_cast<std::size_t>(id - min_id)] < 0) {
      return absl::InvalidArgumentError(absl::StrCat("cells[", i, "] (col ", i % width, ", row ",
                                                     i / width, "): unknown class id ", id));
    }
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectInstance& o = objects[i];
    const std::string where = absl::StrCat("objects[", i, "]");
    if (o.name.empty()) return absl::InvalidArgumentError(absl::StrCat(where, ": empty name"));
    if (ReservedByName(o.name) != Reserved::kNone) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": '", o.name, "' is a reserved class name"));
    }
    if (!propositions.insert(o.name).second) {
      return absl::InvalidArgumentError(absl::StrCat(where, ": proposition name '", o.name,
                                                     "' is already used by a class or object"));
    }
    if (!std::isfinite(o.radius) || o.radius < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, " ('", o.name, "'): radius must be finite and >= 0, got ", o.radius));
    }
    for (std::size_t k = 0; k < o.cells.size(); ++k) {
      const Cell c = o.cells[k];
      if (c.col < 0 || c.row < 0 || c.col >= width || c.row >= height) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, " ('", o.name, "').cells[", k, "]: (col ", c.col, ", row ", c.row,
                         ") is outside the ", width, " x ", height, " map"));
      }
    }
  }

  SemanticGrid g;
  g.width_ = width;
  g.height_ = height;
  g.resolution_ = resolution;
  g.origin_x_ = origin_x;
  g.origin_y_ = origin_y;
  g.classes_ = std::move(classes);
  g.class_slot_ = std::move(slot);
  g.min_class_id_ = min_id;
  g.cells_ = std::move(cells);
  g.objects_ = std::move(objects);
  return g;
}

std::optional<Cell> SemanticGrid::CellAt(double x, double y) const {
  const double fx = std::floor((x - origin_x_) / resolution_);
  const double fy = std::floor((y - origin_y_) / resolution_);
  // Comparing in double before the cast keeps NaN and huge values out of the integer range.
  if (!(fx >= 0 && fy >= 0 && fx < width_ && fy < height_)) return std::nullopt;
  return Cell{static_cast<std::int32_t>(fx), static_cast<std::int32_t>(fy)};
}

const SemanticClass& SemanticGrid::ClassById(std::int32_t id) const {
  return classes_[static_cast<std::size_t>(
      class_slot_[static_cast<std::size_t>(static_cast<std::int64_t>(id) - min_class_id_)])];
}

std::vector<std::uint8_t> SemanticGrid::TraversableMask() const {
  std::vector<std::uint8_t> by_slot(class_slot_.size());
  for (std::size_t i = 0; i < class_slot_.size(); ++i) {
    const std::int32_t slot = class_slot_[i];  // -1: an id no class has (no cell holds it)
    by_slot[i] = slot >= 0 && classes_[static_cast<std::size_t>(slot)].traversable ? 1 : 0;
  }
  std::vector<std::uint8_t> mask(cells_.size());
  const std::int64_t base = min_class_id_;
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    mask[i] = by_slot[static_cast<std::size_t>(cells_[i] - base)];
  }
  return mask;
}

std::vector<std::string> SemanticGrid::Propositions() const {
  std::vector<std::string> out;
  for (const SemanticClass& c : classes_) {
    if (c.reserved == Reserved::kNone) out.push_back(c.name);
  }
  for (const ObjectInstance& o : objects_) out.push_back(o.name);
  return out;
}

std::vector<std::vector<std::string>> LabelMap::LetterNames() const {
  std::vector<std::vector<std::string>> out;
  out.reserve(label_sets.size());
  for (const auto& set : label_sets) {
    std::vector<std::string>& letter = out.emplace_back();
    letter.reserve(set.size());
    for (std::uint32_t p : set) letter.push_back(propositions[p]);
  }
  return out;
}

}  // namespace ltlcg::map
