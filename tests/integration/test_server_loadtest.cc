// `ltlcg loadtest` end to end against a real ltlcg-server (and the mock LLM with the load
// test's own fixtures, a test tool replaying canned replies after 1 s): a short run of every
// operation reports each call and cleans its sessions up, --requests ends a run early, and a
// server killed mid-run shows as UNAVAILABLE errors that start after the kill, on connections
// that report the loss.
#include <numeric>
#include <thread>

#include "nlohmann/json.hpp"
#include "tests/integration/support/server_fixture.h"

namespace ltlcg::server_test {
namespace {

std::string LoadtestFixtures() {
  return ReadFile(std::string(LTLCG_SOURCE_DIR) + "/tests/data/loadtest_mock_fixtures.jsonl");
}

std::vector<std::string> LoadtestArgs(const Server& server, const std::string& duration) {
  return {Bin("ltlcg"),    "loadtest", "--target",   server.target(), "--clients", "4",
          "--connections", "2",        "--duration", duration,        "--timeout", "10",
          "--json"};
}

// Sessions whose name says the load test made them.
int LoadtestSessions(Server& server) {
  pb::ListSessionsResponse list;
  EXPECT_TRUE(server.stub().ListSessions(server.Ctx().get(), {}, &list).ok());
  int n = 0;
  for (const auto& s : list.sessions()) n += s.name().rfind("loadtest-", 0) == 0;
  return n;
}

std::int64_t SumOf(const nlohmann::json& per_connection, const char* key) {
  std::int64_t sum = 0;
  for (const auto& c : per_connection) sum += c[key].get<std::int64_t>();
  return sum;
}

TEST(Loadtest, ReportsEveryCallOfEachOperationAndDeletesItsSessions) {
  TempDir dir;
  Server server(dir, ServerOptions{.llm_fixtures = LoadtestFixtures()});
  ASSERT_TRUE(server.ok());
  std::vector<std::string> args = LoadtestArgs(server, "3");
  args.insert(args.end(), {"--mix", "plan:4,translate:1,upload:1,session:1"});
  ToolRun run = RunTool(args);
  ASSERT_EQ(run.status.exit_code, 0) << run.out << run.err;
  const auto r = nlohmann::json::parse(run.out);

  EXPECT_EQ(r["errors"], 0) << run.out;
  EXPECT_TRUE(r["error_details"].empty()) << run.out;
  EXPECT_TRUE(r["errors_per_second"].empty()) << run.out;
  std::int64_t calls = 0;
  for (const char* rpc : {"Plan", "Translate", "UploadMap", "CreateSession+UploadMap"}) {
    ASSERT_TRUE(r["rpcs"].contains(rpc)) << rpc << " missing: " << run.out;
    const auto& o = r["rpcs"][rpc];
    EXPECT_GT(o["calls"], 0) << rpc;
    EXPECT_EQ(o["ok"], o["calls"]) << rpc;
    const auto& lat = o["latency_ms"];
    EXPECT_LE(lat["p50"], lat["p95"]) << rpc;
    EXPECT_LE(lat["p95"], lat["p99"]) << rpc;
    EXPECT_LE(lat["p99"], lat["max"]) << rpc;
    calls += o["calls"].get<std::int64_t>();
  }
  EXPECT_EQ(r["requests"], calls);
  // A translation goes through the LLM, whose replies take a second.
  EXPECT_GE(r["rpcs"]["Translate"]["latency_ms"]["p50"], 1000.0);

  // Two connections with two clients each carried every call and never lost the connection.
  const auto& conns = r["per_connection"];
  ASSERT_EQ(conns.size(), 2u) << run.out;
  for (const auto& c : conns) {
    EXPECT_EQ(c["clients"], 2);
    EXPECT_GT(c["calls"], 0);
    EXPECT_EQ(c["errors"], 0);
    EXPECT_EQ(c["lost"], 0);
  }
  EXPECT_EQ(SumOf(conns, "calls"), calls);

  EXPECT_EQ(r["cleanup_failures"], 0);
  EXPECT_EQ(LoadtestSessions(server), 0);
}

// --requests ends the run before --duration does: the connection watchers do not hold it.
TEST(Loadtest, TheRequestBoundEndsTheRunEarly) {
  TempDir dir;
  Server server(dir, ServerOptions{.with_llm = false});
  ASSERT_TRUE(server.ok());
  std::vector<std::string> args = LoadtestArgs(server, "600");
  args.insert(args.end(), {"--mix", "plan:1", "--requests", "40"});
  ToolRun run = RunTool(args, 120s);
  ASSERT_EQ(run.status.exit_code, 0) << run.out << run.err;
  const auto r = nlohmann::json::parse(run.out);
  EXPECT_EQ(r["requests"], 40);
  EXPECT_EQ(r["rpcs"]["Plan"]["ok"], 40);
  EXPECT_LT(r["elapsed_s"].get<double>(), 60.0) << "ran on towards --duration 600";
}

TEST(Loadtest, AServerKilledMidRunShowsAsLostConnectionsAndUnavailable) {
  TempDir dir;
  Server server(dir, ServerOptions{.with_llm = false});
  ASSERT_TRUE(server.ok());
  std::vector<std::string> args = LoadtestArgs(server, "8");
  args.insert(args.end(), {"--mix", "plan:1"});
  auto load = testing::Process::Start({args});
  ASSERT_TRUE(load.ok()) << load.status();
  // Kill it once it has answered plans for a while (set-up is slow under the sanitizers).
  const auto give_up = std::chrono::steady_clock::now() + 30s;
  while (ScrapeMetrics(server).Value("ltlcg_requests_total", {{"method", "Plan"}}) < 50 &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(20ms);
  }
  std::this_thread::sleep_for(500ms);
  server.Kill();
  const auto st = (*load)->Wait(30s);
  ASSERT_TRUE(st.has_value()) << "the load test did not end";
  const std::string out = (*load)->ReadStdout();
  EXPECT_EQ(st->exit_code, 1) << out << (*load)->ReadStderr();
  const auto r = nlohmann::json::parse(out);

  // Plans succeeded until the kill and failed after it, with UNAVAILABLE only.
  const auto& plan = r["rpcs"]["Plan"];
  EXPECT_GT(plan["ok"], 0) << out;
  EXPECT_GT(plan["errors"], 0) << out;
  EXPECT_EQ(r["errors"], plan["errors"]);
  for (const auto& e : r["error_details"]) EXPECT_EQ(e["code"], "UNAVAILABLE") << e;

  // Each connection saw its connection go; its errors began after the kill (half a second
  // or more into the run) and their per-connection and per-second counts add up to the total.
  const auto& conns = r["per_connection"];
  ASSERT_EQ(conns.size(), 2u) << out;
  for (const auto& c : conns) {
    EXPECT_GE(c["lost"], 1) << c;
    EXPECT_GT(c["errors"], 0) << c;
    EXPECT_GT(c["first_error_s"].get<double>(), 0.5) << c;
    EXPECT_LE(c["first_error_s"].get<double>(), c["last_error_s"].get<double>()) << c;
    EXPECT_EQ(c["lost_at_s"].size(), std::min<std::size_t>(c["lost"].get<std::size_t>(), 16)) << c;
  }
  EXPECT_EQ(SumOf(conns, "errors"), r["errors"].get<std::int64_t>());
  std::int64_t per_second = 0;
  for (const auto& [second, n] : r["errors_per_second"].items())
    per_second += n.get<std::int64_t>();
  EXPECT_EQ(per_second, r["errors"].get<std::int64_t>());
  // Its sessions died with the server (no --session_dir), so deleting them failed.
  EXPECT_GT(r["cleanup_failures"], 0);
}

}  // namespace
}  // namespace ltlcg::server_test
