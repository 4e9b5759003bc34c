// libFuzzer target for the point-cloud stream (StreamPointCloud): a class table, a voxel size,
// a range limit and a sequence of labelled scans, each fused into a SemanticOctree by ray
// casting, then projected to the 2D grid the session would publish. The input bytes drive every
// field, so coordinates may be NaN, infinite, huge or on the octree's edge, class ids unknown,
// class tables inconsistent. Properties (any violation aborts):
//   - a rejected scan changes nothing (same octree size, same projection);
//   - a projected grid respects the cell limit, and its map JSON (what the session store
//     writes) reads back to the same bytes.
// Input layout (FuzzedDataProvider): options first, then scans until the bytes run out.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/map/map_json.h"
#include "core/map/semantic_octree.h"
#include "octomap/OcTree.h"

namespace {

using namespace ltlcg::map;

[[noreturn]] void Fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "%s\n%s\n", what, detail.c_str());
  std::abort();
}

// Mostly coordinates on a 5 cm lattice inside a few metres (the interesting part of a scene);
// sometimes any float bit pattern (NaN, inf, huge, denormal).
float Coordinate(FuzzedDataProvider& in) {
  if (in.ConsumeIntegralInRange<int>(0, 7) != 0) {
    return static_cast<float>(in.ConsumeIntegralInRange<int>(-80, 80)) * 0.05f;
  }
  const std::uint32_t bits = in.ConsumeIntegral<std::uint32_t>();
  float f;
  static_assert(sizeof f == sizeof bits);
  __builtin_memcpy(&f, &bits, sizeof f);
  return f;
}

double Resolution(FuzzedDataProvider& in) {
  static constexpr double kChoices[] = {0.05, 0.1, 0.25, 0.5, 1.0, 0.0, -1.0, NAN, 1e-5, 2e3};
  return kChoices[in.ConsumeIntegralInRange<std::size_t>(0, std::size(kChoices) - 1)];
}

std::vector<SemanticClass> Classes(FuzzedDataProvider& in) {
  static const char* const kNames[] = {"chair", "table", "null", "free", "unknown", "sofa", ""};
  std::vector<SemanticClass> classes;
  const int n = in.ConsumeIntegralInRange<int>(0, 4);
  for (int i = 0; i < n; ++i) {
    SemanticClass c;
    c.id = in.ConsumeIntegralInRange<std::int32_t>(-1, 6);
    c.name = kNames[in.ConsumeIntegralInRange<std::size_t>(0, std::size(kNames) - 1)];
    c.traversable = in.ConsumeBool();
    c.radius = in.ConsumeIntegralInRange<int>(0, 8) * 0.25;
    classes.push_back(c);
  }
  return classes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  SemanticOctreeOptions options;
  options.resolution = Resolution(in);
  options.classes = Classes(in);
  options.max_range = in.ConsumeIntegralInRange<int>(-1, 8);  // -1, 0 = unlimited (OctoMap)
  options.max_points_per_scan = in.ConsumeIntegralInRange<int>(1, 64);
  // The product's default budget (2 x 10^8 voxel steps a scan) is seconds of ray casting by
  // design, and under ASan a voxel step costs microseconds: two rays of a kilometre at 5 cm
  // voxels took 0.8 s, and a run of such scans 13 s on a loaded host (a libFuzzer timeout,
  // session 21). 2^14 a scan, and about 2^15 in all (below), keep a run in milliseconds and
  // still let long rays hit the budget. Fixed values, so the seeds' bytes keep their meaning.
  options.max_ray_voxels_per_scan = std::int64_t{1} << 14;
  constexpr std::int64_t kMaxRunVoxels = std::int64_t{1} << 15;
  ProjectionOptions projection;
  if (in.ConsumeBool()) {
    projection.z_ground = Coordinate(in);
    projection.z_ceiling = Coordinate(in);
  }
  if (in.ConsumeBool()) projection.resolution = Resolution(in);
  MapLimits limits;
  limits.max_cells = 1 << 14;  // keep each run fast; the limit check itself is exercised

  auto octree = SemanticOctree::Create(options);
  if (!octree.ok()) return 0;

  // Each scan: origin, point count, points. Ray casting is O(points x range / voxel): the
  // points in all, the voxel steps per scan and those in all are bounded to keep one run in
  // milliseconds.
  int total_points = 0;
  std::int64_t total_voxels = 0;
  while (in.remaining_bytes() > 0 && total_points < 256 && total_voxels < kMaxRunVoxels) {
    const std::array<double, 3> origin{Coordinate(in), Coordinate(in), Coordinate(in)};
    const int n = in.ConsumeIntegralInRange<int>(0, 70);
    std::vector<LabelledPoint> points;
    for (int i = 0; i < n && in.remaining_bytes() > 0; ++i) {
      LabelledPoint p;
      p.x = Coordinate(in);
      p.y = Coordinate(in);
      p.z = Coordinate(in);
      p.class_id = in.ConsumeIntegralInRange<std::int32_t>(-1, 6);
      points.push_back(p);
    }
    total_points += static_cast<int>(points.size());
    total_voxels += std::min(RayCastVoxels(points, origin, options.resolution, options.max_range),
                             options.max_ray_voxels_per_scan);
    const std::size_t nodes_before = octree->octree().size();
    const auto grid_before = octree->Project(projection, limits);
    const absl::Status s = octree->InsertScan(points, origin);
    if (!s.ok()) {
      if (s.message().empty()) Fail("error without a message", "");
      if (octree->octree().size() != nodes_before) Fail("rejected scan changed the octree", "");
      const auto grid_after = octree->Project(projection, limits);
      if (grid_before.ok() != grid_after.ok() ||
          (grid_before.ok() && MapToJson(*grid_before) != MapToJson(*grid_after))) {
        Fail("rejected scan changed the projection", std::string(s.message()));
      }
    }
  }

  auto grid = octree->Project(projection, limits);
  if (!grid.ok()) {
    if (grid.status().message().empty()) Fail("projection error without a message", "");
    return 0;
  }
  if (grid->num_cells() > limits.max_cells) Fail("grid over the cell limit", "");
  const std::string json = MapToJson(*grid);
  auto back = ParseMapJson(json, limits);
  if (!back.ok()) Fail("projected map does not read back", json + "\n" + back.status().ToString());
  if (MapToJson(*back) != json) Fail("projected map JSON is not stable", json);
  return 0;
}
