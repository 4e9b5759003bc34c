// Shared set-up of the ltlcg-server integration tests (test_server_*.cc): starts
// ltlcg-mock-llm and ltlcg-server on loopback ports (port 0, read back from their stdout),
// gives a PlannerService stub, and small helpers (temporary directories, a test map, a raw
// HTTP GET for /metrics). Header-only so each test binary stays one source file.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "grpcpp/grpcpp.h"
#include "gtest/gtest.h"
#include "ltlcodegen/v1/planner.grpc.pb.h"
#include "tests/integration/support/process.h"

namespace ltlcg::server_test {

namespace pb = ::ltlcodegen::v1;
using namespace std::chrono_literals;

inline std::string Bin(const std::string& name) { return std::string(LTLCG_BIN_DIR) + "/" + name; }

class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/ltlcg-it-XXXXXX";
    path_ = ::mkdtemp(tmpl) ? tmpl : "/tmp";
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::string& path() const { return path_; }
  std::string File(const std::string& name, const std::string& content) const {
    const std::string p = path_ + "/" + name;
    std::ofstream(p, std::ios::binary | std::ios::trunc) << content;
    return p;
  }

 private:
  std::string path_;
};

// A 20 x 10 room, 1 m cells. Classes: free, wall (the border), hazard (traversable, radius 0,
// the cells of `hazard_cells`). Objects: goal at (17, 5), dock at (2, 7), radius 0.
// Propositions in map order: hazard, goal, dock (so object_1 = hazard, object_2 = goal).
inline std::string RoomMap(const std::vector<std::pair<int, int>>& hazard_cells = {
                               {10, 4}, {10, 5}, {10, 6}}) {
  const int w = 20, h = 10;
  std::vector<int> cells(w * h, 0);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (r == 0 || c == 0 || r == h - 1 || c == w - 1) cells[r * w + c] = 1;
    }
  }
  for (auto [c, r] : hazard_cells) cells[r * w + c] = 2;
  return absl::StrCat(
      R"({"resolution":1,"origin":{"x":0,"y":0},"width":20,"height":10,"classes":[)",
      R"({"id":0,"name":"free","traversable":true},)",
      R"({"id":1,"name":"wall","traversable":false,"radius":0},)",
      R"({"id":2,"name":"hazard","traversable":true,"radius":0}],"cells":[)",
      absl::StrJoin(cells, ","),
      R"(],"objects":[{"name":"goal","cells":[{"col":17,"row":5}],"radius":0},)",
      R"({"name":"dock","cells":[{"col":2,"row":7}],"radius":0}]})");
}

// Mock-LLM fixtures for the room: "Go to the goal." translates to F goal in two calls
// (object identification, then code generation); "Slowly go to the goal." answers after 3 s;
// "Break the LLM." gets HTTP 500 on every attempt.
inline std::string RoomFixtures() {
  return R"({"match":["Input text: Go to the goal.\n","Output text:"],"responses":["Go to object_2."]}
{"match":["def question():\n    \"\"\"\n    Go to object_2.\n"],"responses":["```python\ndef question():\n    \"\"\"\n    Go to object_2.\n    \"\"\"\n    goal = ap(\"object_2\")  # at(object_2)\n    return ltl_eventually(goal)\n```"]}
{"match":["Input text: Slowly go to the goal.\n"],"responses":[{"delay_ms":3000,"content":"Go to object_2."}]}
{"match":["Input text: Break the LLM.\n"],"responses":[{"status":500}]}
)";
}

// Tests write ServerOptions{.with_llm = false, .flags = {...}}; GCC 12 warns about the
// designated fields left to their default member initializers, which is the intent here.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
struct ServerOptions {
  bool with_llm = true;
  std::vector<std::string> flags;  // extra ltlcg-server flags
  std::vector<std::pair<std::string, std::string>> env;
};

// One ltlcg-server (plus its mock LLM) for a test.
class Server {
 public:
  explicit Server(const TempDir& dir, ServerOptions options = {}) : dir_(dir), options_(options) {
    if (options_.with_llm) {
      const std::string fixtures = dir.File("fixtures.jsonl", RoomFixtures());
      auto llm = testing::Process::Start({{Bin("ltlcg-mock-llm"), "--port", "0", "--fixtures",
                                           fixtures, "--log", dir.path() + "/llm-log.jsonl"}});
      EXPECT_TRUE(llm.ok()) << llm.status();
      if (!llm.ok()) return;
      llm_ = std::move(*llm);
      auto port = llm_->WaitForListeningPort(20s);
      EXPECT_TRUE(port.ok()) << port.status();
      llm_port_ = port.ok() ? *port : 0;
    }
    Start();
  }

  void Start() {
    std::vector<std::string> args = {Bin("ltlcg-server"),
                                     "--listen",
                                     "127.0.0.1:0",
                                     "--metrics_listen",
                                     "127.0.0.1:0",
                                     "--prompt_dir",
                                     std::string(LTLCG_SOURCE_DIR) + "/prompts",
                                     "--llm_max_attempts",
                                     "2",
                                     "--llm_initial_backoff",
                                     "10ms"};
    if (options_.with_llm) {
      args.push_back("--llm_url");
      args.push_back(absl::StrCat("http://127.0.0.1:", llm_port_, "/v1"));
      args.push_back("--llm_model");
      args.push_back("mock");
    }
    args.insert(args.end(), options_.flags.begin(), options_.flags.end());
    testing::ProcessOptions po;
    po.args = args;
    po.env = options_.env;
    auto p = testing::Process::Start(po);
    ASSERT_TRUE(p.ok()) << p.status();
    server_ = std::move(*p);
    auto port = server_->WaitForListeningPort(30s);
    ASSERT_TRUE(port.ok()) << port.status();
    port_ = *port;
    auto m = server_->WaitForLine(R"(metrics listening on 127\.0\.0\.1:([0-9]+))", 10s);
    ASSERT_TRUE(m.ok()) << m.status();
    metrics_port_ = std::stoi((*m)[1]);
    channel_ =
        grpc::CreateChannel(absl::StrCat("127.0.0.1:", port_), grpc::InsecureChannelCredentials());
    stub_ = pb::PlannerService::NewStub(channel_);
  }

  // SIGTERM and wait; returns the exit status.
  testing::ExitStatus Stop(std::chrono::milliseconds grace = 15s) {
    return server_->Terminate(grace);
  }
  testing::ExitStatus Kill() { return server_->Kill(); }

  pb::PlannerService::Stub& stub() { return *stub_; }
  std::shared_ptr<grpc::Channel> channel() { return channel_; }
  testing::Process& process() { return *server_; }
  int port() const { return port_; }
  int metrics_port() const { return metrics_port_; }
  std::string LlmLog() const {
    std::ifstream in(dir_.path() + "/llm-log.jsonl");
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }

 private:
  const TempDir& dir_;
  ServerOptions options_;
  std::unique_ptr<testing::Process> llm_, server_;
  int llm_port_ = 0, port_ = 0, metrics_port_ = 0;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<pb::PlannerService::Stub> stub_;
};

inline std::unique_ptr<grpc::ClientContext> Ctx(std::chrono::milliseconds timeout = 20s,
                                                const std::string& token = "") {
  auto ctx = std::make_unique<grpc::ClientContext>();
  ctx->set_deadline(std::chrono::system_clock::now() + timeout);
  if (!token.empty()) ctx->AddMetadata("authorization", "Bearer " + token);
  return ctx;
}

// Creates a session holding RoomMap(); returns its id.
inline std::string NewRoomSession(pb::PlannerService::Stub& stub, const std::string& map_json,
                                  const std::string& token = "") {
  pb::CreateSessionRequest create;
  create.set_name("room");
  pb::Session session;
  grpc::Status s = stub.CreateSession(Ctx(20s, token).get(), create, &session);
  EXPECT_TRUE(s.ok()) << s.error_message();
  pb::UploadMapRequest up;
  up.set_session_id(session.session_id());
  up.set_grid_json(map_json);
  pb::UploadMapResponse resp;
  s = stub.UploadMap(Ctx(20s, token).get(), up, &resp);
  EXPECT_TRUE(s.ok()) << s.error_message();
  return session.session_id();
}

// GET http://127.0.0.1:port/path (HTTP/1.0); the body, or "" on failure.
inline std::string HttpGet(int port, const std::string& path) {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return "";
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string out;
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) {
    const std::string req = "GET " + path + " HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n";
    if (::write(fd, req.data(), req.size()) == static_cast<ssize_t>(req.size())) {
      char buf[4096];
      ssize_t n;
      while ((n = ::read(fd, buf, sizeof buf)) > 0) out.append(buf, n);
    }
  }
  ::close(fd);
  auto body = out.find("\r\n\r\n");
  return body == std::string::npos ? "" : out.substr(body + 4);
}

}  // namespace ltlcg::server_test
