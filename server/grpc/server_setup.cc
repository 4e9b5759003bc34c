#include "server/grpc/server_setup.h"

#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "grpcpp/resource_quota.h"
#include "grpcpp/security/server_credentials.h"
#include "grpcpp/server_builder.h"

namespace ltlcg::server {

absl::StatusOr<StartedServer> StartServer(const ServerConfig& config,
                                          std::span<grpc::Service* const> services) {
  // gRPC 1.51's internal locks are absl::Mutex, and Debian's Abseil is built without NDEBUG, so
  // each lock also records lock-order edges in a process-wide graph under a global mutex
  // (absl's debug deadlock detection). That is a debugging aid, and it costs every RPC: about
  // 5 us of server CPU per Plan call in bench_grpc (perf: absl's graphcycles samples gone, its
  // synchronization samples down by a fifth). Our own code does not use absl::Mutex.
  absl::SetMutexDeadlockDetectionMode(absl::OnDeadlockCycle::kIgnore);

  std::shared_ptr<grpc::ServerCredentials> creds;
  if (!config.tls_cert_pem.empty()) {
    grpc::SslServerCredentialsOptions ssl;
    ssl.pem_key_cert_pairs.push_back({config.tls_key_pem, config.tls_cert_pem});
    creds = grpc::SslServerCredentials(ssl);
  } else {
    creds = grpc::InsecureServerCredentials();
  }
  StartedServer started;
  grpc::ServerBuilder builder;
  builder.AddListeningPort(config.listen, creds, &started.port);
  for (grpc::Service* service : services) builder.RegisterService(service);
  builder.SetMaxReceiveMessageSize(config.max_message_bytes);
  builder.SetMaxSendMessageSize(config.max_message_bytes);
  // The sync server's thread bound (--max_threads); service.h explains the threading.
  grpc::ResourceQuota quota("ltlcg-server");
  quota.SetMaxThreads(config.max_threads);
  builder.SetResourceQuota(quota);
  // gRPC keeps at most MAX_POLLERS threads waiting for calls (default 2) and ends any thread
  // that finishes a call beyond that, spawning a new one when the waiting ones are taken. With
  // 4 Plan callers that was 1,100 to 1,300 thread starts a second. A pool kept alive across
  // calls cut Plan's p99 by 12-63 % in `ltlcg loadtest --mix plan:1` at 4, 16 and 64 clients,
  // and at 64 clients gave 21-23 % more plans a second for 20 % less server CPU per plan
  // (three interleaved runs; BENCHMARKS.md, session 22).
  builder.SetSyncServerOption(grpc::ServerBuilder::SyncServerOption::MAX_POLLERS,
                              config.max_polling_threads);
  started.server = builder.BuildAndStart();
  if (!started.server || started.port == 0) {
    return absl::UnavailableError(absl::StrCat("cannot listen on ", config.listen));
  }
  return started;
}

}  // namespace ltlcg::server
