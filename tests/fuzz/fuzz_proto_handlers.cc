// libFuzzer target for the service's request decoders without a running server: bytes ->
// one request proto (the wire format exactly as gRPC hands it over) -> the conversions into
// core types the handlers run (server/grpc/convert.h): map uploads (grid JSON and OctoMap with
// palette and projection), point-cloud streams (FuseScans into the session's octree, twice, and
// the projection), plan and execute tasks (formula under the size limits, start pose, options),
// translate requests.
// An accepted map is prepared and its JSON (what the session store persists) must read back to
// the same bytes; an accepted formula must respect the node limit; a resolved cell must lie in
// the map. Any violation aborts.
//
// Input: byte 0 selects the message (kinds below, modulo their count), the rest is its wire
// encoding. tests/fuzz/make_seeds.py writes the seed corpus with protoc --encode. A
// stream is fuzzed as its first message: later chunks only append data or scans, which one
// message carries just as well.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "core/map/map_json.h"
#include "core/plan/task_planner.h"
#include "google/protobuf/stubs/logging.h"
#include "octomap/OcTree.h"
#include "server/grpc/convert.h"
#include "server/grpc/point_cloud_fusion.h"

namespace {

namespace pb = ::ltlcodegen::v1;
using namespace ltlcg;

// The server's defaults for formulas; a small cell limit keeps runs fast.
constexpr int kMaxFormulaBytes = 16384;
constexpr int kMaxFormulaNodes = 2000;
constexpr int kMaxPointsPerInput = 512;
// The fusion's ray-casting budget (ltlcg-server --max_ray_voxels): small, so the fuzzer also
// reaches the refusal path.
constexpr std::int64_t kMaxRayVoxels = 2'000'000;

[[noreturn]] void Fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "%s\n%s\n", what, detail.c_str());
  std::abort();
}

map::MapLimits Limits() {
  map::MapLimits limits;
  limits.max_cells = 1 << 14;
  limits.max_classes = 64;
  limits.max_objects = 64;
  return limits;
}

// What Publish does with a decoded grid: prepare it (labels, safety margin) and persist its JSON.
void PublishChecks(absl::StatusOr<map::SemanticGrid> grid, double margin) {
  if (!grid.ok()) {
    if (grid.status().message().empty()) Fail("map error without a message", "");
    return;
  }
  if (grid->num_cells() > Limits().max_cells) Fail("grid over the cell limit", "");
  const std::string json = map::MapToJson(*grid);
  auto back = map::ParseMapJson(json, Limits());
  if (!back.ok()) Fail("accepted map does not read back", json + "\n" + back.status().ToString());
  if (map::MapToJson(*back) != json) Fail("accepted map JSON is not stable", json);
  if (!std::isfinite(margin) || margin < 0) return;  // the handler refuses it (CheckMargin)
  auto prepared = plan::PrepareMap(std::make_shared<const map::SemanticGrid>(std::move(*grid)),
                                   std::min(margin, 4.0));
  if (prepared.ok()) {
    server::SessionMap session_map;
    session_map.prepared = *prepared;
    pb::MapInfo info;
    server::FillMapInfo(session_map, &info);
  }
}

// A fixed 16 x 12 map (0.5 m cells, origin (-1, -2)) for poses.
const map::SemanticGrid& PoseGrid() {
  static const map::SemanticGrid* grid = [] {
    auto g = map::SemanticGrid::Create(16, 12, 0.5, -1, -2, {{0, "free", true, 0}},
                                       std::vector<std::int32_t>(16 * 12, 0), {});
    if (!g.ok()) std::abort();
    return new map::SemanticGrid(std::move(*g));
  }();
  return *grid;
}

void CheckPose(const pb::Pose& pose) {
  auto cell = server::ResolveCell(PoseGrid(), pose);
  if (cell.ok() && !PoseGrid().InBounds(*cell)) Fail("resolved cell outside the map", "");
  if (!cell.ok() && cell.status().code() != absl::StatusCode::kInvalidArgument) {
    Fail("pose error is not INVALID_ARGUMENT", cell.status().ToString());
  }
}

void CheckFormula(const std::string& text) {
  auto f = server::ParseFormulaWithinLimits(text, kMaxFormulaBytes, kMaxFormulaNodes);
  if (f.ok()) {
    if (f->tree_size() > kMaxFormulaNodes) Fail("formula over the node limit", text);
    if (text.size() > kMaxFormulaBytes) Fail("formula over the byte limit", text);
  } else if (f.status().code() != absl::StatusCode::kInvalidArgument &&
             f.status().code() != absl::StatusCode::kResourceExhausted) {
    Fail("formula error has an unexpected code", f.status().ToString());
  }
}

void CheckPlanOptions(const pb::PlanOptions& options) {
  server::ConnectivityFromProto(options.connectivity());
  server::ModeFromProto(options.mode());
  server::VariantFromProto(options.variant());
}

void UploadMap(const std::string& bytes) {
  pb::UploadMapRequest req;
  if (!req.ParseFromString(bytes)) return;
  switch (req.map_case()) {
    case pb::UploadMapRequest::kGridJson:
      PublishChecks(server::DecodeMap(pb::MAP_FORMAT_GRID_JSON, req.grid_json(), {}, Limits()),
                    req.safety_margin_m());
      break;
    case pb::UploadMapRequest::kOctomap:
      PublishChecks(server::DecodeMap(req.octomap().format(), req.octomap().data(),
                                      req.octomap().projection(), Limits()),
                    req.safety_margin_m());
      break;
    default:
      break;
  }
}

void UploadMapChunk(const std::string& bytes) {
  pb::UploadMapChunk chunk;
  if (!chunk.ParseFromString(bytes)) return;
  const pb::UploadMapHeader& h = chunk.header();
  PublishChecks(server::DecodeMap(h.format(), chunk.data(), h.projection(), Limits()),
                h.safety_margin_m());
}

// StreamPointCloud as the server runs it: the scans fused (FuseScans) into the session's
// octree. The chunk's scans are split into two streams: the first makes the session's octree,
// the second fuses into it (a copy; the session's must stay as it was if the stream fails).
void PointCloud(const std::string& bytes) {
  pb::PointCloudChunk chunk;
  if (!chunk.ParseFromString(bytes)) return;
  int points = 0;
  std::vector<server::Scan> scans;
  for (const auto& scan : chunk.scans()) {
    points += scan.points_size();
    scans.push_back({server::ScanPoints(scan), server::ScanOrigin(scan)});
  }
  if (points > kMaxPointsPerInput) return;  // ray casting cost; the server bounds it per stream
  const CancelToken never;
  const std::size_t half = scans.size() / 2;
  const std::vector<server::Scan> first(scans.begin(), scans.begin() + half);
  const std::vector<server::Scan> second(scans.begin() + half, scans.end());
  auto session = server::FuseScans(nullptr, chunk.options(), first, kMaxRayVoxels, never);
  if (!session.ok()) return;  // the handler ends the stream with this status
  if (!first.empty()) {
    PublishChecks(server::ProjectPointCloud(**session, chunk.options(), Limits()),
                  chunk.options().safety_margin_m());
  }
  const std::size_t nodes = (*session)->octree().size();
  const std::string before = map::MapToJson(
      server::ProjectPointCloud(**session, chunk.options(), Limits()).value_or(PoseGrid()));
  auto fused = server::FuseScans(session->get(), chunk.options(), second, kMaxRayVoxels, never);
  if ((*session)->octree().size() != nodes ||
      map::MapToJson(
          server::ProjectPointCloud(**session, chunk.options(), Limits()).value_or(PoseGrid())) !=
          before) {
    Fail("a second stream changed the session's octree in place", "");
  }
  if (!fused.ok()) return;
  PublishChecks(server::ProjectPointCloud(**fused, chunk.options(), Limits()),
                chunk.options().safety_margin_m());
}

void Plan(const std::string& bytes) {
  pb::PlanRequest req;
  if (!req.ParseFromString(bytes)) return;
  if (req.task_case() == pb::PlanRequest::kFormula) CheckFormula(req.formula());
  CheckPose(req.start());
  CheckPlanOptions(req.options());
}

void Translate(const std::string& bytes) {
  pb::TranslateRequest req;
  if (!req.ParseFromString(bytes)) return;
  if (req.has_start()) CheckPose(req.start());
  server::ModeFromProto(req.mode());
  server::VariantFromProto(req.variant());
}

void Execute(const std::string& bytes) {
  pb::ExecuteRequest req;
  if (!req.ParseFromString(bytes)) return;
  if (req.has_start()) {
    if (req.start().task_case() == pb::ExecuteStart::kFormula) CheckFormula(req.start().formula());
    CheckPlanOptions(req.start().options());
  }
  if (req.has_odometry()) {
    auto cell = server::CellAtPoint(PoseGrid(), req.odometry().x(), req.odometry().y());
    if (cell.ok() && !PoseGrid().InBounds(*cell)) Fail("odometry cell outside the map", "");
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Invalid UTF-8 in a string field fails the parse (as in the server); protobuf also logs
  // each one, which would drown the fuzzer's output.
  google::protobuf::SetLogHandler(nullptr);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  using Handler = void (*)(const std::string&);
  static constexpr Handler kKinds[] = {UploadMap, UploadMapChunk, PointCloud,
                                       Plan,      Translate,      Execute};
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  kKinds[data[0] % std::size(kKinds)](bytes);
  return 0;
}
