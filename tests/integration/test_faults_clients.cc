// Misbehaving clients against a running ltlcg-server: a client that disconnects in the middle
// of a client-streaming upload (map bytes, point clouds) or of Execute, one that cancels a
// translation while the LLM (ltlcg-mock-llm, a test tool) is still answering, and requests
// over every limit (message size, instruction length, formula bytes and nodes, map cells,
// concurrent translations, number of sessions). Each time: the status the contract names,
// the session unchanged (same map version and plan as before), nothing left in flight, and the
// server still answers. At the end the server stops cleanly; in the ASan+UBSan CI job its exit
// also runs LeakSanitizer, so anything these aborted calls leaked fails the test.
#include <thread>

#include "absl/strings/match.h"
#include "nlohmann/json.hpp"
#include "tests/integration/support/server_fixture.h"

namespace ltlcg::server_test {
namespace {

constexpr int kMaxSessions = 6;

class ClientFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    server_ = new Server(
        *dir_, {.flags = {"--max_map_cells", "5000", "--max_formula_nodes", "50",
                          "--max_formula_bytes", "400", "--max_instruction_bytes", "200",
                          "--max_message_bytes", "1048576", "--max_concurrent_translations", "1",
                          "--max_sessions", std::to_string(kMaxSessions)}});
    if (server_->ok()) session_ = NewRoomSession(server_->stub(), RoomMap());
  }
  static void TearDownTestSuite() {
    if (server_->ok()) {
      server_->ExpectCleanStop();  // nothing these aborted calls left behind leaks or races
    }
    delete server_;
    delete dir_;
  }
  void SetUp() override {
    ASSERT_TRUE(server_->ok());
    ASSERT_FALSE(session_.empty());
  }
  static pb::PlannerService::Stub& stub() { return server_->stub(); }

  static pb::Session GetSession(const std::string& id) {
    pb::GetSessionRequest get;
    get.set_session_id(id);
    pb::Session s;
    grpc::Status st = stub().GetSession(Ctx().get(), get, &s);
    EXPECT_TRUE(st.ok()) << st.error_message();
    return s;
  }
  // The room session's plan for F goal from (2, 2): what every fault must leave unchanged.
  static pb::PlanResponse PlanGoal() {
    pb::PlanRequest p;
    p.set_session_id(session_);
    p.set_formula("F goal & G !hazard");
    p.mutable_start()->mutable_cell()->set_col(2);
    p.mutable_start()->mutable_cell()->set_row(2);
    pb::PlanResponse pr;
    grpc::Status st = stub().Plan(Ctx(5s).get(), p, &pr);
    EXPECT_TRUE(st.ok()) << st.error_message();
    return pr;
  }
  // Same map version, same plan, nothing in flight.
  static void ExpectSessionUnchanged(std::int64_t version, double cost) {
    EXPECT_EQ(GetSession(session_).map().version(), version);
    EXPECT_DOUBLE_EQ(PlanGoal().cost(), cost);
    double inflight = -1;
    for (int i = 0; i < 50 && inflight != 0; ++i) {
      if (i > 0) std::this_thread::sleep_for(100ms);
      inflight = ScrapeMetrics(*server_).Value("ltlcg_inflight_translations");
    }
    EXPECT_EQ(inflight, 0);
  }

  static TempDir* dir_;
  static Server* server_;
  static std::string session_;
};
TempDir* ClientFaults::dir_ = nullptr;
Server* ClientFaults::server_ = nullptr;
std::string ClientFaults::session_;

TEST_F(ClientFaults, DisconnectMidMapStreamKeepsTheOldMap) {
  const std::int64_t version = GetSession(session_).map().version();
  const double cost = PlanGoal().cost();
  const std::string json = RoomMap({});  // a different map: no hazard
  for (int round = 0; round < 3; ++round) {
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + 20s);
    pb::UploadMapResponse resp;
    auto writer = stub().UploadMapStream(&ctx, &resp);
    pb::UploadMapChunk chunk;
    chunk.mutable_header()->set_session_id(session_);
    chunk.mutable_header()->set_format(pb::MAP_FORMAT_GRID_JSON);
    chunk.set_data(json.substr(0, 100));
    ASSERT_TRUE(writer->Write(chunk));
    chunk.clear_header();
    chunk.set_data(json.substr(100, 200 * round));
    writer->Write(chunk);
    ctx.TryCancel();  // the client goes away before WritesDone
    EXPECT_EQ(writer->Finish().error_code(), grpc::StatusCode::CANCELLED);
  }
  ExpectSessionUnchanged(version, cost);
}

TEST_F(ClientFaults, DisconnectMidPointCloudKeepsTheOldMap) {
  const std::int64_t version = GetSession(session_).map().version();
  const double cost = PlanGoal().cost();
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + 20s);
  pb::UploadMapResponse resp;
  auto writer = stub().StreamPointCloud(&ctx, &resp);
  pb::PointCloudChunk chunk;
  chunk.set_session_id(session_);
  chunk.mutable_options()->set_voxel_size(0.25);
  auto* scan = chunk.add_scans();
  scan->mutable_origin()->set_z(1);
  for (int i = 0; i < 200; ++i) {
    auto* p = scan->add_points();
    p->set_x(2 + 0.01f * i);
    p->set_y(1);
    p->set_z(0.5f);
  }
  ASSERT_TRUE(writer->Write(chunk));
  chunk.clear_session_id();  // later chunks carry scans only
  chunk.clear_options();
  writer->Write(chunk);
  ctx.TryCancel();
  EXPECT_EQ(writer->Finish().error_code(), grpc::StatusCode::CANCELLED);
  ExpectSessionUnchanged(version, cost);
}

TEST_F(ClientFaults, DisconnectMidExecuteLeavesTheSessionUsable) {
  const std::int64_t version = GetSession(session_).map().version();
  const double cost = PlanGoal().cost();
  for (int round = 0; round < 3; ++round) {
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + 20s);
    auto stream = stub().Execute(&ctx);
    pb::ExecuteRequest r;
    r.mutable_start()->set_session_id(session_);
    r.mutable_start()->set_formula("F goal & G !hazard");
    ASSERT_TRUE(stream->Write(r));
    pb::ExecuteRequest odo;
    odo.mutable_odometry()->set_x(2.5);
    odo.mutable_odometry()->set_y(2.5);
    ASSERT_TRUE(stream->Write(odo));
    pb::ExecuteUpdate first;
    ASSERT_TRUE(stream->Read(&first));
    EXPECT_EQ(first.event(), pb::EXECUTE_EVENT_PLAN);
    for (int i = 0; i < round * 5; ++i) {
      odo.mutable_odometry()->set_x(2.5 + 0.2 * i);
      odo.mutable_odometry()->set_t(0.1 * i);
      stream->Write(odo);
    }
    ctx.TryCancel();  // mid-run, without WritesDone
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::CANCELLED);
  }
  ExpectSessionUnchanged(version, cost);
}

TEST_F(ClientFaults, CancelMidTranslationFreesTheSlot) {
  const std::int64_t version = GetSession(session_).map().version();
  const double cost = PlanGoal().cost();
  const std::size_t log_before = server_->process().ReadStderr().size();
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + 20s);
  pb::TranslateRequest req;
  req.set_session_id(session_);
  req.set_instruction("Slowly go to the goal.");  // the mock answers after 3 s
  pb::TranslateResponse resp;
  std::thread canceller([&] {
    std::this_thread::sleep_for(300ms);
    ctx.TryCancel();
  });
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(stub().Translate(&ctx, req, &resp).error_code(), grpc::StatusCode::CANCELLED);
  canceller.join();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 2500ms);
  // The server noticed: it ended the call as cancelled, before the LLM's reply (3 s) would
  // have ended it, so the slot was free at once, not when the reply came.
  std::string line, translations;
  for (int i = 0; i < 50 && line.empty(); ++i) {
    if (i > 0) std::this_thread::sleep_for(100ms);
    translations.clear();
    const std::string log = server_->process().ReadStderr().substr(log_before);
    for (absl::string_view l : absl::StrSplit(log, '\n')) {
      if (!absl::StrContains(l, "\"method\":\"Translate\"")) continue;
      absl::StrAppend(&translations, l, "\n");
      if (absl::StrContains(l, "\"code\":\"CANCELLED\"")) line = std::string(l);
    }
  }
  ASSERT_FALSE(line.empty()) << "the server never logged the translation as cancelled:\n"
                             << translations;
  const auto latency = nlohmann::json::parse(line).at("latency_ms").get<double>();
  EXPECT_LT(latency, 2500) << line;
  EXPECT_NE(line.find("cancelled by the client"), std::string::npos) << line;
  ExpectSessionUnchanged(version, cost);
  // With --max_concurrent_translations 1 the slot is free again: a translation runs.
  pb::TranslateRequest ok;
  ok.set_session_id(session_);
  ok.set_instruction("Go to the goal.");
  grpc::Status st = stub().Translate(Ctx().get(), ok, &resp);
  EXPECT_TRUE(st.ok()) << st.error_message();
  EXPECT_EQ(resp.status(), pb::TRANSLATION_STATUS_OK) << resp.message();
  EXPECT_EQ(resp.rephrased(), "Go to object_2.");  // the mock's answer (which object it is
                                                   // depends on RoomMap's class table)
}

TEST_F(ClientFaults, SecondTranslationOverTheConcurrencyLimitIsRefused) {
  pb::TranslateRequest slow;
  slow.set_session_id(session_);
  slow.set_instruction("Slowly go to the goal.");
  grpc::Status slow_status;
  std::thread first([&] {
    pb::TranslateResponse r;
    slow_status = stub().Translate(Ctx(20s).get(), slow, &r);
  });
  // Wait until the first one holds the only slot (its LLM reply takes 3 s).
  double inflight = 0;
  for (int i = 0; i < 200 && inflight != 1; ++i) {
    if (i > 0) std::this_thread::sleep_for(10ms);
    inflight = ScrapeMetrics(*server_).Value("ltlcg_inflight_translations");
  }
  if (inflight != 1) {
    first.join();
    FAIL() << "the slow translation never started";
  }
  pb::TranslateRequest second;
  second.set_session_id(session_);
  second.set_instruction("Go to the goal.");
  pb::TranslateResponse r;
  EXPECT_EQ(stub().Translate(Ctx().get(), second, &r).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  // Plan with a formula needs no translation slot.
  EXPECT_GT(PlanGoal().cost(), 0);
  first.join();
  EXPECT_TRUE(slow_status.ok()) << slow_status.error_message();
}

TEST_F(ClientFaults, RequestsOverTheLimitsChangeNothing) {
  const std::int64_t version = GetSession(session_).map().version();
  const double cost = PlanGoal().cost();
  pb::UploadMapResponse up_resp;
  // Message size: a 2 MiB upload against --max_message_bytes 1 MiB.
  pb::UploadMapRequest big;
  big.set_session_id(session_);
  big.set_grid_json(std::string(2 << 20, ' ') + RoomMap());
  EXPECT_EQ(stub().UploadMap(Ctx().get(), big, &up_resp).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  // Map cells: 100 x 100 against --max_map_cells 5000.
  pb::UploadMapRequest cells;
  cells.set_session_id(session_);
  cells.set_grid_json(
      absl::StrCat(R"({"resolution":1,"origin":{"x":0,"y":0},"width":100,"height":100,"classes":[)",
                   R"({"id":0,"name":"free","traversable":true}],"cells":[)",
                   absl::StrJoin(std::vector<int>(100 * 100, 0), ","), "]}"));
  EXPECT_EQ(stub().UploadMap(Ctx().get(), cells, &up_resp).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  // A map stream announcing more bytes than it sends, and a stream over the byte budget.
  {
    grpc::ClientContext ctx;
    auto writer = stub().UploadMapStream(&ctx, &up_resp);
    pb::UploadMapChunk chunk;
    chunk.mutable_header()->set_session_id(session_);
    chunk.mutable_header()->set_total_bytes(RoomMap().size() + 1);
    chunk.set_data(RoomMap());
    writer->Write(chunk);
    writer->WritesDone();
    EXPECT_EQ(writer->Finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  }
  // Instruction length: 201 bytes against --max_instruction_bytes 200.
  pb::TranslateRequest tr;
  tr.set_session_id(session_);
  tr.set_instruction(std::string(201, 'a'));
  pb::TranslateResponse tresp;
  EXPECT_EQ(stub().Translate(Ctx().get(), tr, &tresp).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  pb::PlanRequest pi;
  pi.set_session_id(session_);
  pi.set_instruction(std::string(201, 'a'));
  pi.mutable_start()->mutable_cell()->set_col(2);
  pi.mutable_start()->mutable_cell()->set_row(2);
  pb::PlanResponse presp;
  EXPECT_EQ(stub().Plan(Ctx().get(), pi, &presp).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  // Formula bytes (401 > 400) and nodes (X^60 goal: 61 nodes > 50, in 124 bytes).
  pb::PlanRequest pf = pi;
  pf.set_formula("F goal" + std::string(395, ' '));
  EXPECT_EQ(stub().Plan(Ctx().get(), pf, &presp).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  std::string nested = "goal";
  for (int i = 0; i < 60; ++i) nested = "X " + nested;
  pf.set_formula(nested);
  EXPECT_EQ(stub().Plan(Ctx().get(), pf, &presp).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  // Execute with an oversize formula ends the stream with the same code.
  {
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + 20s);
    auto stream = stub().Execute(&ctx);
    pb::ExecuteRequest r;
    r.mutable_start()->set_session_id(session_);
    r.mutable_start()->set_formula(pf.formula());
    stream->Write(r);
    pb::ExecuteRequest odo;
    odo.mutable_odometry()->set_x(2.5);
    odo.mutable_odometry()->set_y(2.5);
    stream->Write(odo);
    stream->WritesDone();
    pb::ExecuteUpdate u;
    while (stream->Read(&u)) {
    }
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  }
  ExpectSessionUnchanged(version, cost);
}

TEST_F(ClientFaults, SessionLimitRefusesThenRecoversAfterADelete) {
  pb::ListSessionsResponse list;
  ASSERT_TRUE(stub().ListSessions(Ctx().get(), {}, &list).ok());
  std::vector<std::string> created;
  pb::Session s;
  for (int i = list.sessions_size(); i < kMaxSessions; ++i) {
    ASSERT_TRUE(stub().CreateSession(Ctx().get(), {}, &s).ok());
    created.push_back(s.session_id());
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(stub().CreateSession(Ctx().get(), {}, &s).error_code(),
              grpc::StatusCode::RESOURCE_EXHAUSTED);
  }
  ASSERT_TRUE(stub().ListSessions(Ctx().get(), {}, &list).ok());
  EXPECT_EQ(list.sessions_size(), kMaxSessions);
  EXPECT_EQ(ScrapeMetrics(*server_).Value("ltlcg_live_sessions"), kMaxSessions);
  ASSERT_FALSE(created.empty());
  pb::DeleteSessionRequest del;
  del.set_session_id(created.back());
  pb::DeleteSessionResponse dr;
  ASSERT_TRUE(stub().DeleteSession(Ctx().get(), del, &dr).ok());
  ASSERT_TRUE(stub().CreateSession(Ctx().get(), {}, &s).ok());
  created.back() = s.session_id();
  for (const auto& id : created) {
    del.set_session_id(id);
    EXPECT_TRUE(stub().DeleteSession(Ctx().get(), del, &dr).ok());
  }
  EXPECT_GT(PlanGoal().cost(), 0);  // the room session was never affected
}

}  // namespace
}  // namespace ltlcg::server_test
