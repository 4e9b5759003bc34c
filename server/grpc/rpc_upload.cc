// UploadMap, UploadMapStream, StreamPointCloud: every source ends as a validated SemanticGrid,
// prepared once (labels, safe cells) and published into the session durably.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "core/map/class_table.h"
#include "core/map/map_json.h"
#include "core/map/octomap_import.h"
#include "core/map/projection.h"
#include "core/map/semantic_octree.h"
#include "server/grpc/convert.h"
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

// Prepares `grid` and publishes it into the session; fills the response.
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

grpc::Status CheckMargin(double margin) {
  if (!std::isfinite(margin) || margin < 0) {
    return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                        "safety_margin_m must be a finite number >= 0");
  }
  return grpc::Status::OK;
}

// core/map reports a map over --max_map_cells as INVALID_ARGUMENT ("... over the limit of N");
// the service contract calls limits RESOURCE_EXHAUSTED.
absl::StatusOr<map::SemanticGrid> LimitsAsResourceExhausted(
    absl::StatusOr<map::SemanticGrid> grid) {
  if (!grid.ok() && grid.status().code() == absl::StatusCode::kInvalidArgument &&
      absl::StrContains(grid.status().message(), "over the limit")) {
    return absl::ResourceExhaustedError(grid.status().message());
  }
  return grid;
}

// The proto's projection band; both bounds 0 (unset) keep core's defaults (0.1 m, 2.0 m).
map::ProjectionOptions ProjectionFromProto(const pb::ProjectionOptions& p) {
  map::ProjectionOptions o;
  if (p.z_ground() != 0 || p.z_ceiling() != 0) {
    o.z_ground = p.z_ground();
    o.z_ceiling = p.z_ceiling();
  }
  if (p.resolution() > 0) o.resolution = p.resolution();
  return o;
}

// Class table + palette of a 3D upload. Palette ids without a class get a class "class_<id>"
// (occupied); a class may carry one colour (the first palette entry naming it).
absl::StatusOr<map::ClassTable> ClassesFromProto(const pb::ProjectionOptions& p) {
  map::ClassTable table;
  for (const auto& c : p.classes()) {
    map::ClassSpec spec;
    spec.cls.id = c.id();
    spec.cls.name = c.name();
    spec.cls.traversable = c.traversable();
    if (c.radius() > 0) spec.radius = c.radius();
    table.specs.push_back(spec);
  }
  for (const auto& e : p.palette()) {
    if (e.r() > 255 || e.g() > 255 || e.b() > 255) {
      return absl::InvalidArgumentError("palette colours are 0..255");
    }
    const map::Rgb rgb{static_cast<std::uint8_t>(e.r()), static_cast<std::uint8_t>(e.g()),
                       static_cast<std::uint8_t>(e.b())};
    auto it = std::find_if(table.specs.begin(), table.specs.end(),
                           [&](const map::ClassSpec& s) { return s.cls.id == e.class_id(); });
    if (it == table.specs.end()) {
      map::ClassSpec spec;
      spec.cls.id = e.class_id();
      spec.cls.name = absl::StrCat("class_", e.class_id());
      spec.color = rgb;
      table.specs.push_back(spec);
    } else if (!it->color) {
      it->color = rgb;
    }
  }
  return table;
}

// Decodes map bytes of `format` into a grid.
absl::StatusOr<map::SemanticGrid> DecodeMap(const ServiceEnv& env, pb::MapFormat format,
                                            const std::string& data,
                                            const pb::ProjectionOptions& projection) {
  switch (format) {
    case pb::MAP_FORMAT_UNSPECIFIED:
    case pb::MAP_FORMAT_GRID_JSON:
      return LimitsAsResourceExhausted(map::ParseMapJson(data, Limits(env)));
    case pb::MAP_FORMAT_OCTOMAP_BT:
    case pb::MAP_FORMAT_OCTOMAP_OT: {
      map::OctomapImportOptions options;
      options.projection = ProjectionFromProto(projection);
      auto classes = ClassesFromProto(projection);
      if (!classes.ok()) return classes.status();
      options.classes = *classes;
      options.limits = Limits(env);
      return LimitsAsResourceExhausted(map::ImportOctomap(data, options));
    }
    default:
      return absl::InvalidArgumentError(absl::StrCat("unknown map format ", format));
  }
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
        grid = DecodeMap(*env_, format, req->grid_json(), {});
        break;
      case pb::UploadMapRequest::kOctomap:
        format = req->octomap().format();
        if (format != pb::MAP_FORMAT_OCTOMAP_BT && format != pb::MAP_FORMAT_OCTOMAP_OT) {
          return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                              "octomap.format must be MAP_FORMAT_OCTOMAP_BT or _OT");
        }
        grid = DecodeMap(*env_, format, req->octomap().data(), req->octomap().projection());
        break;
      default:
        return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                            "no map given (set grid_json or octomap)");
    }
    if (!grid.ok()) return ToGrpc(grid.status());
    return Publish(*env_, **session, std::move(*grid), req->safety_margin_m(), SourceName(format),
                   t0, resp);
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
    auto grid = DecodeMap(*env_, header.format(), data, header.projection());
    if (!grid.ok()) return ToGrpc(grid.status());
    return Publish(*env_, **session, std::move(*grid), header.safety_margin_m(),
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
    // Each stream fuses its scans into a fresh octree; the projected grid replaces the map.
    map::SemanticOctreeOptions octree_options;
    octree_options.resolution = opts.voxel_size() > 0 ? opts.voxel_size() : 0.1;
    octree_options.max_range = opts.max_range() > 0 ? opts.max_range() : -1;
    const double cell = opts.projection().resolution() > 0 ? opts.projection().resolution()
                                                           : octree_options.resolution;
    for (const auto& c : opts.projection().classes()) {
      map::SemanticClass cls;
      cls.id = c.id();
      cls.name = c.name();
      cls.traversable = c.traversable();
      cls.radius = c.radius() > 0 ? c.radius() : 1.5 * cell;
      octree_options.classes.push_back(cls);
    }
    auto octree = map::SemanticOctree::Create(octree_options);
    if (!octree.ok()) return ToGrpc(octree.status());
    // Ray casting costs O(points x range / voxel): bound the points per stream.
    const std::int64_t max_points = std::max<std::int64_t>(env_->config.max_map_cells, 1 << 20);
    std::int64_t points = 0;
    do {
      for (const auto& scan : chunk.scans()) {
        points += scan.points_size();
        if (points > max_points) {
          return grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED,
                              absl::StrCat("more than ", max_points, " points in one stream"));
        }
        std::vector<map::LabelledPoint> pts;
        pts.reserve(scan.points_size());
        for (const auto& p : scan.points()) pts.push_back({p.x(), p.y(), p.z(), p.class_id()});
        absl::Status s =
            octree->InsertScan(pts, {scan.origin().x(), scan.origin().y(), scan.origin().z()});
        if (!s.ok()) return ToGrpc(s);
      }
      if (ctx->IsCancelled()) return grpc::Status(grpc::StatusCode::CANCELLED, "client cancelled");
    } while (reader->Read(&chunk));
    if (points == 0) return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "no points");
    auto grid = LimitsAsResourceExhausted(
        octree->Project(ProjectionFromProto(opts.projection()), Limits(*env_)));
    if (!grid.ok()) return ToGrpc(grid.status());
    return Publish(*env_, **session, std::move(*grid), opts.safety_margin_m(), "point_cloud", t0,
                   resp);
  });
}

}  // namespace ltlcg::server
