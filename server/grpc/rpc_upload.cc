// UploadMap, UploadMapStream, StreamPointCloud: every source ends as a validated SemanticGrid,
// prepared once (labels, safe cells) and published into the session durably.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/map/map_json.h"
#include "core/map/semantic_octree.h"
#include "server/grpc/convert.h"
#include "server/grpc/point_cloud_fusion.h"
#include "server/grpc/service.h"

namespace ltlcg::server {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

map::MapLimits Limits(const ServiceEnv& env) {
  map::MapLimits limits;
  limits.max_cells = env.config.max_map_cells;
  return limits;
}

// Prepares `grid` and publishes it into the session; fills the response. The caller holds the
// session's point_cloud().mu: map replacements and fusions of one session are serialised.
grpc::Status Publish(ServiceEnv& env, Session& session, map::SemanticGrid grid,
                     double margin_override, const std::string& source,
                     std::chrono::steady_clock::time_point t0, pb::UploadMapResponse* resp) {
  const double margin = margin_override > 0 ? margin_override : session.safety_margin();
  auto prepared =
      plan::PrepareMap(std::make_shared<const map::SemanticGrid>(std::move(grid)), margin);
  if (!prepared.ok()) return ToGrpc(prepared.status());
  const std::string json = map::MapToJson(*(*prepared)->grid);
  if (absl::Status s = env.sessions->SetMap(session, *prepared, source, json); !s.ok()) {
    return ToGrpc(s);
  }
  FillMapInfo(*session.map(), resp->mutable_map());
  resp->set_prepare_ms(MsSince(t0));
  return grpc::Status::OK;
}

// A whole new map (not a fusion): replaces the map and drops the fused octree it supersedes,
// so a later point-cloud stream cannot bring the old 3D map back.
grpc::Status PublishWholeMap(ServiceEnv& env, Session& session, map::SemanticGrid grid,
                             double margin_override, const std::string& source,
                             std::chrono::steady_clock::time_point t0,
                             pb::UploadMapResponse* resp) {
  std::lock_guard<std::mutex> lock(session.point_cloud().mu);
  grpc::Status s = Publish(env, session, std::move(grid), margin_override, source, t0, resp);
  if (s.ok()) session.point_cloud().octree.reset();
  return s;
}

grpc::Status CheckMargin(double margin) {
  if (!std::isfinite(margin) || margin < 0) {
    return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                        "safety_margin_m must be a finite number >= 0");
  }
  return grpc::Status::OK;
}

std::string SourceName(pb::MapFormat format) {
  switch (format) {
    case pb::MAP_FORMAT_OCTOMAP_BT:
      return "octomap_bt";
    case pb::MAP_FORMAT_OCTOMAP_OT:
      return "octomap_ot";
    default:
      return "grid_json";
  }
}

}  // namespace

absl::StatusOr<std::shared_ptr<const plan::PreparedMap>> PrepareGridJson(const ServiceEnv& env,
                                                                         const std::string& json,
                                                                         double safety_margin) {
  auto grid = map::ParseMapJson(json, Limits(env));
  if (!grid.ok()) return grid.status();
  return plan::PrepareMap(std::make_shared<const map::SemanticGrid>(std::move(*grid)),
                          safety_margin);
}

grpc::Status PlannerServiceImpl::UploadMap(grpc::ServerContext* ctx,
                                           const pb::UploadMapRequest* req,
                                           pb::UploadMapResponse* resp) {
  return Run(ctx, "UploadMap", [&](RpcCall& call) {
    const auto t0 = std::chrono::steady_clock::now();
    call.Note("session", req->session_id());
    auto session = env_->sessions->Get(req->session_id());
    if (!session.ok()) return ToGrpc(session.status());
    if (grpc::Status s = CheckMargin(req->safety_margin_m()); !s.ok()) return s;
    absl::StatusOr<map::SemanticGrid> grid;
    pb::MapFormat format = pb::MAP_FORMAT_GRID_JSON;
    switch (req->map_case()) {
      case pb::UploadMapRequest::kGridJson:
        grid = DecodeMap(format, req->grid_json(), {}, Limits(*env_));
        break;
      case pb::UploadMapRequest::kOctomap:
        format = req->octomap().format();
        if (format != pb::MAP_FORMAT_OCTOMAP_BT && format != pb::MAP_FORMAT_OCTOMAP_OT) {
          return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                              "octomap.format must be MAP_FORMAT_OCTOMAP_BT or _OT");
        }
        grid = DecodeMap(format, req->octomap().data(), req->octomap().projection(), Limits(*env_));
        break;
      default:
        return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                            "no map given (set grid_json or octomap)");
    }
    if (!grid.ok()) return ToGrpc(grid.status());
    return PublishWholeMap(*env_, **session, std::move(*grid), req->safety_margin_m(),
                           SourceName(format), t0, resp);
  });
}

grpc::Status PlannerServiceImpl::UploadMapStream(grpc::ServerContext* ctx,
                                                 grpc::ServerReader<pb::UploadMapChunk>* reader,
                                                 pb::UploadMapResponse* resp) {
  return Run(ctx, "UploadMapStream", [&](RpcCall& call) {
    const auto t0 = std::chrono::steady_clock::now();
    pb::UploadMapChunk chunk;
    if (!reader->Read(&chunk) || !chunk.has_header()) {
      return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                          "the first chunk must carry the header");
    }
    const pb::UploadMapHeader header = chunk.header();
    call.Note("session", header.session_id());
    auto session = env_->sessions->Get(header.session_id());
    if (!session.ok()) return ToGrpc(session.status());
    if (grpc::Status s = CheckMargin(header.safety_margin_m()); !s.ok()) return s;
    // A JSON map costs at least one byte per cell: the cell limit bounds the bytes we buffer.
    const std::uint64_t max_bytes =
        static_cast<std::uint64_t>(env_->config.max_map_cells) * 12 + (1 << 20);
    std::string data = chunk.data();
    while (reader->Read(&chunk)) {
      if (chunk.has_header()) {
        return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "header repeated in a later chunk");
      }
      data += chunk.data();
      if (data.size() > max_bytes) {
        return grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED,
                            absl::StrCat("map stream exceeds ", max_bytes, " bytes"));
      }
    }
    if (ctx->IsCancelled()) return grpc::Status(grpc::StatusCode::CANCELLED, "client cancelled");
    if (header.total_bytes() > 0 && data.size() != header.total_bytes()) {
      return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                          absl::StrCat("received ", data.size(), " bytes, header announced ",
                                       header.total_bytes()));
    }
    auto grid = DecodeMap(header.format(), data, header.projection(), Limits(*env_));
    if (!grid.ok()) return ToGrpc(grid.status());
    return PublishWholeMap(*env_, **session, std::move(*grid), header.safety_margin_m(),
                           SourceName(header.format()), t0, resp);
  });
}

grpc::Status PlannerServiceImpl::StreamPointCloud(grpc::ServerContext* ctx,
                                                  grpc::ServerReader<pb::PointCloudChunk>* reader,
                                                  pb::UploadMapResponse* resp) {
  return Run(ctx, "StreamPointCloud", [&](RpcCall& call) {
    const auto t0 = std::chrono::steady_clock::now();
    pb::PointCloudChunk chunk;
    if (!reader->Read(&chunk) || chunk.session_id().empty()) {
      return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                          "the first chunk must carry session_id and options");
    }
    call.Note("session", chunk.session_id());
    auto session = env_->sessions->Get(chunk.session_id());
    if (!session.ok()) return ToGrpc(session.status());
    const pb::PointCloudOptions opts = chunk.options();
    if (grpc::Status s = CheckMargin(opts.safety_margin_m()); !s.ok()) return s;
    // The whole stream is read first (bounded by the point limit), so the session's fusion
    // lock is held for the computation only, never while waiting on a slow client.
    // Ray casting costs O(points x range / voxel): bound the points per stream here, and the
    // voxel steps of all its rays in FuseScans (--max_ray_voxels).
    const std::int64_t max_points = std::max<std::int64_t>(env_->config.max_map_cells, 1 << 20);
    std::int64_t points = 0;
    std::vector<Scan> scans;
    bool first = true;
    do {
      if (!first && (chunk.has_options() || !chunk.session_id().empty())) {
        return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                            "session_id and options belong to the first chunk only");
      }
      first = false;
      for (const auto& scan : chunk.scans()) {
        points += scan.points_size();
        if (points > max_points) {
          return grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED,
                              absl::StrCat("more than ", max_points, " points in one stream"));
        }
        scans.push_back({ScanPoints(scan), ScanOrigin(scan)});
      }
      if (ctx->IsCancelled()) return grpc::Status(grpc::StatusCode::CANCELLED, "client cancelled");
    } while (reader->Read(&chunk));
    // Read() also ends when the client cancels: a cancelled stream fuses nothing.
    if (ctx->IsCancelled()) return grpc::Status(grpc::StatusCode::CANCELLED, "client cancelled");
    if (points == 0) return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "no points");
    call.Note("scans", absl::StrCat(scans.size()));

    FusedPointCloud& fused = (*session)->point_cloud();
    std::lock_guard<std::mutex> lock(fused.mu);
    // Only the projected map survives a restart, not the octree (session_store.h). Fusing into
    // no octree would replace a map fused before the restart with this stream's scans alone,
    // so the scans acknowledged then would vanish from it: that takes an explicit reset.
    if (fused.octree == nullptr && !opts.reset()) {
      if (auto current = (*session)->map();
          current != nullptr && current->source == "point_cloud") {
        return grpc::Status(
            grpc::StatusCode::FAILED_PRECONDITION,
            "this session's map was fused from point clouds before the server restarted, and a "
            "restart keeps the projected map but not its octree: fusing now would replace the map "
            "with this stream's scans alone. Send every scan again with options.reset = true");
      }
    }
    auto octree =
        FuseScans(fused.octree.get(), opts, scans, env_->config.max_ray_voxels, call.token());
    if (!octree.ok()) return ToGrpc(octree.status());
    auto grid = ProjectPointCloud(**octree, opts, Limits(*env_));
    if (!grid.ok()) return ToGrpc(grid.status());
    grpc::Status published = Publish(*env_, **session, std::move(*grid), opts.safety_margin_m(),
                                     "point_cloud", t0, resp);
    // Only a published fusion becomes the session's octree.
    if (published.ok()) fused.octree = std::move(*octree);
    return published;
  });
}

}  // namespace ltlcg::server
