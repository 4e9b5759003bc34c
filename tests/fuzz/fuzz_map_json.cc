// libFuzzer target for the map interchange JSON. Any input must parse to a valid grid or give
// an error, never crash; a parsed grid must write canonically and read back to the same bytes;
// labels and safe cells must be computable and consistent (label ids in range, label 0 empty,
// safe cells traversable). Any violation aborts.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/map/labels.h"
#include "core/map/map_json.h"
#include "core/map/safety.h"

namespace {

[[noreturn]] void Fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "%s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ltlcg::map;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  MapLimits limits;
  limits.max_cells = 1 << 14;  // keep each run fast; the limit check itself is exercised
  limits.max_classes = 64;
  limits.max_objects = 64;
  auto grid = ParseMapJson(input, limits);
  if (!grid.ok()) {
    if (grid.status().message().empty()) Fail("error without a message", std::string(input));
    return 0;
  }
  const std::string json = MapToJson(*grid);
  auto back = ParseMapJson(json, limits);
  if (!back.ok()) Fail("canonical JSON does not parse", json + "\n" + back.status().ToString());
  if (MapToJson(*back) != json) Fail("canonical JSON is not stable", json);
  auto labels = ComputeLabels(*grid);
  if (!labels.ok()) Fail("labels failed", labels.status().ToString());
  if (labels->label_sets.empty() || !labels->label_sets[0].empty()) Fail("label 0 not {}", json);
  if (labels->cell_label.size() != static_cast<std::size_t>(grid->num_cells())) {
    Fail("label map size", json);
  }
  for (std::uint32_t l : labels->cell_label) {
    if (l >= labels->label_sets.size()) Fail("label id out of range", json);
  }
  for (double margin : {0.0, grid->resolution() * 1.5}) {
    const auto safe = ComputeSafeCells(*grid, margin);
    for (std::int64_t i = 0; i < grid->num_cells(); ++i) {
      if (safe[static_cast<std::size_t>(i)] && !grid->Traversable(grid->CellOf(i))) {
        Fail("safe cell not traversable", json);
      }
    }
  }
  return 0;
}
