#include "server/grpc/metrics.h"

#include <string>

#include "absl/strings/numbers.h"
#include "absl/strings/string_view.h"
#include "httplib.h"
#include "prometheus/text_serializer.h"

namespace ltlcg::server {
namespace {

using prometheus::BuildCounter;
using prometheus::BuildGauge;
using prometheus::BuildHistogram;
using prometheus::Histogram;

// Latencies from sub-millisecond plans to minute-long LLM calls.
Histogram::BucketBoundaries LatencyBuckets() {
  return {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25,
          0.5,    1,     2.5,    5,     10,   30,    60,   120};
}

}  // namespace

Metrics::Metrics()
    : registry_(std::make_shared<prometheus::Registry>()),
      requests_(BuildCounter()
                    .Name("ltlcg_requests_total")
                    .Help("Finished RPCs by method and gRPC status code")
                    .Register(*registry_)),
      request_seconds_(BuildHistogram()
                           .Name("ltlcg_request_duration_seconds")
                           .Help("RPC latency by method")
                           .Register(*registry_)),
      translate_seconds_(BuildHistogram()
                             .Name("ltlcg_translate_duration_seconds")
                             .Help("Wall time of one translation (LLM calls included)")
                             .Register(*registry_)),
      translations_(BuildCounter()
                        .Name("ltlcg_translations_total")
                        .Help("Translations by result status")
                        .Register(*registry_)),
      translation_attempts_(BuildCounter()
                                .Name("ltlcg_translation_attempts_total")
                                .Help("Code-generation attempts over all translations")
                                .Register(*registry_)
                                .Add({})),
      plan_seconds_(BuildHistogram()
                        .Name("ltlcg_plan_duration_seconds")
                        .Help("Wall time of one product-graph search (automaton included)")
                        .Register(*registry_)),
      plans_(BuildCounter()
                 .Name("ltlcg_plans_total")
                 .Help("Plans by outcome (ok, infeasible, error)")
                 .Register(*registry_)),
      expanded_total_(BuildCounter()
                          .Name("ltlcg_plan_expanded_nodes_total")
                          .Help("Product nodes expanded over all searches")
                          .Register(*registry_)
                          .Add({})),
      expanded_hist_(
          BuildHistogram()
              .Name("ltlcg_plan_expanded_nodes")
              .Help("Product nodes expanded per search")
              .Register(*registry_)
              .Add({}, Histogram::BucketBoundaries{10, 100, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8})),
      replans_(BuildCounter()
                   .Name("ltlcg_execute_replans_total")
                   .Help("Replans during Execute by cause")
                   .Register(*registry_)),
      automaton_lookups_(BuildCounter()
                             .Name("ltlcg_automaton_cache_lookups_total")
                             .Help("Planning-automaton lookups in the session maps' caches, by "
                                   "result (hit: built before; miss: built now)")
                             .Register(*registry_)),
      automaton_hits_(automaton_lookups_.Add({{"result", "hit"}})),
      automaton_misses_(automaton_lookups_.Add({{"result", "miss"}})),
      violations_(BuildCounter()
                      .Name("ltlcg_execute_violations_total")
                      .Help("Execute runs that violated a constraint")
                      .Register(*registry_)
                      .Add({})),
      live_sessions_(BuildGauge()
                         .Name("ltlcg_live_sessions")
                         .Help("Sessions currently held")
                         .Register(*registry_)
                         .Add({})),
      inflight_translations_(BuildGauge()
                                 .Name("ltlcg_inflight_translations")
                                 .Help("Translations currently running")
                                 .Register(*registry_)
                                 .Add({})),
      llm_attempts_(BuildCounter()
                        .Name("ltlcg_llm_attempts_total")
                        .Help("HTTP attempts to the LLM by outcome")
                        .Register(*registry_)),
      llm_retries_(BuildCounter()
                       .Name("ltlcg_llm_retries_total")
                       .Help("LLM attempts that were retried, by cause")
                       .Register(*registry_)),
      llm_failures_(BuildCounter()
                        .Name("ltlcg_llm_failures_total")
                        .Help("LLM calls that failed after the retries, by cause")
                        .Register(*registry_)),
      llm_seconds_(BuildHistogram()
                       .Name("ltlcg_llm_request_duration_seconds")
                       .Help("Wall time of one LLM call, retries and back-off included")
                       .Register(*registry_)
                       .Add({}, LatencyBuckets())) {}

Metrics::~Metrics() {
  if (http_) {
    http_->stop();
    if (http_thread_.joinable()) http_thread_.join();
  }
}

int Metrics::Serve(const std::string& listen, std::string* error) {
  // host:port, the host possibly a bracketed IPv6 address.
  const std::size_t colon = listen.rfind(':');
  int port = -1;
  if (colon == std::string::npos || !absl::SimpleAtoi(listen.substr(colon + 1), &port) ||
      port < 0 || port > 65535) {
    *error = "--metrics_listen must be HOST:PORT, got '" + listen + "'";
    return -1;
  }
  std::string host = listen.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  }
  http_ = std::make_unique<httplib::Server>();
  http_->Get("/metrics", [registry = registry_](const httplib::Request&, httplib::Response& res) {
    res.set_content(prometheus::TextSerializer().Serialize(registry->Collect()),
                    "text/plain; version=0.0.4; charset=utf-8");
  });
  const int bound =
      port == 0 ? http_->bind_to_any_port(host) : (http_->bind_to_port(host, port) ? port : -1);
  if (bound <= 0) {
    *error = "cannot bind " + listen;
    http_.reset();
    return -1;
  }
  http_thread_ = std::thread([server = http_.get()] { server->listen_after_bind(); });
  return bound;
}

void Metrics::RecordRequest(absl::string_view method, absl::string_view code, double seconds) {
  requests_.Add({{"method", std::string(method)}, {"code", std::string(code)}}).Increment();
  request_seconds_.Add({{"method", std::string(method)}}, LatencyBuckets()).Observe(seconds);
}

void Metrics::RecordTranslation(absl::string_view status, int attempts, double seconds) {
  translations_.Add({{"status", std::string(status)}}).Increment();
  translation_attempts_.Increment(attempts);
  translate_seconds_.Add({}, LatencyBuckets()).Observe(seconds);
}

void Metrics::RecordPlan(absl::string_view outcome, std::int64_t expanded, double seconds) {
  plans_.Add({{"outcome", std::string(outcome)}}).Increment();
  plan_seconds_.Add({}, LatencyBuckets()).Observe(seconds);
  if (expanded > 0) {
    expanded_total_.Increment(static_cast<double>(expanded));
    expanded_hist_.Observe(static_cast<double>(expanded));
  }
}

void Metrics::RecordReplan(absl::string_view cause) {
  replans_.Add({{"cause", std::string(cause)}}).Increment();
}
void Metrics::RecordAutomatonLookup(bool hit) {
  (hit ? automaton_hits_ : automaton_misses_).Increment();
}
void Metrics::RecordViolation() { violations_.Increment(); }
void Metrics::SetLiveSessions(double n) { live_sessions_.Set(n); }
void Metrics::AddInflightTranslations(double delta) { inflight_translations_.Increment(delta); }

void Metrics::OnAttempt(const llm::AttemptReport& report) {
  const std::string outcome(llm::OutcomeName(report.outcome));
  llm_attempts_.Add({{"outcome", outcome}}).Increment();
  if (report.will_retry) {
    llm_retries_.Add({{"cause", outcome}}).Increment();
  } else if (report.outcome != llm::AttemptOutcome::kOk) {
    // The last attempt of a failed call names the cause of the failure.
    llm_failures_.Add({{"cause", outcome}}).Increment();
  }
}

void Metrics::OnCall(const llm::CallReport& report) {
  llm_seconds_.Observe(report.latency_ms / 1000.0);
}

}  // namespace ltlcg::server
