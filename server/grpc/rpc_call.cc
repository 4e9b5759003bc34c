#include "server/grpc/rpc_call.h"
#include "absl/strings/string_view.h"

#include <atomic>
#include <cstdio>
#include <mutex>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "google/rpc/status.pb.h"
#include "ltlcodegen/v1/planner.pb.h"
#include "nlohmann/json.hpp"
#include "server/grpc/cancel_watcher.h"
#include "server/grpc/metrics.h"

namespace ltlcg::server {
namespace {

std::string JsonString(absl::string_view s) {
  return nlohmann::json(std::string(s))
      .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string NewRequestId() {
  static std::atomic<std::uint64_t> counter{0};
  static const std::uint64_t boot = static_cast<std::uint64_t>(absl::ToUnixNanos(absl::Now()));
  return absl::StrFormat("%08x-%06x", static_cast<std::uint32_t>(boot >> 16),
                         counter.fetch_add(1) & 0xffffff);
}

}  // namespace

grpc::Status ToGrpc(const absl::Status& status) {
  if (status.ok()) return grpc::Status::OK;
  return grpc::Status(static_cast<grpc::StatusCode>(status.code()), std::string(status.message()));
}

grpc::Status InfeasibleStatus(const std::string& diagnosis, const std::string& formula) {
  ltlcodegen::v1::PlanDiagnosis detail;
  detail.set_diagnosis(diagnosis);
  detail.set_formula(formula);
  google::rpc::Status rich;
  rich.set_code(grpc::StatusCode::FAILED_PRECONDITION);
  rich.set_message(absl::StrCat("infeasible: ", diagnosis));
  rich.add_details()->PackFrom(detail);
  return grpc::Status(grpc::StatusCode::FAILED_PRECONDITION, rich.message(),
                      rich.SerializeAsString());
}

bool BearerMatches(absl::string_view header, absl::string_view token) {
  constexpr absl::string_view kPrefix = "Bearer ";
  if (header.size() != kPrefix.size() + token.size()) return false;
  // Length is not secret (the token file's length); the bytes are compared in constant time.
  unsigned char diff = 0;
  for (std::size_t i = 0; i < kPrefix.size(); ++i) diff |= header[i] ^ kPrefix[i];
  for (std::size_t i = 0; i < token.size(); ++i) diff |= header[kPrefix.size() + i] ^ token[i];
  return diff == 0;
}

std::string LogField(absl::string_view key, absl::string_view value) {
  return absl::StrCat(",", JsonString(key), ":", JsonString(value));
}
std::string LogField(absl::string_view key, std::int64_t value) {
  return absl::StrCat(",", JsonString(key), ":", value);
}
std::string LogField(absl::string_view key, bool value) {
  return absl::StrCat(",", JsonString(key), ":", value ? "true" : "false");
}

void LogJson(absl::string_view level, absl::string_view message, absl::string_view extra) {
  static std::mutex mu;
  std::string line = absl::StrCat(
      "{\"ts\":",
      JsonString(absl::FormatTime(absl::RFC3339_full, absl::Now(), absl::UTCTimeZone())),
      ",\"level\":", JsonString(level), ",\"msg\":", JsonString(message), extra, "}\n");
  std::lock_guard<std::mutex> lock(mu);
  std::fwrite(line.data(), 1, line.size(), stderr);
  std::fflush(stderr);
}

RpcCall::RpcCall(grpc::ServerContext* ctx, absl::string_view method, Metrics* metrics,
                 CancelWatcher* watcher, const std::string* auth_token)
    : ctx_(ctx),
      method_(method),
      metrics_(metrics),
      watcher_(watcher),
      auth_token_(auth_token),
      start_(std::chrono::steady_clock::now()) {
  // A client-supplied id (x-request-id) is kept so logs join across services.
  const auto& md = ctx->client_metadata();
  if (auto it = md.find("x-request-id"); it != md.end() && it->second.size() <= 64) {
    request_id_ = std::string(it->second.data(), it->second.size());
  } else {
    request_id_ = NewRequestId();
  }
  ctx->AddInitialMetadata("x-request-id", request_id_);
}

RpcCall::~RpcCall() {
  if (registered_) watcher_->Unregister(ctx_);
  if (!finished_) Finish(grpc::Status(grpc::StatusCode::INTERNAL, "handler did not finish"));
}

grpc::Status RpcCall::Authorize() const {
  if (auth_token_ == nullptr || auth_token_->empty()) return grpc::Status::OK;
  const auto& md = ctx_->client_metadata();
  auto it = md.find("authorization");
  if (it == md.end()) {
    return grpc::Status(grpc::StatusCode::UNAUTHENTICATED,
                        "missing 'authorization: Bearer <token>' metadata");
  }
  if (!BearerMatches(absl::string_view(it->second.data(), it->second.size()), *auth_token_)) {
    return grpc::Status(grpc::StatusCode::UNAUTHENTICATED, "invalid bearer token");
  }
  return grpc::Status::OK;
}

const CancelToken& RpcCall::token() {
  if (!registered_) {
    token_ = watcher_->Register(ctx_);
    registered_ = true;
  }
  return token_;
}

void RpcCall::Note(absl::string_view key, absl::string_view value) {
  absl::StrAppend(&notes_, LogField(key, value));
}

grpc::Status RpcCall::Finish(grpc::Status status) {
  if (finished_) return status;
  finished_ = true;
  // A kernel that stopped because its call was cancelled reports why, whatever it said. While
  // the server shuts down, the cancel is almost always its own (the grace period ended: the watcher
  // cancelled the tokens, gRPC the calls), and the client gets UNAVAILABLE, which says "try again,
  // here once the server is back or elsewhere" (a client that cancelled itself no longer listens).
  // Otherwise the client went away. Only a failed call asks IsCancelled(): in the sync server it
  // polls the call's completion queue (cancel_watcher.h), which cost every successful call
  // 10 to 50 us of server CPU (GetSession, measured side by side).
  // Asked once: each IsCancelled() is a poll.
  const bool client_cancelled = !status.ok() &&
                                status.error_code() != grpc::StatusCode::DEADLINE_EXCEEDED &&
                                ctx_->IsCancelled();
  if (client_cancelled || status.error_code() == grpc::StatusCode::CANCELLED) {
    if (watcher_ != nullptr && watcher_->shutting_down()) {
      status = grpc::Status(grpc::StatusCode::UNAVAILABLE,
                            "the server is shutting down and its grace period ended");
    } else if (client_cancelled) {
      status = grpc::Status(grpc::StatusCode::CANCELLED, "cancelled by the client");
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string code =
      absl::StatusCodeToString(static_cast<absl::StatusCode>(status.error_code()));
  if (metrics_ != nullptr) metrics_->RecordRequest(method_, code, seconds);
  std::string fields =
      absl::StrCat(LogField("request_id", request_id_), LogField("method", method_),
                   LogField("code", code), absl::StrFormat(",\"latency_ms\":%.3f", seconds * 1000),
                   LogField("peer", ctx_->peer()), notes_);
  if (!status.ok()) absl::StrAppend(&fields, LogField("error", status.error_message()));
  LogJson(status.ok() ? "info" : "warn", "rpc", fields);
  return status;
}

}  // namespace ltlcg::server
