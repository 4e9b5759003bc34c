// A 2D semantic occupancy grid (paper Definition 1): every cell holds a class id; a class table
// says which classes are traversable and how near (radius r_c) counts as "at" the class;
// named object instances make one object among many addressable.
//
// Cell (col, row): col is the x index, row the y index; centre = origin + resolution *
// (col + 0.5, row + 0.5); cells are stored row-major, index = row * width + col.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace ltlcg::map {

struct Cell {
  std::int32_t col = 0;
  std::int32_t row = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

// FREE is traversable and unlabelled; NULL is occupied with an unknown class; UNKNOWN is
// unobserved (not traversable). None of the three defines a proposition. Recognised by name
// (case-insensitive "free", "null", "unknown").
enum class Reserved : std::uint8_t { kNone, kFree, kNull, kUnknown };

struct SemanticClass {
  std::int32_t id = 0;
  std::string name;
  bool traversable = false;
  double radius = 0;                    // metres; the loader fills 1.5 x resolution when absent
  Reserved reserved = Reserved::kNone;  // set by SemanticGrid::Create from the name
};

struct ObjectInstance {
  std::string name;
  std::vector<Cell> cells;
  double radius = 0;  // metres
};

// Size bounds of a map. Every loader, importer and projection reports a map over one of them as
// RESOURCE_EXHAUSTED (the input may be well formed, it is just too big), and everything
// malformed as INVALID_ARGUMENT, so callers (the gRPC service) map codes without reading
// messages.
struct MapLimits {
  std::int64_t max_cells = 16'000'000;
  std::int32_t max_classes = 4096;
  std::int32_t max_objects = 4096;
};

class SemanticGrid {
 public:
  // Validates everything (dimensions, finite positive resolution, cell count, known class ids,
  // unique class ids and proposition names, object cells in range) and returns a clear error
  // naming the first problem found (RESOURCE_EXHAUSTED past `limits`, else INVALID_ARGUMENT). Also:
  // class names non-empty and unique case-insensitively; class ids spanning at most 2^20 values
  // (they index a dense table); object names not reserved; radii finite and >= 0. Objects may have
  // no cells (a proposition that never holds). Each class's `reserved` is derived from its name.
  static absl::StatusOr<SemanticGrid> Create(std::int32_t width, std::int32_t height,
                                             double resolution, double origin_x, double origin_y,
                                             std::vector<SemanticClass> classes,
                                             std::vector<std::int32_t> cells,
                                             std::vector<ObjectInstance> objects,
                                             const MapLimits& limits = {});

  std::int32_t width() const { return width_; }
  std::int32_t height() const { return height_; }
  std::int64_t num_cells() const { return static_cast<std::int64_t>(width_) * height_; }
  double resolution() const { return resolution_; }
  double origin_x() const { return origin_x_; }
  double origin_y() const { return origin_y_; }

  bool InBounds(Cell c) const {
    return c.col >= 0 && c.row >= 0 && c.col < width_ && c.row < height_;
  }
  std::int64_t Index(Cell c) const { return static_cast<std::int64_t>(c.row) * width_ + c.col; }
  Cell CellOf(std::int64_t index) const {
    return {static_cast<std::int32_t>(index % width_), static_cast<std::int32_t>(index / width_)};
  }
  double CenterX(Cell c) const { return origin_x_ + resolution_ * (c.col + 0.5); }
  double CenterY(Cell c) const { return origin_y_ + resolution_ * (c.row + 0.5); }
  // The cell containing world point (x, y), or nullopt outside the map.
  std::optional<Cell> CellAt(double x, double y) const;

  const std::vector<std::int32_t>& cells() const { return cells_; }
  std::int32_t ClassIdAt(Cell c) const { return cells_[Index(c)]; }
  const std::vector<SemanticClass>& classes() const { return classes_; }
  // Class by id; every id in cells() has an entry (checked by Create).
  const SemanticClass& ClassById(std::int32_t id) const;
  bool Traversable(Cell c) const { return ClassById(ClassIdAt(c)).traversable; }
  // Row-major, 1 = the cell's class is traversable: one pass over the cells through a per-id
  // table, for whole-map passes (a ClassById call per cell costs more than the pass itself).
  std::vector<std::uint8_t> TraversableMask() const;
  const std::vector<ObjectInstance>& objects() const { return objects_; }

  // Propositions in a fixed order: non-reserved classes in class-table order, then objects.
  std::vector<std::string> Propositions() const;

 private:
  std::int32_t width_ = 0, height_ = 0;
  double resolution_ = 1, origin_x_ = 0, origin_y_ = 0;
  std::vector<SemanticClass> classes_;
  std::vector<std::int32_t> class_slot_;  // dense id -> index into classes_ (ids are small)
  std::int32_t min_class_id_ = 0;
  std::vector<std::int32_t> cells_;
  std::vector<ObjectInstance> objects_;
};

}  // namespace ltlcg::map
