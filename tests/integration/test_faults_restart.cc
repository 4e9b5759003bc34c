// ltlcg-server killed with SIGKILL while a stream of uploads is running, then restarted on the
// same --session_dir: every acknowledged upload is there, byte-identical. One uploader per
// session uploads maps one after another, so each session has exactly one candidate state
// after the crash: its last acknowledged upload, or the one in flight at the kill if the
// server had already made it durable (never anything older, never a mix). Checked three ways:
// GetSession's MapInfo equals the upload's acknowledged MapInfo field for field, the record
// file on disk holds the upload's canonical map JSON byte for byte, and a plan on the restored
// map costs what it did before. Temporary (half-written) files and damaged records planted in
// the directory never load, and the server says which records it skipped.
#include <atomic>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "core/map/map_json.h"
#include "nlohmann/json.hpp"
#include "tests/integration/support/server_fixture.h"

namespace ltlcg::server_test {
namespace {

// A free w x 3 strip, 0.5 m cells, goal at the east end: the width identifies the upload.
std::string Strip(int w) {
  return absl::StrCat(R"({"resolution":0.5,"origin":{"x":0,"y":0},"width":)", w,
                      R"(,"height":3,"classes":[{"id":0,"name":"free","traversable":true}],)",
                      R"("cells":[)", absl::StrJoin(std::vector<int>(w * 3, 0), ","),
                      R"(],"objects":[{"name":"goal","cells":[{"col":)", w - 1,
                      R"(,"row":1}],"radius":0}]})");
}

// What the session store persists for an upload: the canonical map JSON.
std::string Canonical(const std::string& json) {
  auto grid = map::ParseMapJson(json);
  EXPECT_TRUE(grid.ok()) << grid.status();
  return grid.ok() ? map::MapToJson(*grid) : "";
}

// The body of a record file ("LTLCG-RECORD v1 <n> <fnv>\n<body>"), parsed.
nlohmann::json RecordBody(const std::string& path) {
  const std::string data = ReadFile(path);
  const auto eol = data.find('\n');
  if (eol == std::string::npos) return nullptr;
  return nlohmann::json::parse(data.substr(eol + 1), nullptr, /*allow_exceptions=*/false);
}

struct Upload {
  int width = 0;
  pb::MapInfo acked;  // the response's MapInfo
};

struct SessionLog {
  std::optional<Upload> last_acked;
  std::optional<int> in_flight;  // width of the upload sent but not (yet) acknowledged
};

TEST(ServerCrash, KillDuringUploadStreamsLosesNothingAcknowledged) {
  TempDir dir;
  ServerOptions opts{.with_llm = false, .session_subdir = "sessions"};
  std::map<std::string, SessionLog> logs;
  std::string session_dir;
  int acks_before_kill = 0;
  {
    Server server(dir, opts);
    ASSERT_TRUE(server.ok());
    session_dir = server.session_dir();
    std::vector<std::string> ids;
    for (int i = 0; i < 3; ++i) {
      pb::Session s;
      ASSERT_TRUE(server.stub().CreateSession(Ctx().get(), {}, &s).ok());
      ids.push_back(s.session_id());
      logs[s.session_id()];
    }
    std::mutex mu;
    std::atomic<bool> killed{false};
    std::atomic<int> acks{0};
    std::vector<std::thread> uploaders;
    for (int t = 0; t < 3; ++t) {
      uploaders.emplace_back([&, t] {
        const std::string& id = ids[t];
        // Own channel per uploader: a stream of uploads, one at a time, mixing the unary and
        // the client-streaming upload.
        auto stub = pb::PlannerService::NewStub(server.NewChannel());
        for (int k = 0; !killed; ++k) {
          const int width = 4 + t + 3 * k;
          {
            std::lock_guard<std::mutex> lock(mu);
            if (killed) break;
            logs[id].in_flight = width;
          }
          const std::string json = Strip(width);
          pb::UploadMapResponse resp;
          grpc::Status st;
          if (k % 2 == 0) {
            pb::UploadMapRequest up;
            up.set_session_id(id);
            up.set_grid_json(json);
            st = stub->UploadMap(Ctx(5s).get(), up, &resp);
          } else {
            auto ctx = Ctx(5s);
            auto writer = stub->UploadMapStream(ctx.get(), &resp);
            pb::UploadMapChunk chunk;
            chunk.mutable_header()->set_session_id(id);
            chunk.mutable_header()->set_total_bytes(json.size());
            for (std::size_t off = 0; off < json.size(); off += 64) {
              chunk.set_data(json.substr(off, 64));
              if (!writer->Write(chunk)) break;
              chunk.clear_header();
            }
            writer->WritesDone();
            st = writer->Finish();
          }
          std::lock_guard<std::mutex> lock(mu);
          if (killed) break;  // an answer after the kill snapshot is not counted either way
          if (!st.ok()) {
            ADD_FAILURE() << "upload failed before the kill: " << st.error_message();
            break;
          }
          logs[id].last_acked = Upload{width, resp.map()};
          logs[id].in_flight.reset();
          ++acks;
        }
      });
    }
    // Let every session get a few acknowledged uploads, then kill -9 mid-stream.
    for (int i = 0; i < 200 && acks < 12; ++i) std::this_thread::sleep_for(20ms);
    std::this_thread::sleep_for(100ms);
    {
      std::lock_guard<std::mutex> lock(mu);
      server.Kill();
      killed = true;
      acks_before_kill = acks;
    }
    for (auto& u : uploaders) u.join();
  }
  ASSERT_GE(logs.size(), 3u);

  // Plant a half-written record of a new session (a temporary file the crash left behind),
  // a truncated record and a record with a flipped byte, both under valid session names.
  const std::string some_record = absl::StrCat(session_dir, "/", logs.begin()->first, ".session");
  const std::string whole = ReadFile(some_record);
  ASSERT_FALSE(whole.empty());
  const std::string tmp_name = absl::StrCat(".", std::string(32, 'a'), ".session.tmp.99.0");
  std::ofstream(session_dir + "/" + tmp_name, std::ios::binary) << whole;
  std::ofstream(absl::StrCat(session_dir, "/", std::string(32, 'b'), ".session"), std::ios::binary)
      << whole.substr(0, whole.size() / 2);
  std::string flipped = whole;
  flipped[flipped.size() - 10] ^= 1;
  std::ofstream(absl::StrCat(session_dir, "/", std::string(32, 'c'), ".session"), std::ios::binary)
      << flipped;

  Server server(dir, opts);
  ASSERT_TRUE(server.ok());
  pb::ListSessionsResponse list;
  ASSERT_TRUE(server.stub().ListSessions(Ctx().get(), {}, &list).ok());
  EXPECT_EQ(list.sessions_size(), 3) << "only the three real sessions load";
  EXPECT_FALSE(std::filesystem::exists(session_dir + "/" + tmp_name))
      << "the temporary file is removed at start-up";
  const std::string err = server.process().ReadStderr();
  EXPECT_NE(err.find(std::string(32, 'b')), std::string::npos) << err;
  EXPECT_NE(err.find(std::string(32, 'c')), std::string::npos) << err;

  int acked_uploads = 0, in_flight_uploads = 0;
  for (const auto& [id, log] : logs) {
    pb::GetSessionRequest get;
    get.set_session_id(id);
    pb::Session s;
    ASSERT_TRUE(server.stub().GetSession(Ctx().get(), get, &s).ok()) << "session " << id << " lost";
    if (!log.last_acked && !log.in_flight) continue;
    ASSERT_TRUE(s.has_map() || !log.last_acked) << "acknowledged map of " << id << " lost";
    if (!s.has_map()) continue;
    // The restored map is the last acknowledged one, or the one in flight at the kill.
    const int width = s.map().width();
    const bool is_acked = log.last_acked && width == log.last_acked->width;
    const bool is_in_flight = log.in_flight && width == *log.in_flight;
    ASSERT_TRUE(is_acked || is_in_flight)
        << "session " << id << " restored width " << width << "; acknowledged "
        << (log.last_acked ? log.last_acked->width : -1) << ", in flight "
        << log.in_flight.value_or(-1);
    if (is_acked) {
      ++acked_uploads;
      EXPECT_EQ(s.map().SerializeAsString(), log.last_acked->acked.SerializeAsString())
          << "MapInfo after restart:\n"
          << s.map().DebugString() << "acknowledged:\n"
          << log.last_acked->acked.DebugString();
    } else {
      ++in_flight_uploads;
      EXPECT_EQ(s.map().version(), (log.last_acked ? log.last_acked->acked.version() : 0) + 1);
    }
    // Byte-identical on disk: the record's map is the upload's canonical JSON.
    const nlohmann::json body = RecordBody(absl::StrCat(session_dir, "/", id, ".session"));
    ASSERT_TRUE(body.is_object() && body.contains("map"));
    EXPECT_EQ(body["map"].get<std::string>(), Canonical(Strip(width)));
    // And it plans as before: from the west end to the goal, (width - 1) cells of 0.5 m.
    pb::PlanRequest p;
    p.set_session_id(id);
    p.set_formula("F goal");
    p.mutable_start()->mutable_cell()->set_col(0);
    p.mutable_start()->mutable_cell()->set_row(1);
    pb::PlanResponse pr;
    ASSERT_TRUE(server.stub().Plan(Ctx().get(), p, &pr).ok());
    EXPECT_DOUBLE_EQ(pr.cost(), (width - 1) * 0.5);
  }
  // Each session kept its last acknowledged upload or the one made durable just before the
  // kill (counted apart, for the log); the kill came after enough acknowledgements to matter.
  EXPECT_GE(acks_before_kill, 6) << "the kill came too early to test anything";
  std::printf("restored: %d last acknowledged, %d in flight at the kill; %d acknowledged\n",
              acked_uploads, in_flight_uploads, acks_before_kill);
}

}  // namespace
}  // namespace ltlcg::server_test
