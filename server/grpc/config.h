// ltlcg-server configuration: absl flags, each overridable by an environment variable
// LTLCG_<FLAG NAME IN UPPER CASE> (e.g. LTLCG_LISTEN, LTLCG_LLM_URL). Precedence: a flag given
// on the command line, then the environment, then the default. --help lists everything.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "core/llm/openai_backend.h"

namespace ltlcg::server {

struct ServerConfig {
  std::string listen = "0.0.0.0:50051";
  std::string metrics_listen = "0.0.0.0:9464";  // empty: no metrics endpoint
  // Health alone, always plaintext, for probes that cannot do TLS; empty: none.
  std::string health_listen;

  // LLM. Empty llm_url: no LLM; Translate (and Plan with an instruction) answer UNAVAILABLE.
  std::string llm_url;
  llm::OpenAiConfig llm;  // base_url/model/timeouts/retry filled from the flags
  std::string prompt_dir;
  int translate_retries = 3;
  int max_concurrent_translations = 256;

  std::string session_dir;  // empty: sessions live in memory only
  absl::Duration session_ttl = absl::InfiniteDuration();
  int max_sessions = 1000;
  std::int64_t max_map_cells = 16'000'000;
  std::int64_t max_total_cells = 200'000'000;
  std::int64_t max_ray_voxels = 200'000'000;  // per StreamPointCloud call (RayCastVoxels)
  double default_safety_margin = 0;

  int max_message_bytes = 64 << 20;
  int max_instruction_bytes = 4096;
  int max_formula_bytes = 16384;
  int max_formula_nodes = 2000;
  int max_threads = 1024;
  int max_polling_threads = 64;

  std::string auth_token;  // read from --auth_token_file; empty: no auth
  std::string tls_cert_pem, tls_key_pem;
  absl::Duration shutdown_grace = absl::Seconds(10);
};

// Parses argv (and the environment) into a config; reads the token and TLS files. Returns the
// positional arguments in `rest`. INVALID_ARGUMENT with a message naming the flag on bad input.
absl::StatusOr<ServerConfig> LoadConfig(int argc, char** argv);

}  // namespace ltlcg::server
