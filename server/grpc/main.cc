// ltlcg-server: the LTLCodeGen planning service (ltlcodegen.v1.PlannerService) with server
// reflection, grpc.health.v1.Health, Prometheus metrics and durable sessions.
//
// Start-up prints "listening on HOST:PORT" (gRPC), "metrics listening on HOST:PORT" and
// "health listening on HOST:PORT" (--health_listen) on stdout once each endpoint accepts
// connections. SIGTERM / SIGINT: health turns NOT_SERVING, the server stops accepting calls,
// in-flight calls get --shutdown_grace to finish (then they are cancelled), except Execute
// streams, which end at their robot's next odometry with UNAVAILABLE so that it resumes the task
// on the next server; sessions are flushed, exit 0.
#include <signal.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "absl/time/clock.h"
#include "core/llm/openai_backend.h"
#include "core/plan/memory_policy.h"
#include "core/translate/prompt_library.h"
#include "core/translate/translator.h"
#include "grpcpp/ext/proto_server_reflection_plugin.h"
#include "grpcpp/grpcpp.h"
#include "server/grpc/cancel_watcher.h"
#include "server/grpc/config.h"
#include "server/grpc/health_service.h"
#include "server/grpc/metrics.h"
#include "server/grpc/rpc_call.h"
#include "server/grpc/server_setup.h"
#include "server/grpc/service.h"
#include "server/grpc/session_store.h"

namespace ltlcg::server {
namespace {

void Info(absl::string_view msg, absl::string_view extra = "") { LogJson("info", msg, extra); }
void Error(absl::string_view msg) { LogJson("error", msg, ""); }

// "listening on" uses a host clients can dial: 0.0.0.0 / [::] become 127.0.0.1.
std::string DialHost(const std::string& listen) {
  auto colon = listen.rfind(':');
  std::string host = colon == std::string::npos ? listen : listen.substr(0, colon);
  if (host.empty() || host == "0.0.0.0" || host == "[::]" || host == "::") return "127.0.0.1";
  return host;
}

// Sets up the translator, or says why there is none.
void SetUpLlm(ServiceEnv& env, const std::shared_ptr<Metrics>& metrics) {
  if (env.config.llm_url.empty()) {
    env.llm_unavailable =
        "no LLM configured: start ltlcg-server with --llm_url (or $LTLCG_LLM_URL) to translate "
        "instructions; formulas can be planned without one";
    return;
  }
  std::string dir = env.config.prompt_dir;
  if (dir.empty()) {
    auto found = translate::FindPromptDir();
    if (!found.ok()) {
      env.llm_unavailable = absl::StrCat("no prompt directory: ", found.status().message());
      return;
    }
    dir = *found;
  }
  auto prompts = translate::PromptLibrary::LoadDir(dir);
  if (!prompts.ok()) {
    env.llm_unavailable = absl::StrCat("prompts failed to load: ", prompts.status().message());
    return;
  }
  llm::OpenAiConfig cfg = env.config.llm;
  cfg.observer = metrics;
  auto backend = llm::CreateOpenAiBackend(cfg);
  if (!backend.ok()) {
    env.llm_unavailable = absl::StrCat("LLM backend: ", backend.status().message());
    return;
  }
  translate::TranslatorOptions options;
  // --translate_retries counts retries (the paper's "three retries"): calls = 1 + retries.
  options.max_attempts = env.config.translate_retries + 1;
  options.max_instruction_bytes = static_cast<std::size_t>(env.config.max_instruction_bytes);
  env.translator = std::make_shared<translate::Translator>(
      std::shared_ptr<llm::LlmBackend>(std::move(*backend)), *prompts, options);
  Info("llm",
       absl::StrCat(LogField("url", llm::ChatCompletionsUrl(cfg)), LogField("model", cfg.model),
                    LogField("prompts", (*prompts)->version())));
}

int Main(int argc, char** argv) {
  // Block the shutdown signals in every thread; the main thread takes them with sigwait.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  signal(SIGPIPE, SIG_IGN);
  plan::KeepFreedMemoryMapped();  // every Plan reuses the scratch memory of the last

  auto config = LoadConfig(argc, argv);
  if (!config.ok()) {
    std::fprintf(stderr, "ltlcg-server: %s\n", std::string(config.status().message()).c_str());
    return 2;
  }
  ServiceEnv env;
  env.config = *config;

  auto metrics = std::make_shared<Metrics>();
  env.metrics = metrics.get();
  int metrics_port = -1;
  if (!env.config.metrics_listen.empty()) {
    std::string error;
    int port = metrics->Serve(env.config.metrics_listen, &error);
    if (port < 0) {
      std::fprintf(stderr, "ltlcg-server: --metrics_listen %s: %s\n",
                   env.config.metrics_listen.c_str(), error.c_str());
      return 2;
    }
    metrics_port = port;
  }

  SessionStoreOptions store_options;
  store_options.dir = env.config.session_dir;
  store_options.ttl = env.config.session_ttl;
  store_options.max_sessions = env.config.max_sessions;
  store_options.max_total_cells = env.config.max_total_cells;
  store_options.on_automaton_lookup = [m = metrics.get()](bool hit) {
    m->RecordAutomatonLookup(hit);
  };
  SessionStore store(store_options);
  store.set_size_observer([m = metrics.get()](std::size_t n) { m->SetLiveSessions(n); });
  std::vector<std::string> problems;
  absl::Status loaded = store.Load(
      [&env](const std::string& json, double margin) { return PrepareGridJson(env, json, margin); },
      &problems);
  if (!loaded.ok()) {
    std::fprintf(stderr, "ltlcg-server: %s\n", std::string(loaded.message()).c_str());
    return 2;
  }
  for (const auto& p : problems) LogJson("warn", "session record skipped", LogField("problem", p));
  if (!env.config.session_dir.empty()) {
    Info("sessions loaded", absl::StrCat(LogField("count", static_cast<std::int64_t>(store.size())),
                                         LogField("dir", env.config.session_dir)));
  }
  env.sessions = &store;
  CancelWatcher watcher;
  env.cancels = &watcher;
  SetUpLlm(env, metrics);
  if (!env.translator)
    LogJson("warn", "translation disabled", LogField("reason", env.llm_unavailable));

  PlannerServiceImpl planner(&env);
  HealthService health;
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::Service* const services[] = {&planner, &health};
  auto started = StartServer(env.config, services);
  if (!started.ok()) {
    std::fprintf(stderr, "ltlcg-server: %s\n", std::string(started.status().message()).c_str());
    return 2;
  }
  std::unique_ptr<grpc::Server> server = std::move(started->server);
  const int port = started->port;
  // Probes that cannot use TLS (Docker's HEALTHCHECK inside the container, Kubernetes' gRPC
  // probes) get the health service alone, in plaintext, on its own address: it tells nothing
  // but SERVING / NOT_SERVING, and needs no token anyway.
  std::unique_ptr<grpc::Server> health_server;
  int health_port = -1;
  if (!env.config.health_listen.empty()) {
    ServerConfig health_config = env.config;
    health_config.listen = env.config.health_listen;
    health_config.tls_cert_pem.clear();
    health_config.tls_key_pem.clear();
    grpc::Service* const health_only[] = {&health};
    auto health_started = StartServer(health_config, health_only);
    if (!health_started.ok()) {
      std::fprintf(stderr, "ltlcg-server: --health_listen: %s\n",
                   std::string(health_started.status().message()).c_str());
      server->Shutdown();
      return 2;
    }
    health_server = std::move(health_started->server);
    health_port = health_started->port;
  }
  // gRPC first: tools wait for the first "listening on" line to find the gRPC port.
  std::printf("listening on %s:%d\n", DialHost(env.config.listen).c_str(), port);
  if (metrics_port >= 0) {
    std::printf("metrics listening on %s:%d\n", DialHost(env.config.metrics_listen).c_str(),
                metrics_port);
  }
  if (health_port >= 0) {
    std::printf("health listening on %s:%d\n", DialHost(env.config.health_listen).c_str(),
                health_port);
  }
  std::fflush(stdout);
  Info("started", absl::StrCat(LogField("port", std::int64_t{port}),
                               LogField("tls", !env.config.tls_cert_pem.empty()),
                               LogField("auth", !env.config.auth_token.empty())));

  // TTL eviction, at a tenth of the TTL (at least every second, at most every minute).
  std::mutex stop_mu;
  std::condition_variable stop_cv;
  bool stopping = false;
  std::thread evictor([&] {
    const absl::Duration period =
        env.config.session_ttl == absl::InfiniteDuration()
            ? absl::Minutes(1)
            : std::clamp(env.config.session_ttl / 10, absl::Seconds(1), absl::Minutes(1));
    std::unique_lock<std::mutex> lock(stop_mu);
    while (!stop_cv.wait_for(lock, absl::ToChronoMilliseconds(period), [&] { return stopping; })) {
      lock.unlock();
      if (int n = store.EvictExpired(absl::Now()); n > 0) {
        Info("sessions evicted", LogField("count", std::int64_t{n}));
      }
      lock.lock();
    }
  });

  int signo = 0;
  sigwait(&signals, &signo);
  Info("shutting down",
       absl::StrCat(LogField("signal", std::int64_t{signo}),
                    LogField("grace_ms", absl::ToInt64Milliseconds(env.config.shutdown_grace))));
  health.SetServing(false);
  watcher.BeginShutdown();
  // Shutdown stops accepting at once and waits for in-flight calls until the deadline, then
  // cancels them; our kernels see the cancellation through their tokens.
  std::thread canceller([&] {
    std::unique_lock<std::mutex> lock(stop_mu);
    if (!stop_cv.wait_for(lock, absl::ToChronoMilliseconds(env.config.shutdown_grace),
                          [&] { return stopping; })) {
      watcher.CancelAll();
    }
  });
  server->Shutdown(std::chrono::system_clock::now() +
                   absl::ToChronoMilliseconds(env.config.shutdown_grace));
  server->Wait();
  // Health's Watch streams end once it said NOT_SERVING, so this returns at once.
  if (health_server) health_server->Shutdown(std::chrono::system_clock::now());
  {
    std::lock_guard<std::mutex> lock(stop_mu);
    stopping = true;
  }
  stop_cv.notify_all();
  canceller.join();
  evictor.join();
  if (absl::Status s = store.Flush(); !s.ok()) {
    Error(absl::StrCat("flushing sessions: ", s.message()));
    return 1;
  }
  Info("stopped", LogField("sessions", static_cast<std::int64_t>(store.size())));
  return 0;
}

}  // namespace
}  // namespace ltlcg::server

int main(int argc, char** argv) { return ltlcg::server::Main(argc, argv); }
