// `ltlcg map info MAP [--safety-margin M] [--json]` and
// `ltlcg map convert MAP -o OUT.json [--classes CLASSES.yaml] [--z-ground Z] [--z-ceiling Z]
//   [--resolution R] [--color-tolerance T]`.
// MAP is any format LoadMapFile reads (.json, ROS .yaml, OctoMap .bt/.ot). `info` prints the
// grid's size, classes, propositions, distinct label sets and safe cells, with the time each
// step took; `convert` writes the canonical map interchange JSON (the octree flags choose the
// projection band, output resolution and colour palette for .bt/.ot inputs).
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>

#include "client/ltlcg/args.h"
#include "client/ltlcg/command_registry.h"
#include "core/map/labels.h"
#include "core/map/load.h"
#include "core/map/map_json.h"
#include "core/map/safety.h"
#include "core/plan/grid_graph.h"
#include "core/plan/safe_components.h"
#include "nlohmann/json.hpp"

namespace ltlcg::cli {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Octree import flags shared by both commands; nullopt + message on bad input.
absl::StatusOr<map::OctomapImportOptions> ImportOptions(const Args& args) {
  map::OctomapImportOptions o;
  auto zg = args.GetDouble("z-ground", o.projection.z_ground);
  if (!zg.ok()) return zg.status();
  auto zc = args.GetDouble("z-ceiling", o.projection.z_ceiling);
  if (!zc.ok()) return zc.status();
  o.projection.z_ground = *zg;
  o.projection.z_ceiling = *zc;
  if (args.Has("resolution")) {
    auto r = args.GetDouble("resolution", 0);
    if (!r.ok()) return r.status();
    o.projection.resolution = *r;
  }
  if (auto path = args.Get("classes")) {
    auto text = map::ReadFileBytes(*path, 1 << 20);
    if (!text.ok()) return text.status();
    auto table = map::ParseClassTableYaml(*text);
    if (!table.ok()) return table.status();
    o.classes = *std::move(table);
  }
  if (args.Has("color-tolerance")) {
    auto t = args.GetDouble("color-tolerance", 0);
    if (!t.ok()) return t.status();
    o.classes.color_tolerance = *t;
  }
  if (absl::Status s = map::ValidateProjectionOptions(o.projection); !s.ok()) return s;
  return o;
}

const std::set<std::string> kImportFlags = {"z-ground", "z-ceiling", "resolution", "classes",
                                            "color-tolerance"};

int Info(const std::vector<std::string>& argv) {
  constexpr const char* kUsage =
      "ltlcg map info MAP [--safety-margin M] [--json] [--classes FILE] [--z-ground Z] "
      "[--z-ceiling Z] [--resolution R] [--color-tolerance T]";
  std::set<std::string> flags = kImportFlags;
  flags.insert("safety-margin");
  auto args = Args::Parse(argv, flags, {"json"});
  if (!args.ok() || args->positional().size() != 1) {
    std::cerr << "ltlcg map info: " << (args.ok() ? "expected one MAP" : args.status().message())
              << "\nusage: " << kUsage << "\n";
    return kExitBadInput;
  }
  auto margin = args->GetDouble("safety-margin", 0);
  if (!margin.ok() || !map::ValidateSafetyMargin(*margin).ok()) {
    std::cerr << "ltlcg map info: --safety-margin must be a finite number >= 0\n";
    return kExitBadInput;
  }
  auto options = ImportOptions(*args);
  if (!options.ok()) {
    std::cerr << "ltlcg map info: " << options.status().message() << "\n";
    return kExitBadInput;
  }
  auto t0 = std::chrono::steady_clock::now();
  auto grid = map::LoadMapFile(args->positional()[0], *options);
  const double load_ms = MsSince(t0);
  if (!grid.ok()) {
    std::cerr << "ltlcg map info: " << grid.status().message() << "\n";
    return kExitBadInput;
  }
  t0 = std::chrono::steady_clock::now();
  auto labels = map::ComputeLabels(*grid);
  const double labels_ms = MsSince(t0);
  if (!labels.ok()) {
    std::cerr << "ltlcg map info: " << labels.status().message() << "\n";
    return kExitFailure;
  }
  t0 = std::chrono::steady_clock::now();
  const auto safe = map::ComputeSafeCells(*grid, *margin);
  const double safety_ms = MsSince(t0);
  // The components the planner will see (a robot never leaves the one it starts in).
  t0 = std::chrono::steady_clock::now();
  auto graph = plan::GridGraph::Create(grid->width(), grid->height(), safe);
  if (!graph.ok()) {
    std::cerr << "ltlcg map info: " << graph.status().message() << "\n";
    return kExitBadInput;
  }
  const plan::SafeComponents components = plan::ComputeSafeComponents(*graph, labels->cell_label);
  const double components_ms = MsSince(t0);

  std::map<std::int32_t, std::int64_t> counts;
  for (std::int32_t id : grid->cells()) ++counts[id];
  std::int64_t safe_cells = 0;
  for (std::uint8_t s : safe) safe_cells += s;

  nlohmann::ordered_json out;
  out["width"] = grid->width();
  out["height"] = grid->height();
  out["resolution"] = grid->resolution();
  out["origin"] = {{"x", grid->origin_x()}, {"y", grid->origin_y()}};
  out["classes"] = nlohmann::ordered_json::array();
  for (const auto& c : grid->classes()) {
    out["classes"].push_back({{"id", c.id},
                              {"name", c.name},
                              {"traversable", c.traversable},
                              {"radius", c.radius},
                              {"cells", counts[c.id]}});
  }
  out["objects"] = grid->objects().size();
  out["propositions"] = grid->Propositions();
  out["label_sets"] = labels->label_sets.size();
  out["safety_margin"] = *margin;
  out["safe_cells"] = safe_cells;
  out["safe_components"] = components.num_components();
  out["largest_component_cells"] = components.largest_component_cells;
  out["timings"] = {{"load_ms", load_ms},
                    {"labels_ms", labels_ms},
                    {"safety_ms", safety_ms},
                    {"components_ms", components_ms}};
  if (args->Has("json")) {
    std::cout << out.dump() << "\n";
    return kExitOk;
  }
  std::cout << grid->width() << " x " << grid->height() << " cells, resolution "
            << grid->resolution() << " m, origin (" << grid->origin_x() << ", " << grid->origin_y()
            << ")\nclasses:\n";
  for (const auto& c : grid->classes()) {
    std::cout << "  " << c.id << " " << c.name << (c.traversable ? " traversable" : "")
              << " radius " << c.radius << " m, " << counts[c.id] << " cells\n";
  }
  std::cout << "objects: " << grid->objects().size() << "\npropositions:";
  for (const auto& p : grid->Propositions()) std::cout << " " << p;
  std::cout << "\ndistinct label sets: " << labels->label_sets.size() << "\nsafe cells (margin "
            << *margin << " m): " << safe_cells << " in " << components.num_components()
            << " components, largest " << components.largest_component_cells << "\ntimings: load "
            << load_ms << " ms, labels " << labels_ms << " ms, safety " << safety_ms
            << " ms, components " << components_ms << " ms\n";
  return kExitOk;
}

int Convert(const std::vector<std::string>& argv) {
  constexpr const char* kUsage =
      "ltlcg map convert MAP -o OUT.json [--classes FILE] [--z-ground Z] [--z-ceiling Z] "
      "[--resolution R] [--color-tolerance T]";
  // Accept "-o" as the short form of "--out".
  std::vector<std::string> rewritten;
  for (const auto& a : argv) rewritten.push_back(a == "-o" ? "--out" : a);
  std::set<std::string> flags = kImportFlags;
  flags.insert("out");
  auto args = Args::Parse(rewritten, flags);
  if (!args.ok() || args->positional().size() != 1 || !args->Get("out")) {
    std::cerr << "ltlcg map convert: "
              << (args.ok() ? "expected one MAP and -o OUT.json" : args.status().message())
              << "\nusage: " << kUsage << "\n";
    return kExitBadInput;
  }
  auto options = ImportOptions(*args);
  if (!options.ok()) {
    std::cerr << "ltlcg map convert: " << options.status().message() << "\n";
    return kExitBadInput;
  }
  auto grid = map::LoadMapFile(args->positional()[0], *options);
  if (!grid.ok()) {
    std::cerr << "ltlcg map convert: " << grid.status().message() << "\n";
    return kExitBadInput;
  }
  const std::string path = *args->Get("out");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << map::MapToJson(*grid) << "\n";
  if (!out.flush()) {
    std::cerr << "ltlcg map convert: cannot write " << path << "\n";
    return kExitFailure;
  }
  std::cout << "wrote " << path << " (" << grid->width() << " x " << grid->height() << " cells)\n";
  return kExitOk;
}

Registration info_reg("map info", "summarise a map file (classes, labels, safe cells)", Info);
Registration convert_reg("map convert", "convert a ROS/OctoMap/JSON map to the map JSON", Convert);

}  // namespace
}  // namespace ltlcg::cli
