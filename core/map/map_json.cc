// Map interchange JSON reader and canonical writer (format in map_json.h).
#include "core/map/map_json.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "core/util/status_macros.h"
#include "nlohmann/json.hpp"

namespace ltlcg::map {
namespace {

using Json = nlohmann::json;

const char* TypeName(const Json& v) { return v.type_name(); }

absl::Status FieldError(const std::string& field, const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat("map JSON: ", field, ": ", what));
}

// A well-formed field whose size is over a MapLimits bound.
absl::Status LimitError(const std::string& field, const std::string& what) {
  return absl::ResourceExhaustedError(absl::StrCat("map JSON: ", field, ": ", what));
}

absl::StatusOr<double> GetNumber(const Json& obj, const char* key, const std::string& where) {
  auto it = obj.find(key);
  if (it == obj.end()) return FieldError(absl::StrCat(where, key), "missing");
  if (!it->is_number()) {
    return FieldError(absl::StrCat(where, key),
                      absl::StrCat("expected a number, got ", TypeName(*it)));
  }
  return it->get<double>();
}

// An integer in [lo, hi]. JSON numbers written as 3.0 are rejected: ids and sizes are integers.
absl::StatusOr<std::int64_t> AsInt(const Json& v, const std::string& field, std::int64_t lo,
                                   std::int64_t hi) {
  if (!v.is_number_integer()) {
    return FieldError(
        field, absl::StrCat("expected an integer, got ", v.is_number() ? v.dump() : TypeName(v)));
  }
  if (v.is_number_unsigned()) {
    const std::uint64_t u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(hi) || static_cast<std::int64_t>(u) < lo) {
      return FieldError(field, absl::StrCat(u, " is out of range [", lo, ", ", hi, "]"));
    }
    return static_cast<std::int64_t>(u);
  }
  const std::int64_t i = v.get<std::int64_t>();
  if (i < lo || i > hi) {
    return FieldError(field, absl::StrCat(i, " is out of range [", lo, ", ", hi, "]"));
  }
  return i;
}

absl::StatusOr<std::int64_t> GetInt(const Json& obj, const char* key, const std::string& where,
                                    std::int64_t lo, std::int64_t hi) {
  auto it = obj.find(key);
  if (it == obj.end()) return FieldError(absl::StrCat(where, key), "missing");
  return AsInt(*it, absl::StrCat(where, key), lo, hi);
}

absl::StatusOr<std::string> GetString(const Json& obj, const char* key, const std::string& where) {
  auto it = obj.find(key);
  if (it == obj.end()) return FieldError(absl::StrCat(where, key), "missing");
  if (!it->is_string()) {
    return FieldError(absl::StrCat(where, key),
                      absl::StrCat("expected a string, got ", TypeName(*it)));
  }
  return it->get<std::string>();
}

// Optional radius: absent -> default_radius; present -> a number (validated by Create).
absl::StatusOr<double> GetRadius(const Json& obj, const std::string& where, double default_radius) {
  if (!obj.contains("radius")) return default_radius;
  return GetNumber(obj, "radius", where);
}

constexpr std::int64_t kInt32Min = std::numeric_limits<std::int32_t>::min();
constexpr std::int64_t kInt32Max = std::numeric_limits<std::int32_t>::max();

void AppendDouble(std::string& out, double v) {
  if (v == 0) v = 0;  // -0 would read back as the integer 0 and break canonical round trips
  char buf[64];
  // Shortest representation that reads back to the same double (C++17 to_chars).
  auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  (void)ec;  // 64 bytes always suffice for a double
  out.append(buf, end);
}

void AppendInt(std::string& out, std::int64_t v) {
  char buf[24];
  auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  (void)ec;
  out.append(buf, end);
}

// Names from importers may hold invalid UTF-8; replace it rather than throw.
void AppendString(std::string& out, const std::string& s) {
  out += Json(s).dump(-1, ' ', false, Json::error_handler_t::replace);
}

// SAX handler: builds the DOM for everything but the top-level "cells" array, whose integers go
// straight into a vector. A map is mostly cells, so this skips one DOM node per cell (several
// times faster on the benchmark maps). A non-integer cell stops the parse with an error
// naming its index.
class MapSax {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  explicit MapSax(Json& root) : dom_(root, /*allow_exceptions=*/false) {}

  bool null() { return capturing_ ? BadCell("null") : dom_.null(); }
  bool boolean(bool v) { return capturing_ ? BadCell("boolean") : dom_.boolean(v); }
  bool number_integer(number_integer_t v) {
    if (!capturing_) return dom_.number_integer(v);
    if (v < kInt32Min || v > kInt32Max) return OutOfRange(absl::StrCat(v));
    cells_.push_back(static_cast<std::int32_t>(v));
    return true;
  }
  bool number_unsigned(number_unsigned_t v) {
    if (!capturing_) return dom_.number_unsigned(v);
    if (v > static_cast<number_unsigned_t>(kInt32Max)) return OutOfRange(absl::StrCat(v));
    cells_.push_back(static_cast<std::int32_t>(v));
    return true;
  }
  bool number_float(number_float_t v, const string_t& text) {
    return capturing_ ? BadCell(text) : dom_.number_float(v, text);
  }
  bool string(string_t& v) { return capturing_ ? BadCell("string") : dom_.string(v); }
  bool binary(binary_t& v) { return capturing_ ? BadCell("binary") : dom_.binary(v); }
  bool start_object(std::size_t n) {
    if (capturing_) return BadCell("object");
    ++depth_;
    return dom_.start_object(n);
  }
  bool key(string_t& k) {
    next_is_cells_ = depth_ == 1 && k == "cells";
    return dom_.key(k);
  }
  bool end_object() {
    --depth_;
    return dom_.end_object();
  }
  bool start_array(std::size_t n) {
    if (capturing_) return BadCell("array");
    if (depth_ == 1 && next_is_cells_) {
      capturing_ = true;
      cells_.clear();
    }
    ++depth_;
    return dom_.start_array(capturing_ ? 0 : n);
  }
  bool end_array() {
    --depth_;
    capturing_ = false;
    return dom_.end_array();
  }
  bool parse_error(std::size_t pos, const std::string& token,
                   const nlohmann::detail::exception& e) {
    syntax_error_ = e.what();
    return dom_.parse_error(pos, token, e);
  }

  std::vector<std::int32_t>& cells() { return cells_; }
  const std::string& syntax_error() const { return syntax_error_; }
  const std::string& cell_error() const { return cell_error_; }

 private:
  bool BadCell(const std::string& got) {
    cell_error_ = absl::StrCat("cells[", cells_.size(), "]: expected an integer, got ", got);
    return false;
  }
  bool OutOfRange(const std::string& v) {
    cell_error_ = absl::StrCat("cells[", cells_.size(), "]: ", v, " is out of range [", kInt32Min,
                               ", ", kInt32Max, "]");
    return false;
  }

  nlohmann::detail::json_sax_dom_parser<Json> dom_;
  int depth_ = 0;
  bool next_is_cells_ = false;
  bool capturing_ = false;
  std::vector<std::int32_t> cells_;
  std::string syntax_error_, cell_error_;
};

struct ParsedDocument {
  Json doc;
  std::vector<std::int32_t> cells;
};

absl::StatusOr<ParsedDocument> ParseDocument(std::string_view text) {
  ParsedDocument out;
  MapSax sax(out.doc);
  bool ok = false;
  try {
    // Syntax errors arrive through parse_error, never as exceptions; this catch is for
    // allocation failures on huge inputs.
    ok = Json::sax_parse(text.begin(), text.end(), &sax);
  } catch (const std::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat("map JSON: cannot parse: ", e.what()));
  }
  if (!sax.cell_error().empty()) {
    return absl::InvalidArgumentError(absl::StrCat("map JSON: ", sax.cell_error()));
  }
  if (!ok || out.doc.is_discarded()) {
    return absl::InvalidArgumentError(
        absl::StrCat("map JSON: not valid JSON: ", sax.syntax_error()));
  }
  out.cells = std::move(sax.cells());
  return out;
}

}  // namespace

absl::StatusOr<SemanticGrid> ParseMapJson(std::string_view text, const MapLimits& limits) {
  LTLCG_ASSIGN_OR_RETURN(ParsedDocument parsed, ParseDocument(text));
  const Json& doc = parsed.doc;
  if (!doc.is_object()) {
    return absl::InvalidArgumentError(
        absl::StrCat("map JSON: expected an object at the top level, got ", TypeName(doc)));
  }

  LTLCG_ASSIGN_OR_RETURN(auto resolution, GetNumber(doc, "resolution", ""));
  if (!std::isfinite(resolution) || resolution <= 0) {
    return FieldError("resolution", absl::StrCat("must be finite and positive, got ", resolution));
  }
  double origin_x = 0, origin_y = 0;
  if (auto it = doc.find("origin"); it != doc.end()) {
    if (!it->is_object()) {
      return FieldError("origin", absl::StrCat("expected an object, got ", TypeName(*it)));
    }
    LTLCG_ASSIGN_OR_RETURN(auto ox, GetNumber(*it, "x", "origin."));
    LTLCG_ASSIGN_OR_RETURN(auto oy, GetNumber(*it, "y", "origin."));
    origin_x = ox;
    origin_y = oy;
  }
  LTLCG_ASSIGN_OR_RETURN(auto width, GetInt(doc, "width", "", 1, kInt32Max));
  LTLCG_ASSIGN_OR_RETURN(auto height, GetInt(doc, "height", "", 1, kInt32Max));
  if (width * height > limits.max_cells) {
    return absl::ResourceExhaustedError(absl::StrCat("map JSON: ", width, " x ", height, " = ",
                                                     width * height, " cells, over the limit of ",
                                                     limits.max_cells));
  }
  const double default_radius = 1.5 * resolution;

  auto classes_it = doc.find("classes");
  if (classes_it == doc.end()) return FieldError("classes", "missing");
  if (!classes_it->is_array()) {
    return FieldError("classes", absl::StrCat("expected an array, got ", TypeName(*classes_it)));
  }
  if (static_cast<std::int64_t>(classes_it->size()) > limits.max_classes) {
    return LimitError("classes", absl::StrCat(classes_it->size(), " classes, over the limit of ",
                                              limits.max_classes));
  }
  std::vector<SemanticClass> classes;
  classes.reserve(classes_it->size());
  for (std::size_t i = 0; i < classes_it->size(); ++i) {
    const Json& c = (*classes_it)[i];
    const std::string where = absl::StrCat("classes[", i, "].");
    if (!c.is_object()) {
      return FieldError(absl::StrCat("classes[", i, "]"),
                        absl::StrCat("expected an object, got ", TypeName(c)));
    }
    SemanticClass sc;
    LTLCG_ASSIGN_OR_RETURN(auto id, GetInt(c, "id", where, kInt32Min, kInt32Max));
    LTLCG_ASSIGN_OR_RETURN(auto name, GetString(c, "name", where));
    sc.id = static_cast<std::int32_t>(id);
    sc.name = std::move(name);
    if (auto t = c.find("traversable"); t != c.end()) {
      if (!t->is_boolean()) {
        return FieldError(absl::StrCat(where, "traversable"),
                          absl::StrCat("expected true or false, got ", TypeName(*t)));
      }
      sc.traversable = t->get<bool>();
    } else {
      sc.traversable = absl::AsciiStrToLower(sc.name) == "free";
    }
    LTLCG_ASSIGN_OR_RETURN(auto radius, GetRadius(c, where, default_radius));
    sc.radius = radius;
    classes.push_back(std::move(sc));
  }

  auto cells_it = doc.find("cells");
  if (cells_it == doc.end()) return FieldError("cells", "missing");
  if (!cells_it->is_array()) {
    return FieldError("cells", absl::StrCat("expected an array, got ", TypeName(*cells_it)));
  }
  // The parser captured the last top-level "cells" array (the one the DOM would keep).
  std::vector<std::int32_t> cells = std::move(parsed.cells);
  if (static_cast<std::int64_t>(cells.size()) != width * height) {
    return FieldError(
        "cells", absl::StrCat("has ", cells.size(), " entries, expected width x height = ", width,
                              " x ", height, " = ", width * height));
  }

  std::vector<ObjectInstance> objects;
  if (auto objects_it = doc.find("objects"); objects_it != doc.end()) {
    if (!objects_it->is_array()) {
      return FieldError("objects", absl::StrCat("expected an array, got ", TypeName(*objects_it)));
    }
    if (static_cast<std::int64_t>(objects_it->size()) > limits.max_objects) {
      return LimitError("objects", absl::StrCat(objects_it->size(), " objects, over the limit of ",
                                                limits.max_objects));
    }
    for (std::size_t i = 0; i < objects_it->size(); ++i) {
      const Json& o = (*objects_it)[i];
      const std::string where = absl::StrCat("objects[", i, "].");
      if (!o.is_object()) {
        return FieldError(absl::StrCat("objects[", i, "]"),
                          absl::StrCat("expected an object, got ", TypeName(o)));
      }
      ObjectInstance obj;
      LTLCG_ASSIGN_OR_RETURN(auto name, GetString(o, "name", where));
      obj.name = std::move(name);
      LTLCG_ASSIGN_OR_RETURN(auto radius, GetRadius(o, where, default_radius));
      obj.radius = radius;
      auto oc = o.find("cells");
      if (oc == o.end()) return FieldError(absl::StrCat(where, "cells"), "missing");
      if (!oc->is_array()) {
        return FieldError(absl::StrCat(where, "cells"),
                          absl::StrCat("expected an array, got ", TypeName(*oc)));
      }
      for (std::size_t k = 0; k < oc->size(); ++k) {
        const Json& cell = (*oc)[k];
        const std::string cw = absl::StrCat(where, "cells[", k, "]");
        if (!cell.is_object()) {
          return FieldError(cw,
                            absl::StrCat("expected {\"col\":..,\"row\":..}, got ", TypeName(cell)));
        }
        LTLCG_ASSIGN_OR_RETURN(auto col, GetInt(cell, "col", cw + ".", kInt32Min, kInt32Max));
        LTLCG_ASSIGN_OR_RETURN(auto row, GetInt(cell, "row", cw + ".", kInt32Min, kInt32Max));
        obj.cells.push_back({static_cast<std::int32_t>(col), static_cast<std::int32_t>(row)});
      }
      objects.push_back(std::move(obj));
    }
  }

  auto grid = SemanticGrid::Create(
      static_cast<std::int32_t>(width), static_cast<std::int32_t>(height), resolution, origin_x,
      origin_y, std::move(classes), std::move(cells), std::move(objects), limits);
  if (!grid.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("map JSON: ", grid.status().message()));
  }
  return grid;
}

std::string MapToJson(const SemanticGrid& g) {
  std::string out;
  out.reserve(static_cast<std::size_t>(g.num_cells()) * 2 + 256);
  out += "{\"resolution\":";
  AppendDouble(out, g.resolution());
  out += ",\"origin\":{\"x\":";
  AppendDouble(out, g.origin_x());
  out += ",\"y\":";
  AppendDouble(out, g.origin_y());
  out += "},\"width\":";
  AppendInt(out, g.width());
  out += ",\"height\":";
  AppendInt(out, g.height());
  out += ",\"classes\":[";
  for (std::size_t i = 0; i < g.classes().size(); ++i) {
    const SemanticClass& c = g.classes()[i];
    if (i) out += ',';
    out += "{\"id\":";
    AppendInt(out, c.id);
    out += ",\"name\":";
    AppendString(out, c.name);
    out += c.traversable ? ",\"traversable\":true" : ",\"traversable\":false";
    out += ",\"radius\":";
    AppendDouble(out, c.radius);
    out += '}';
  }
  out += "],\"cells\":[";
  for (std::size_t i = 0; i < g.cells().size(); ++i) {
    if (i) out += ',';
    AppendInt(out, g.cells()[i]);
  }
  out += "],\"objects\":[";
  for (std::size_t i = 0; i < g.objects().size(); ++i) {
    const ObjectInstance& o = g.objects()[i];
    if (i) out += ',';
    out += "{\"name\":";
    AppendString(out, o.name);
    out += ",\"cells\":[";
    for (std::size_t k = 0; k < o.cells.size(); ++k) {
      if (k) out += ',';
      out += "{\"col\":";
      AppendInt(out, o.cells[k].col);
      out += ",\"row\":";
      AppendInt(out, o.cells[k].row);
      out += '}';
    }
    out += "],\"radius\":";
    AppendDouble(out, o.radius);
    out += '}';
  }
  out += "]}";
  return out;
}

}  // namespace ltlcg::map
