// YAML class tables and colour palettes; see class_table.h.
#include "core/map/class_table.h"

#include <cmath>
#include <limits>
#include <string>

#include "absl/container/flat_hash_set.h"
#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "yaml-cpp/yaml.h"

namespace ltlcg::map {
namespace {

absl::Status TableError(const std::string& where, const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat("class table: ", where, ": ", what));
}

}  // namespace

std::vector<SemanticClass> ClassTable::Resolve(double resolution) const {
  std::vector<SemanticClass> out;
  out.reserve(specs.size());
  for (const ClassSpec& s : specs) {
    SemanticClass c = s.cls;
    c.radius = s.radius.value_or(1.5 * resolution);
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<PaletteEntry> ClassTable::Palette() const {
  std::vector<PaletteEntry> out;
  for (const ClassSpec& s : specs) {
    if (s.color) out.push_back({*s.color, s.cls.id});
  }
  return out;
}

const ClassSpec* ClassTable::Find(std::int32_t id) const {
  for (const ClassSpec& s : specs) {
    if (s.cls.id == id) return &s;
  }
  return nullptr;
}

absl::StatusOr<ClassTable> ParseClassTableYaml(std::string_view text) {
  // yaml-cpp reports errors by exceptions; none may leave this function.
  try {
    const YAML::Node root = YAML::Load(std::string(text));
    // Initialise, never assign: yaml-cpp's Node::operator= writes through to the aliased node.
    const YAML::Node list = root.IsMap() ? root["classes"] : root;
    ClassTable table;
    if (root.IsMap()) {
      if (!list) return TableError("classes", "missing");
      if (const YAML::Node tol = root["color_tolerance"]) {
        double t = 0;
        if (!tol.IsScalar() || !YAML::convert<double>::decode(tol, t) || !std::isfinite(t) ||
            t < 0) {
          return TableError("color_tolerance", "expected a finite number >= 0");
        }
        table.color_tolerance = t;
      }
    }
    if (!list.IsSequence()) return TableError("classes", "expected a list of classes");
    absl::flat_hash_set<std::int32_t> ids;
    absl::flat_hash_set<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node e = list[i];
      const std::string where = absl::StrCat("classes[", i, "]");
      if (!e.IsMap()) return TableError(where, "expected a map with id and name");
      ClassSpec spec;
      long long id = 0;
      if (!e["id"] || !e["id"].IsScalar() || !YAML::convert<long long>::decode(e["id"], id) ||
          id < std::numeric_limits<std::int32_t>::min() ||
          id > std::numeric_limits<std::int32_t>::max()) {
        return TableError(where + ".id", "expected a 32-bit integer");
      }
      spec.cls.id = static_cast<std::int32_t>(id);
      if (!e["name"] || !e["name"].IsScalar() || e["name"].Scalar().empty()) {
        return TableError(where + ".name", "expected a non-empty string");
      }
      spec.cls.name = e["name"].Scalar();
      if (!ids.insert(spec.cls.id).second) {
        return TableError(where, absl::StrCat("duplicate id ", spec.cls.id));
      }
      if (!names.insert(absl::AsciiStrToLower(spec.cls.name)).second) {
        return TableError(where, absl::StrCat("duplicate name '", spec.cls.name, "'"));
      }
      if (const YAML::Node t = e["traversable"]) {
        bool b = false;
        if (!t.IsScalar() || !YAML::convert<bool>::decode(t, b)) {
          return TableError(where + ".traversable", "expected true or false");
        }
        spec.cls.traversable = b;
      } else {
        spec.cls.traversable = absl::AsciiStrToLower(spec.cls.name) == "free";
      }
      if (const YAML::Node r = e["radius"]) {
        double v = 0;
        if (!r.IsScalar() || !YAML::convert<double>::decode(r, v) || !std::isfinite(v) || v < 0) {
          return TableError(where + ".radius", "expected a finite number >= 0");
        }
        spec.radius = v;
      }
      if (const YAML::Node c = e["color"]) {
        if (!c.IsSequence() || c.size() != 3) {
          return TableError(where + ".color", "expected [r, g, b]");
        }
        Rgb rgb{};
        for (std::size_t k = 0; k < 3; ++k) {
          int v = -1;
          if (!c[k].IsScalar() || !YAML::convert<int>::decode(c[k], v) || v < 0 || v > 255) {
            return TableError(where + ".color", "components must be integers in 0..255");
          }
          rgb[k] = static_cast<std::uint8_t>(v);
        }
        spec.color = rgb;
      }
      table.specs.push_back(std::move(spec));
    }
    return table;
  } catch (const std::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat("class table: invalid YAML: ", e.what()));
  }
}

namespace {
bool IsReservedName(const std::string& name) {
  const std::string lower = absl::AsciiStrToLower(name);
  return lower == "free" || lower == "null" || lower == "unknown";
}
}  // namespace

bool ImportClasses::IsSemantic(std::int32_t id) const { return semantic_ids.contains(id); }

ImportClasses MakeImportClasses(const std::vector<SemanticClass>& table) {
  ImportClasses out;
  absl::flat_hash_set<std::int32_t> taken;
  for (const SemanticClass& c : table) taken.insert(c.id);
  const char* const names[3] = {"free", "null", "unknown"};
  std::int32_t* const ids[3] = {&out.free_id, &out.null_id, &out.unknown_id};
  std::int32_t next = 0;
  for (int k = 0; k < 3; ++k) {
    const SemanticClass* found = nullptr;
    for (const SemanticClass& c : table) {
      if (absl::AsciiStrToLower(c.name) == names[k]) found = &c;
    }
    if (found) {
      out.classes.push_back(*found);
    } else {
      while (taken.contains(next)) ++next;
      taken.insert(next);
      out.classes.push_back({next, names[k], k == 0, 0, Reserved::kNone});
    }
    *ids[k] = out.classes.back().id;
  }
  for (const SemanticClass& c : table) {
    if (IsReservedName(c.name)) continue;
    out.classes.push_back(c);
    out.semantic_ids.insert(c.id);
  }
  return out;
}

std::optional<std::int32_t> MatchColor(const std::vector<PaletteEntry>& palette, Rgb color,
                                       double tolerance) {
  std::optional<std::int32_t> best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (const PaletteEntry& p : palette) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = static_cast<double>(p.color[k]) - color[k];
      d2 += d * d;
    }
    if (d2 == 0) return p.class_id;
    if (d2 < best_d2) {
      best_d2 = d2;
      best = p.class_id;
    }
  }
  if (best && tolerance > 0 && best_d2 <= tolerance * tolerance) return best;
  return std::nullopt;
}

}  // namespace ltlcg::map
