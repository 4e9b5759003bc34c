#include "client/rpc/channel.h"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"

namespace ltlcg::client {
namespace {

absl::StatusOr<std::string> ReadWholeFile(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(what, " ", path, ": cannot open"));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

absl::StatusOr<RpcClient> RpcClient::Create(const ChannelOptions& options) {
  if (options.target.empty()) return absl::InvalidArgumentError("--target must not be empty");
  RpcClient client;
  if (!options.token_file.empty()) {
    auto token = ReadWholeFile(options.token_file, "--token_file");
    if (!token.ok()) return token.status();
    client.token_ = std::string(absl::StripAsciiWhitespace(*token));
    if (client.token_.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("--token_file ", options.token_file, " is empty"));
    }
  }
  std::shared_ptr<grpc::ChannelCredentials> creds;
  if (!options.tls_ca.empty()) {
    auto ca = ReadWholeFile(options.tls_ca, "--tls_ca");
    if (!ca.ok()) return ca.status();
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = *ca;
    creds = grpc::SslCredentials(ssl);
  } else {
    creds = grpc::InsecureChannelCredentials();
  }
  grpc::ChannelArguments args;
  // Plans of large maps and whole sessions lists can exceed the 4 MiB default.
  args.SetMaxReceiveMessageSize(64 << 20);
  if (options.private_connection) args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  if (const auto backoff = options.max_reconnect_backoff.count(); backoff > 0) {
    const int ms = static_cast<int>(std::min<std::int64_t>(backoff, 1 << 30));
    args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, ms);
    // The first wait (gRPC: 1 s) must not be longer than the longest.
    args.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS, std::min(ms, 1000));
  }
  client.channel_ = grpc::CreateCustomChannel(options.target, creds, args);
  return client;
}

std::unique_ptr<grpc::ClientContext> RpcClient::NewContext(
    std::chrono::milliseconds deadline) const {
  auto ctx = std::make_unique<grpc::ClientContext>();
  if (!token_.empty()) ctx->AddMetadata("authorization", "Bearer " + token_);
  if (deadline.count() > 0) ctx->set_deadline(std::chrono::system_clock::now() + deadline);
  return ctx;
}

absl::Status FromGrpc(const grpc::Status& status) {
  if (status.ok()) return absl::OkStatus();
  return absl::Status(static_cast<absl::StatusCode>(status.error_code()), status.error_message());
}

}  // namespace ltlcg::client
