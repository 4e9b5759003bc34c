// UploadMap, UploadMapStream, StreamPointCloud: every source ends as a validated SemanticGrid,
// prepared once (labels, safe cells) and published into the session durably.
#include <chrono>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "core/map/map_json.h"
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

// Decodes map bytes of `format` into a grid.
absl::StatusOr<map::SemanticGrid> DecodeMap(const ServiceEnv& env, pb::MapFormat format,
                                            const std::string& data,
                                            const pb::ProjectionOptions& projection) {
  (void)projection;
  switch (format) {
    case pb::MAP_FORMAT_UNSPECIFIED:
    case pb::MAP_FORMAT_GRID_JSON:
      return LimitsAsResourceExhausted(map::ParseMapJson(data, Limits(env)));
    default:
      return absl::UnimplementedError("OctoMap upload is not available in this build");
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

absl::StatusOr<std::shared_ptr<const plan::PreparedMap>> PrepareGridJson(
    const ServiceEnv& env, const std::string& json, double safety_margin) {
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
    return Publish(*env_, **session, std::move(*grid), req->safety_margin_m(),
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
    auto grid = DecodeMap(*env_, header.format(), data, header.projection());
    if (!grid.ok()) return ToGrpc(grid.status());
    return Publish(*env_, **session, std::move(*grid), header.safety_margin_m(),
                   SourceName(header.format()), t0, resp);
  });
}

grpc::Status PlannerServiceImpl::StreamPointCloud(grpc::ServerContext* ctx,
                                                  grpc::ServerReader<pb::PointCloudChunk>* reader,
                                                  pb::UploadMapResponse*) {
  return Run(ctx, "StreamPointCloud", [&](RpcCall&) {
    pb::PointCloudChunk chunk;
    while (reader->Read(&chunk)) {
    }
    return grpc::Status(grpc::StatusCode::UNIMPLEMENTED,
                        "point-cloud fusion is not available in this build");
  });
}

}  // namespace ltlcg::server
