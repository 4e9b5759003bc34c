// Prometheus metrics of the service, all prefixed ltlcg_, served in the Prometheus text format
// on --metrics_listen at /metrics. One registry per process; handlers record through the
// Metrics methods so that label names and bucket layouts live in one place. The endpoint is a
// small HTTP server of our own rather than prometheus-cpp's pull Exposer, because the Exposer
// adds exposer_* metrics of its own that cannot be switched off (the issue: all ltlcg_).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <thread>

#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "core/llm/observer.h"
#include "prometheus/counter.h"
#include "prometheus/family.h"
#include "prometheus/gauge.h"
#include "prometheus/histogram.h"
#include "prometheus/registry.h"

namespace httplib {
class Server;
}

namespace ltlcg::server {

class Metrics : public llm::LlmObserver {
 public:
  Metrics();
  ~Metrics() override;  // stops the /metrics endpoint

  // Starts serving /metrics on `listen` (host:port; port 0 picks one). Returns the bound port,
  // or a negative value (and an error message) when the address cannot be bound.
  int Serve(const std::string& listen, std::string* error);
  std::shared_ptr<prometheus::Registry> registry() const { return registry_; }

  // Every finished RPC: ltlcg_requests_total{method,code}, ltlcg_request_duration_seconds.
  void RecordRequest(absl::string_view method, absl::string_view code, double seconds);
  // One translation (Translate, or an instruction inside Plan/Execute).
  void RecordTranslation(absl::string_view status, int attempts, double seconds);
  // One product search.
  void RecordPlan(absl::string_view outcome, std::int64_t expanded, double seconds);
  void RecordReplan(absl::string_view cause);
  // One lookup in a session map's automaton cache: ltlcg_automaton_cache_lookups_total{result}.
  void RecordAutomatonLookup(bool hit);
  void RecordViolation();
  void SetLiveSessions(double n);
  void AddInflightTranslations(double delta);

  // LlmObserver: ltlcg_llm_attempts_total{outcome}, ltlcg_llm_retries_total{cause},
  // ltlcg_llm_failures_total{cause}, ltlcg_llm_request_duration_seconds.
  void OnAttempt(const llm::AttemptReport& report) override;
  void OnCall(const llm::CallReport& report) override;

 private:
  std::shared_ptr<prometheus::Registry> registry_;
  std::unique_ptr<httplib::Server> http_;
  std::thread http_thread_;

  prometheus::Family<prometheus::Counter>& requests_;
  prometheus::Family<prometheus::Histogram>& request_seconds_;
  prometheus::Family<prometheus::Histogram>& translate_seconds_;
  prometheus::Family<prometheus::Counter>& translations_;
  prometheus::Counter& translation_attempts_;
  prometheus::Family<prometheus::Histogram>& plan_seconds_;
  prometheus::Family<prometheus::Counter>& plans_;
  prometheus::Counter& expanded_total_;
  prometheus::Histogram& expanded_hist_;
  prometheus::Family<prometheus::Counter>& replans_;
  prometheus::Family<prometheus::Counter>& automaton_lookups_;
  prometheus::Counter& automaton_hits_;
  prometheus::Counter& automaton_misses_;
  prometheus::Counter& violations_;
  prometheus::Gauge& live_sessions_;
  prometheus::Gauge& inflight_translations_;
  prometheus::Family<prometheus::Counter>& llm_attempts_;
  prometheus::Family<prometheus::Counter>& llm_retries_;
  prometheus::Family<prometheus::Counter>& llm_failures_;
  prometheus::Histogram& llm_seconds_;
};

}  // namespace ltlcg::server
