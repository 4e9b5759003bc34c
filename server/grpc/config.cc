#include "server/grpc/config.h"
#include "absl/strings/string_view.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/reflection.h"
#include "absl/flags/usage.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"

ABSL_FLAG(std::string, listen, "0.0.0.0:50051", "gRPC address (host:port; port 0 picks one)");
ABSL_FLAG(std::string, metrics_listen, "0.0.0.0:9464",
          "Prometheus /metrics address (host:port; empty disables)");
ABSL_FLAG(std::string, health_listen, "",
          "also serve grpc.health.v1 alone, in plaintext and without auth, on this address, for "
          "probes that cannot use TLS (Docker HEALTHCHECK, Kubernetes gRPC probes); empty: off");
ABSL_FLAG(std::string, llm_url, "",
          "OpenAI-compatible base URL up to the version, e.g. http://127.0.0.1:8000/v1; empty: "
          "no LLM (Translate answers UNAVAILABLE)");
ABSL_FLAG(std::string, llm_model, "gpt-4o-mini", "LLM model (Azure: deployment)");
ABSL_FLAG(std::string, llm_api_key_file, "",
          "file whose first line is the API key (default: $OPENAI_API_KEY)");
ABSL_FLAG(bool, llm_azure, false, "Azure OpenAI URL scheme and api-key header");
ABSL_FLAG(int, llm_max_attempts, 4, "HTTP attempts per LLM call (retries on 429/5xx/timeouts)");
ABSL_FLAG(absl::Duration, llm_initial_backoff, absl::Milliseconds(500),
          "first retry back-off ceiling (full jitter, doubled per retry)");
ABSL_FLAG(absl::Duration, llm_max_backoff, absl::Seconds(8), "back-off ceiling");
ABSL_FLAG(absl::Duration, llm_connect_timeout, absl::Seconds(5), "LLM connect timeout");
ABSL_FLAG(absl::Duration, llm_attempt_timeout, absl::Seconds(60), "one LLM HTTP attempt");
ABSL_FLAG(absl::Duration, llm_total_timeout, absl::Seconds(180),
          "one LLM call, retries included (the RPC deadline cuts it earlier)");
ABSL_FLAG(std::string, prompt_dir, "",
          "prompt templates directory, read at start-up (empty: $LTLCG_PROMPT_DIR or the "
          "prompts/ next to the executable or in the source tree)");
ABSL_FLAG(int, translate_retries, 3, "code-generation retries with the failure reason");
ABSL_FLAG(int, max_concurrent_translations, 256,
          "translations in flight; more are RESOURCE_EXHAUSTED (Plan is never queued behind)");
ABSL_FLAG(std::string, session_dir, "", "directory for durable sessions (empty: in memory only)");
ABSL_FLAG(absl::Duration, session_ttl, absl::InfiniteDuration(),
          "evict sessions idle this long (e.g. 24h; inf = never)");
ABSL_FLAG(int, max_sessions, 1000, "maximum number of sessions");
ABSL_FLAG(int64_t, max_map_cells, 16000000, "maximum cells of one map");
ABSL_FLAG(int64_t, max_total_cells, 200000000, "maximum cells over all sessions (memory)");
ABSL_FLAG(int64_t, max_ray_voxels, 200000000,
          "maximum voxel steps the ray casting of one StreamPointCloud call may take (CPU)");
ABSL_FLAG(double, default_safety_margin, 0, "safety margin (m) when a session gives none");
ABSL_FLAG(int, max_message_bytes, 64 << 20, "maximum gRPC message size in bytes");
ABSL_FLAG(int, max_instruction_bytes, 4096, "maximum instruction length in bytes");
ABSL_FLAG(int, max_formula_bytes, 16384, "maximum formula text length in bytes");
ABSL_FLAG(int, max_formula_nodes, 2000, "maximum formula size in nodes");
ABSL_FLAG(int, max_threads, 1024, "maximum gRPC server threads");
ABSL_FLAG(int, max_polling_threads, 64,
          "server threads kept waiting for calls between calls (gRPC's MAX_POLLERS); a thread "
          "that finishes a call while this many wait exits, so below the number of concurrent "
          "calls the server creates and ends threads all the time");
ABSL_FLAG(std::string, auth_token_file, "",
          "file with the bearer token; every call but health then needs "
          "'authorization: Bearer <token>'");
ABSL_FLAG(std::string, tls_cert, "", "PEM certificate chain (with --tls_key: TLS)");
ABSL_FLAG(std::string, tls_key, "", "PEM private key");
ABSL_FLAG(absl::Duration, shutdown_grace, absl::Seconds(10),
          "on SIGTERM: time in-flight calls get to finish (Execute streams are handed back to "
          "their robots at once)");

namespace ltlcg::server {
namespace {

constexpr const char* kFlagNames[] = {
    "listen",
    "metrics_listen",
    "health_listen",
    "llm_url",
    "llm_model",
    "llm_api_key_file",
    "llm_azure",
    "llm_max_attempts",
    "llm_initial_backoff",
    "llm_max_backoff",
    "llm_connect_timeout",
    "llm_attempt_timeout",
    "llm_total_timeout",
    "prompt_dir",
    "translate_retries",
    "max_concurrent_translations",
    "session_dir",
    "session_ttl",
    "max_sessions",
    "max_map_cells",
    "max_total_cells",
    "max_ray_voxels",
    "default_safety_margin",
    "max_message_bytes",
    "max_instruction_bytes",
    "max_formula_bytes",
    "max_formula_nodes",
    "max_threads",
    "max_polling_threads",
    "auth_token_file",
    "tls_cert",
    "tls_key",
    "shutdown_grace",
};

std::string EnvName(absl::string_view flag) {
  return absl::StrCat("LTLCG_", absl::AsciiStrToUpper(flag));
}

absl::StatusOr<std::string> ReadFile(const std::string& path, absl::string_view flag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::InvalidArgumentError(absl::StrCat("--", flag, ": cannot read ", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::chrono::milliseconds Ms(absl::Duration d) {
  return std::chrono::milliseconds(absl::ToInt64Milliseconds(d));
}

}  // namespace

absl::StatusOr<ServerConfig> LoadConfig(int argc, char** argv) {
  std::string usage =
      "ltlcg-server: the LTLCodeGen gRPC planning service (ltlcodegen.v1.PlannerService).\n"
      "Every flag can also be set by an environment variable; a flag on the command line wins:\n";
  for (const char* name : kFlagNames)
    absl::StrAppend(&usage, "  --", name, "  <- $", EnvName(name), "\n");
  absl::StrAppend(&usage, "The API key comes from --llm_api_key_file or $OPENAI_API_KEY.");
  absl::SetProgramUsageMessage(usage);

  for (const char* name : kFlagNames) {
    const char* value = std::getenv(EnvName(name).c_str());
    if (value == nullptr) continue;
    absl::CommandLineFlag* flag = absl::FindCommandLineFlag(name);
    std::string error;
    if (flag == nullptr || !flag->ParseFrom(value, &error)) {
      return absl::InvalidArgumentError(absl::StrCat("$", EnvName(name), "=", value, ": ", error));
    }
  }
  std::vector<char*> rest = absl::ParseCommandLine(argc, argv);
  if (rest.size() > 1) {
    return absl::InvalidArgumentError(absl::StrCat("unexpected argument '", rest[1], "'"));
  }

  ServerConfig c;
  c.listen = absl::GetFlag(FLAGS_listen);
  c.metrics_listen = absl::GetFlag(FLAGS_metrics_listen);
  c.health_listen = absl::GetFlag(FLAGS_health_listen);
  c.llm_url = absl::GetFlag(FLAGS_llm_url);
  c.llm.base_url = c.llm_url;
  c.llm.model = absl::GetFlag(FLAGS_llm_model);
  c.llm.api_key_file = absl::GetFlag(FLAGS_llm_api_key_file);
  c.llm.azure = absl::GetFlag(FLAGS_llm_azure);
  c.llm.retry.max_attempts = absl::GetFlag(FLAGS_llm_max_attempts);
  c.llm.retry.initial_backoff = Ms(absl::GetFlag(FLAGS_llm_initial_backoff));
  c.llm.retry.max_backoff = Ms(absl::GetFlag(FLAGS_llm_max_backoff));
  c.llm.connect_timeout = Ms(absl::GetFlag(FLAGS_llm_connect_timeout));
  c.llm.attempt_timeout = Ms(absl::GetFlag(FLAGS_llm_attempt_timeout));
  c.llm.total_timeout = Ms(absl::GetFlag(FLAGS_llm_total_timeout));
  c.prompt_dir = absl::GetFlag(FLAGS_prompt_dir);
  c.translate_retries = absl::GetFlag(FLAGS_translate_retries);
  c.max_concurrent_translations = absl::GetFlag(FLAGS_max_concurrent_translations);
  c.session_dir = absl::GetFlag(FLAGS_session_dir);
  c.session_ttl = absl::GetFlag(FLAGS_session_ttl);
  c.max_sessions = absl::GetFlag(FLAGS_max_sessions);
  c.max_map_cells = absl::GetFlag(FLAGS_max_map_cells);
  c.max_total_cells = absl::GetFlag(FLAGS_max_total_cells);
  c.max_ray_voxels = absl::GetFlag(FLAGS_max_ray_voxels);
  c.default_safety_margin = absl::GetFlag(FLAGS_default_safety_margin);
  c.max_message_bytes = absl::GetFlag(FLAGS_max_message_bytes);
  c.max_instruction_bytes = absl::GetFlag(FLAGS_max_instruction_bytes);
  c.max_formula_bytes = absl::GetFlag(FLAGS_max_formula_bytes);
  c.max_formula_nodes = absl::GetFlag(FLAGS_max_formula_nodes);
  c.max_threads = absl::GetFlag(FLAGS_max_threads);
  c.max_polling_threads = absl::GetFlag(FLAGS_max_polling_threads);
  c.shutdown_grace = absl::GetFlag(FLAGS_shutdown_grace);

  if (c.llm.retry.max_attempts < 1) return absl::InvalidArgumentError("--llm_max_attempts < 1");
  if (c.max_sessions < 1 || c.max_map_cells < 1 || c.max_total_cells < 1 || c.max_ray_voxels < 1 ||
      c.max_message_bytes < 1024 || c.max_instruction_bytes < 1 || c.max_formula_nodes < 1 ||
      c.max_threads < 4 || c.max_polling_threads < 1 || c.max_polling_threads > c.max_threads ||
      c.max_concurrent_translations < 1 || c.translate_retries < 0) {
    return absl::InvalidArgumentError("a limit flag is out of range (see --help)");
  }
  if (c.session_ttl <= absl::ZeroDuration()) {
    return absl::InvalidArgumentError("--session_ttl must be positive (inf = never)");
  }
  if (std::string f = absl::GetFlag(FLAGS_auth_token_file); !f.empty()) {
    auto token = ReadFile(f, "auth_token_file");
    if (!token.ok()) return token.status();
    c.auth_token = std::string(absl::StripAsciiWhitespace(*token));
    if (c.auth_token.empty()) {
      return absl::InvalidArgumentError(absl::StrCat("--auth_token_file: ", f, " is empty"));
    }
  }
  const std::string cert = absl::GetFlag(FLAGS_tls_cert), key = absl::GetFlag(FLAGS_tls_key);
  if (cert.empty() != key.empty()) {
    return absl::InvalidArgumentError("--tls_cert and --tls_key go together");
  }
  if (!cert.empty()) {
    auto c_pem = ReadFile(cert, "tls_cert");
    if (!c_pem.ok()) return c_pem.status();
    auto k_pem = ReadFile(key, "tls_key");
    if (!k_pem.ok()) return k_pem.status();
    c.tls_cert_pem = *c_pem;
    c.tls_key_pem = *k_pem;
  }
  return c;
}

}  // namespace ltlcg::server
