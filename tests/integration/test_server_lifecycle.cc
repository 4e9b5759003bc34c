// ltlcg-server as a process: durable sessions across a graceful restart and across kill -9
// during uploads, a point-cloud fusion across a restart, SIGTERM while calls are in flight, the
// Prometheus text on /metrics, the structured JSON logs on stderr, and the thread pool.
#include <signal.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "absl/strings/numbers.h"
#include "absl/strings/str_split.h"
#include "client/rpc/channel.h"
#include "nlohmann/json.hpp"
#include "tests/integration/support/server_fixture.h"

namespace ltlcg::server_test {
namespace {

// A free w x 3 strip with a goal at its east end: the width identifies the upload.
std::string Strip(int w) {
  std::vector<int> cells(w * 3, 0);
  return absl::StrCat(R"({"resolution":0.5,"origin":{"x":0,"y":0},"width":)", w,
                      R"(,"height":3,"classes":[{"id":0,"name":"free","traversable":true}],)",
                      R"("cells":[)", absl::StrJoin(cells, ","),
                      R"(],"objects":[{"name":"goal","cells":[{"col":)", w - 1,
                      R"(,"row":1}],"radius":0}]})");
}

std::map<std::string, pb::Session> ListById(pb::PlannerService::Stub& stub) {
  pb::ListSessionsResponse list;
  EXPECT_TRUE(stub.ListSessions(Ctx().get(), {}, &list).ok());
  std::map<std::string, pb::Session> out;
  for (const auto& s : list.sessions()) out[s.session_id()] = s;
  return out;
}

TEST(ServerLifecycle, GracefulRestartKeepsEverySession) {
  TempDir dir;
  Server server(dir, {.with_llm = false, .session_subdir = "sessions"});
  ASSERT_TRUE(server.ok());
  std::vector<std::string> kept;
  std::string deleted;
  {
    for (int i = 0; i < 4; ++i) {
      pb::CreateSessionRequest c;
      c.set_name("s" + std::to_string(i));
      pb::Session s;
      ASSERT_TRUE(server.stub().CreateSession(Ctx().get(), c, &s).ok());
      if (i < 3) {
        pb::UploadMapRequest up;
        up.set_session_id(s.session_id());
        up.set_grid_json(Strip(10 + i));
        pb::UploadMapResponse r;
        ASSERT_TRUE(server.stub().UploadMap(Ctx().get(), up, &r).ok());
      }
      (i == 1 ? deleted : kept.emplace_back()) = s.session_id();
    }
    pb::DeleteSessionRequest del;
    del.set_session_id(deleted);
    pb::DeleteSessionResponse dr;
    ASSERT_TRUE(server.stub().DeleteSession(Ctx().get(), del, &dr).ok());
  }
  const testing::ExitStatus stopped = server.Stop();
  const std::string first_log = server.process().ReadStderr();
  EXPECT_EQ(stopped.exit_code, 0) << first_log;
  EXPECT_NE(first_log.find("\"msg\":\"stopped\""), std::string::npos) << first_log;
  server.Start();
  ASSERT_TRUE(server.ok());
  auto all = ListById(server.stub());
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all.count(deleted), 0u);
  EXPECT_EQ(all[kept[0]].map().width(), 10);
  EXPECT_EQ(all[kept[1]].map().width(), 12);
  EXPECT_FALSE(all[kept[2]].has_map());
  EXPECT_EQ(all[kept[2]].name(), "s3");
  // A restored session plans.
  pb::PlanRequest p;
  p.set_session_id(kept[1]);
  p.set_formula("F goal");
  p.mutable_start()->mutable_cell()->set_col(0);
  p.mutable_start()->mutable_cell()->set_row(1);
  pb::PlanResponse pr;
  ASSERT_TRUE(server.stub().Plan(Ctx().get(), p, &pr).ok());
  EXPECT_DOUBLE_EQ(pr.cost(), 11 * 0.5);
}

TEST(ServerLifecycle, KillDuringUploadsLosesNothingAcknowledged) {
  TempDir dir;
  Server server(dir, {.with_llm = false, .session_subdir = "sessions"});
  ASSERT_TRUE(server.ok());
  std::map<std::string, int> acked;  // session -> width of its last acknowledged upload
  {
    std::vector<std::string> ids;
    for (int i = 0; i < 4; ++i) {
      pb::Session s;
      ASSERT_TRUE(server.stub().CreateSession(Ctx().get(), {}, &s).ok());
      ids.push_back(s.session_id());
      acked[s.session_id()] = 0;
    }
    std::mutex mu;
    std::atomic<bool> stop{false};
    std::vector<std::thread> uploaders;
    for (int t = 0; t < 2; ++t) {
      uploaders.emplace_back([&, t] {
        for (int k = 0; !stop; ++k) {
          const std::string& id = ids[(2 * k + t) % ids.size()];
          const int width = 5 + (k * 7 + t * 3) % 400;
          pb::UploadMapRequest up;
          up.set_session_id(id);
          up.set_grid_json(Strip(width));
          pb::UploadMapResponse r;
          if (server.stub().UploadMap(Ctx(5s).get(), up, &r).ok()) {
            std::lock_guard<std::mutex> lock(mu);
            acked[id] = width;
          }
        }
      });
    }
    std::this_thread::sleep_for(1500ms);
    // kill -9 while uploads are in flight; anything acknowledged before now must survive.
    std::map<std::string, int> before;
    {
      std::lock_guard<std::mutex> lock(mu);
      server.Kill();
      before = acked;
    }
    stop = true;
    for (auto& u : uploaders) u.join();
    acked = before;
  }
  server.Start();
  ASSERT_TRUE(server.ok());
  auto all = ListById(server.stub());
  int uploads_checked = 0;
  for (const auto& [id, width] : acked) {
    ASSERT_EQ(all.count(id), 1u) << "session " << id << " lost";
    if (width == 0) continue;
    ASSERT_TRUE(all[id].has_map());
    // Two uploads of one session can be in flight together; either acknowledged one may be
    // the last, but the map is always a whole map of one of them.
    EXPECT_GE(all[id].map().width(), 5);
    EXPECT_EQ(all[id].map().height(), 3);
    ++uploads_checked;
  }
  EXPECT_GT(uploads_checked, 0);
  EXPECT_EQ(server.process().ReadStderr().find("session record skipped"), std::string::npos)
      << server.process().ReadStderr();
}

// Every stderr line is one JSON object, whatever the strings in it: a session directory whose
// name has a quote and a backslash, a damaged record in it, a client-chosen session id with a
// quote and a newline.
// A restart keeps a point-cloud fusion's projected map but not its octree. A stream after it
// would replace that map with its own scans alone, losing the scans acknowledged before, so it
// is refused and changes nothing, unless it asks for a new fusion (reset).
TEST(ServerLifecycle, AFusionFromBeforeARestartIsNotReplacedByTheNextStream) {
  TempDir dir;
  Server server(dir, {.with_llm = false, .session_subdir = "sessions"});
  ASSERT_TRUE(server.ok());
  pb::Session s;
  ASSERT_TRUE(server.stub().CreateSession(Ctx().get(), {}, &s).ok());
  pb::PointCloudOptions options;
  options.set_voxel_size(0.5);
  pb::SemanticClass* box = options.mutable_projection()->add_classes();
  box->set_id(5);
  box->set_name("box");
  box->set_radius(0.5);
  pb::UploadMapResponse resp;
  grpc::Status st = StreamScans(server.stub(), s.session_id(), &options,
                                {Scan(0.25, 0.25, {{3.25, 0.25, 5}})}, &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  ASSERT_EQ(resp.map().version(), 1);
  // Before the restart the next stream fuses into the octree: both rays are in the map.
  st = StreamScans(server.stub(), s.session_id(), nullptr, {Scan(0.25, 0.25, {{0.25, 3.25, 5}})},
                   &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  ASSERT_EQ(resp.map().version(), 2);
  ASSERT_EQ(resp.map().height(), 7);

  server.KillAndRestart();
  ASSERT_TRUE(server.ok());
  // The robot streams on as before, with its usual options.
  st = StreamScans(server.stub(), s.session_id(), &options, {Scan(0.25, 0.25, {{2.25, 0.25, 5}})},
                   &resp);
  EXPECT_EQ(st.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << st.error_message();
  EXPECT_NE(st.error_message().find("reset"), std::string::npos) << st.error_message();
  pb::GetSessionRequest get;
  get.set_session_id(s.session_id());
  pb::Session now;
  ASSERT_TRUE(server.stub().GetSession(Ctx().get(), get, &now).ok());
  EXPECT_EQ(now.map().version(), 2);
  EXPECT_EQ(now.map().width(), 7);
  EXPECT_EQ(now.map().height(), 7);

  // A reset starts a new fusion, which accumulates again.
  options.set_reset(true);
  st = StreamScans(server.stub(), s.session_id(), &options, {Scan(0.25, 0.25, {{3.25, 0.25, 5}})},
                   &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(resp.map().version(), 3);
  EXPECT_EQ(resp.map().height(), 1);
  st = StreamScans(server.stub(), s.session_id(), nullptr, {Scan(0.25, 0.25, {{0.25, 3.25, 5}})},
                   &resp);
  ASSERT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(resp.map().version(), 4);
  EXPECT_EQ(resp.map().height(), 7);
}

TEST(ServerLogs, EveryLineIsOneJsonObjectWithEscapedStrings) {
  TempDir dir;
  const std::string subdir = "ses\"s\\ions";
  std::filesystem::create_directory(dir.path() + "/" + subdir);
  dir.File(subdir + "/0123456789abcdef0123456789abcdef.session", "garbage, not a record\n");
  Server server(dir, {.with_llm = false, .session_subdir = subdir});
  ASSERT_TRUE(server.ok());
  pb::GetSessionRequest get;
  get.set_session_id("x\"y\nz");
  pb::Session s;
  EXPECT_EQ(server.stub().GetSession(Ctx().get(), get, &s).error_code(),
            grpc::StatusCode::NOT_FOUND);
  pb::ListSessionsResponse list;
  ASSERT_TRUE(server.stub().ListSessions(Ctx().get(), {}, &list).ok());
  EXPECT_EQ(list.sessions_size(), 0) << "the damaged record is not loaded";
  EXPECT_EQ(server.Stop().exit_code, 0);

  bool saw_skip = false, saw_dir = false, saw_get = false;
  for (absl::string_view line : absl::StrSplit(server.process().ReadStderr(), '\n')) {
    if (line.empty()) continue;
    auto j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    ASSERT_TRUE(j.is_object()) << "not one JSON object: " << line;
    EXPECT_TRUE(j.contains("ts") && j.contains("level") && j.contains("msg")) << line;
    if (j["msg"] == "session record skipped") {
      saw_skip = true;
      EXPECT_NE(j["problem"].get<std::string>().find(subdir), std::string::npos) << line;
    }
    if (j["msg"] == "sessions loaded") saw_dir = j["dir"] == server.session_dir();
    if (j["msg"] == "rpc" && j["method"] == "GetSession") {
      saw_get = true;
      EXPECT_EQ(j["session"], "x\"y\nz") << line;
      EXPECT_EQ(j["code"], "NOT_FOUND");
      EXPECT_FALSE(j["request_id"].get<std::string>().empty());
    }
  }
  EXPECT_TRUE(saw_skip && saw_dir && saw_get);
}

TEST(ServerLifecycle, SigtermFinishesInFlightCallsThenExits) {
  TempDir dir;
  Server server(dir, {.flags = {"--shutdown_grace", "10s"}, .session_subdir = "sessions"});
  ASSERT_TRUE(server.ok());
  pb::TranslateRequest req;
  req.add_objects("hazard");
  req.add_objects("goal");
  req.set_instruction("Slowly go to the goal.");
  grpc::Status slow_status;
  pb::TranslateResponse slow_resp;
  std::thread slow([&] { slow_status = server.stub().Translate(Ctx(20s).get(), req, &slow_resp); });
  std::this_thread::sleep_for(700ms);  // the translation now waits on the 3 s mock reply
  const auto t0 = std::chrono::steady_clock::now();
  server.process().Signal(SIGTERM);
  std::this_thread::sleep_for(300ms);
  // New calls are refused while the old one finishes.
  pb::ListSessionsResponse list;
  EXPECT_FALSE(server.stub().ListSessions(Ctx(2s).get(), {}, &list).ok());
  slow.join();
  EXPECT_TRUE(slow_status.ok()) << slow_status.error_message();
  EXPECT_EQ(slow_resp.formula(), "F goal");
  auto exit = server.process().Wait(15s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(exit->exit_code, 0) << server.process().ReadStderr();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 9s) << "waited for the grace period";
}

TEST(ServerLifecycle, SigtermCancelsCallsPastTheGracePeriod) {
  TempDir dir;
  Server server(dir, {.flags = {"--shutdown_grace", "500ms"}});
  ASSERT_TRUE(server.ok());
  pb::TranslateRequest req;
  req.add_objects("goal");
  req.set_instruction("Slowly go to the goal.");
  grpc::Status st;
  pb::TranslateResponse resp;
  std::thread slow([&] { st = server.stub().Translate(Ctx(20s).get(), req, &resp); });
  std::this_thread::sleep_for(500ms);
  const auto t0 = std::chrono::steady_clock::now();
  server.process().Signal(SIGTERM);
  slow.join();
  // UNAVAILABLE: a client may retry elsewhere or once the server is back.
  EXPECT_EQ(st.error_code(), grpc::StatusCode::UNAVAILABLE) << st.error_message();
  auto exit = server.process().Wait(10s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_EQ(exit->exit_code, 0);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 2500ms);
  // Its log line says who ended the call, under the status the client got.
  const std::string log = server.process().ReadStderr();
  EXPECT_NE(log.find("the server is shutting down and its grace period ended"), std::string::npos)
      << log;
  EXPECT_EQ(log.find("cancelled by the client"), std::string::npos) << log;
}

// The server's thread ids (/proc/PID/task).
std::set<std::string> ThreadIds(pid_t pid) {
  std::set<std::string> ids;
  std::error_code ec;  // a thread may end while the directory is read
  for (std::filesystem::directory_iterator it(absl::StrCat("/proc/", pid, "/task"), ec), end;
       !ec && it != end; it.increment(ec)) {
    ids.insert(it->path().filename().string());
  }
  return ids;
}

// Four callers, each on its own connection, making Plan calls side by side: once the pool has
// grown to them, more calls run on the same threads. With gRPC's default of at most 2 threads
// waiting for calls (--max_polling_threads 2), a thread that finished a call mostly ended and
// another started: about 200 over these 1,000 plans, of which this test's sampling saw 120-151
// end (a thread started and ended between two samples leaves no trace).
TEST(ServerThreads, ConcurrentCallsReuseThePoolsThreads) {
  TempDir dir;
  Server server(dir, {.with_llm = false});
  ASSERT_TRUE(server.ok());
  const std::string id = NewRoomSession(server.stub(), Strip(100));
  const auto burst = [&](int calls_each) {
    std::vector<std::thread> callers;
    std::atomic<int> failed{0};
    for (int t = 0; t < 4; ++t) {
      callers.emplace_back([&] {
        auto client =
            client::RpcClient::Create({.target = server.target(), .private_connection = true});
        ASSERT_TRUE(client.ok()) << client.status();
        auto stub = pb::PlannerService::NewStub(client->channel());
        pb::PlanRequest p;
        p.set_session_id(id);
        p.set_formula("F goal");
        p.mutable_start()->mutable_cell()->set_col(0);
        p.mutable_start()->mutable_cell()->set_row(1);
        for (int i = 0; i < calls_each; ++i) {
          pb::PlanResponse pr;
          if (!stub->Plan(Ctx().get(), p, &pr).ok()) ++failed;
        }
      });
    }
    for (auto& c : callers) c.join();
    EXPECT_EQ(failed.load(), 0);
  };
  const pid_t pid = server.process().pid();
  burst(25);  // the pool grows to the callers
  std::set<std::string> seen = ThreadIds(pid);
  std::atomic<bool> done{false};
  std::thread sampler([&] {
    while (!done) {
      seen.merge(ThreadIds(pid));
      std::this_thread::sleep_for(1ms);
    }
  });
  burst(250);
  done = true;
  sampler.join();
  // A thread the pool keeps never ends. (It may still grow: on a loaded machine a thread that
  // has answered can be descheduled before it waits again, and the next call then starts a 5th.)
  const std::set<std::string> after = ThreadIds(pid);
  int ended = 0;
  for (const std::string& tid : seen) ended += !after.count(tid);
  EXPECT_EQ(ended, 0) << "server threads seen ending during 1,000 plans by 4 callers";
}

TEST(ServerThreads, APollingPoolOutsideOneToMaxThreadsIsRefused) {
  for (const char* bad : {"0", "2000"}) {  // --max_threads is 1024
    ToolRun r = RunTool(
        {Bin("ltlcg-server"), "--listen", "127.0.0.1:0", "--max_polling_threads", bad}, 20s);
    EXPECT_EQ(r.status.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("out of range"), std::string::npos) << r.err;
  }
}

TEST(ServerMetrics, PrometheusTextHasTheServiceMetrics) {
  TempDir dir;
  Server server(dir);
  ASSERT_TRUE(server.ok());
  const std::string id = NewRoomSession(server.stub(), RoomMap());
  pb::PlanRequest p;
  p.set_session_id(id);
  p.mutable_start()->mutable_cell()->set_col(2);
  p.mutable_start()->mutable_cell()->set_row(2);
  pb::PlanResponse pr;
  p.set_formula("F goal");
  ASSERT_TRUE(server.stub().Plan(Ctx().get(), p, &pr).ok());
  ASSERT_TRUE(server.stub().Plan(Ctx().get(), p, &pr).ok());  // its automaton from the cache
  p.set_formula("F tv");
  ASSERT_EQ(server.stub().Plan(Ctx().get(), p, &pr).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);
  pb::TranslateRequest t;
  t.set_session_id(id);
  t.set_instruction("Go to the goal.");
  pb::TranslateResponse tr;
  ASSERT_TRUE(server.stub().Translate(Ctx().get(), t, &tr).ok());
  t.set_instruction("Break the LLM.");
  ASSERT_EQ(server.stub().Translate(Ctx().get(), t, &tr).error_code(),
            grpc::StatusCode::UNAVAILABLE);

  const std::string text = HttpGet(server.metrics_port(), "/metrics");
  ASSERT_FALSE(text.empty());
  const MetricFamilies m = ParsePrometheus(text);
  EXPECT_TRUE(m.errors.empty()) << "not Prometheus text: " << m.errors.front();
  // Every metric on the endpoint is the service's own and prefixed (no exposer_* metrics of
  // an HTTP library).
  for (const auto& s : m.samples)
    EXPECT_EQ(s.name.rfind("ltlcg_", 0), 0u) << s.name << " not prefixed";
  EXPECT_GT(m.samples.size(), 20u);
  // Types as the exposition format declares them.
  EXPECT_EQ(m.types.at("ltlcg_requests_total"), "counter");
  EXPECT_EQ(m.types.at("ltlcg_request_duration_seconds"), "histogram");
  EXPECT_EQ(m.types.at("ltlcg_translate_duration_seconds"), "histogram");
  EXPECT_EQ(m.types.at("ltlcg_plan_duration_seconds"), "histogram");
  EXPECT_EQ(m.types.at("ltlcg_llm_request_duration_seconds"), "histogram");
  EXPECT_EQ(m.types.at("ltlcg_live_sessions"), "gauge");
  // Requests by method and status code.
  EXPECT_EQ(m.Value("ltlcg_requests_total", {{"method", "Plan"}, {"code", "OK"}}), 2);
  EXPECT_EQ(m.Value("ltlcg_requests_total", {{"method", "Plan"}, {"code", "FAILED_PRECONDITION"}}),
            1);
  EXPECT_EQ(m.Value("ltlcg_requests_total", {{"method", "Translate"}, {"code", "OK"}}), 1);
  EXPECT_EQ(m.Value("ltlcg_requests_total", {{"method", "Translate"}, {"code", "UNAVAILABLE"}}), 1);
  EXPECT_EQ(m.Value("ltlcg_requests_total", {{"method", "UploadMap"}, {"code", "OK"}}), 1);
  EXPECT_EQ(m.Value("ltlcg_requests_total", {{"method", "CreateSession"}, {"code", "OK"}}), 1);
  // Latency histograms: counts, a +Inf bucket equal to the count, a positive sum.
  EXPECT_EQ(m.Value("ltlcg_request_duration_seconds_count", {{"method", "Plan"}}), 3);
  EXPECT_EQ(m.Value("ltlcg_request_duration_seconds_bucket", {{"method", "Plan"}, {"le", "+Inf"}}),
            3);
  EXPECT_GT(m.Value("ltlcg_request_duration_seconds_sum", {{"method", "Plan"}}), 0);
  EXPECT_EQ(m.Value("ltlcg_plan_duration_seconds_count"), 3);
  EXPECT_EQ(m.Value("ltlcg_plans_total", {{"outcome", "infeasible"}}), 1);
  // Automata: built for "F goal" and "F tv", the second "F goal" found in the session map's
  // cache (the Translate above has no start, so it checked no plan and looked nothing up).
  EXPECT_EQ(m.types.at("ltlcg_automaton_cache_lookups_total"), "counter");
  EXPECT_EQ(m.Value("ltlcg_automaton_cache_lookups_total", {{"result", "miss"}}), 2);
  EXPECT_EQ(m.Value("ltlcg_automaton_cache_lookups_total", {{"result", "hit"}}), 1);
  EXPECT_EQ(m.Value("ltlcg_translate_duration_seconds_count"), 2);
  EXPECT_EQ(m.Value("ltlcg_translations_total", {{"status", "OK"}}), 1);
  // Translation attempts: one code generation for "Go to the goal.".
  EXPECT_GE(m.Value("ltlcg_translation_attempts_total"), 1);
  // LLM calls: object identification + code generation succeed, then "Break the LLM." gets
  // HTTP 500 twice (--llm_max_attempts 2): one retry, one failure, by cause.
  EXPECT_GE(m.Value("ltlcg_llm_request_duration_seconds_count"), 3);
  EXPECT_EQ(m.Value("ltlcg_llm_retries_total", {{"cause", "http_5xx"}}), 1);
  EXPECT_EQ(m.Value("ltlcg_llm_failures_total", {{"cause", "http_5xx"}}), 1);
  EXPECT_GE(m.Value("ltlcg_llm_attempts_total", {{"outcome", "ok"}}), 2);
  // Expanded nodes of the searches, live sessions, nothing in flight.
  EXPECT_GT(m.Value("ltlcg_plan_expanded_nodes_sum"), 0);
  EXPECT_GE(m.Value("ltlcg_plan_expanded_nodes_count"), 1);
  EXPECT_EQ(m.Value("ltlcg_plan_expanded_nodes_total"), m.Value("ltlcg_plan_expanded_nodes_sum"));
  EXPECT_EQ(m.Value("ltlcg_live_sessions"), 1);
  EXPECT_EQ(m.Value("ltlcg_inflight_translations"), 0);
  // Every request produced one structured log line with its id, method, code and latency.
  const std::string log = server.process().ReadStderr();
  EXPECT_NE(log.find(R"("method":"Plan","code":"FAILED_PRECONDITION","latency_ms":)"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find(R"("request_id":")"), std::string::npos);
}

}  // namespace
}  // namespace ltlcg::server_test
