// Shared set-up of the ltlcg-server integration tests (test_server_*.cc, test_robot_sim.cc and
// fault tests): starts ltlcg-mock-llm and ltlcg-server on free loopback ports (port 0, read back
// from their stdout) with the flags, fixtures, environment, session directory and auth token a
// test asks for; gives channels and PlannerService stubs with or without the token; restarts,
// SIGTERMs or SIGKILLs the server; scrapes and parses /metrics (Prometheus text format).
// Header-only so each test binary stays one source file (plus support/process.cc).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "grpcpp/grpcpp.h"
#include "gtest/gtest.h"
#include "ltlcodegen/v1/planner.grpc.pb.h"
#include "tests/integration/support/process.h"

namespace ltlcg::server_test {

namespace pb = ::ltlcodegen::v1;
using namespace std::chrono_literals;

inline std::string Bin(const std::string& name) { return std::string(LTLCG_BIN_DIR) + "/" + name; }

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// A tool run to its end: exit status and everything it printed.
struct ToolRun {
  testing::ExitStatus status;
  std::string out, err;
};

// Starts args[0] with args, waits up to `timeout` for it to exit (then SIGKILLs it) and
// collects its output; failing to start it fails the test and gives an empty ToolRun.
inline ToolRun RunTool(const std::vector<std::string>& args,
                       std::chrono::milliseconds timeout = 60s) {
  ToolRun r;
  auto p = testing::Process::Start({args});
  EXPECT_TRUE(p.ok()) << p.status();
  if (!p.ok()) return r;
  auto st = (*p)->Wait(timeout);
  if (!st) st = (*p)->Kill();
  r.status = *st;
  r.out = (*p)->ReadStdout();
  r.err = (*p)->ReadStderr();
  return r;
}

// A fresh directory under $TMPDIR (or /tmp), removed with everything in it.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string tmpl = absl::StrCat(base && *base ? base : "/tmp", "/ltlcg-it-XXXXXX");
    if (::mkdtemp(tmpl.data()) == nullptr) ADD_FAILURE() << "mkdtemp failed";
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  // Writes `content` to path()/name (truncating); returns the file's path.
  std::string File(const std::string& name, const std::string& content) const {
    const std::string p = path_ + "/" + name;
    std::ofstream(p, std::ios::binary | std::ios::trunc) << content;
    return p;
  }

 private:
  std::string path_;
};

// A 20 x 10 room, 1 m cells. Classes: free, null (the walls of the border: reserved, so no
// proposition), hazard (traversable, radius 0, the cells of `hazard_cells`). Objects: goal at
// (17, 5), dock at (2, 7), radius 0. Propositions in map order: hazard, goal, dock (so
// object_1 = hazard, object_2 = goal), also when no cell is a hazard (it then never holds).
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
      R"({"id":1,"name":"null","traversable":false,"radius":0},)",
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

// ltlcg-mock-llm on a free loopback port, answering from `fixtures` (JSONL text) and logging
// every request to log_path(). A test and demo tool, not a language model.
class MockLlm {
 public:
  MockLlm(const TempDir& dir, const std::string& fixtures, const std::string& tag = "llm")
      : log_path_(dir.path() + "/" + tag + "-log.jsonl") {
    const std::string file = dir.File(tag + "-fixtures.jsonl", fixtures);
    auto p = testing::Process::Start(
        {{Bin("ltlcg-mock-llm"), "--port", "0", "--fixtures", file, "--log", log_path_}});
    EXPECT_TRUE(p.ok()) << p.status();
    if (!p.ok()) return;
    process_ = std::move(*p);
    auto port = process_->WaitForListeningPort(20s);
    EXPECT_TRUE(port.ok()) << port.status();
    port_ = port.ok() ? *port : 0;
  }
  bool ok() const { return port_ > 0; }
  int port() const { return port_; }
  std::string url() const { return absl::StrCat("http://127.0.0.1:", port_, "/v1"); }
  std::string Log() const { return ReadFile(log_path_); }
  testing::Process& process() { return *process_; }

 private:
  std::string log_path_;
  std::unique_ptr<testing::Process> process_;
  int port_ = 0;
};

// Tests write ServerOptions{.with_llm = false, .flags = {...}}; GCC 12 warns about the
// designated fields left to their default member initializers, which is the intent here.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
struct ServerOptions {
  // Start a mock LLM answering `llm_fixtures` and point --llm_url at it. Without it the server
  // has no LLM (unless `flags` names one).
  bool with_llm = true;
  std::string llm_fixtures = RoomFixtures();
  std::vector<std::string> flags = {};  // extra ltlcg-server flags
  std::vector<std::pair<std::string, std::string>> env = {};
  // Non-empty: the server runs with --session_dir <TempDir>/<session_subdir>.
  std::string session_subdir = {};
  // Non-empty: written to a file passed as --auth_token_file; Ctx() then sends it.
  std::string auth_token = {};
};

// One ltlcg-server (plus its mock LLM) for a test. Every Start() is a new process with the same
// options (so a restart finds the same session directory), on a new port unless asked for the
// old one (clients that must find the restarted server where they left it).
class Server {
 public:
  explicit Server(const TempDir& dir, ServerOptions options = {})
      : dir_(dir), options_(std::move(options)) {
    if (options_.with_llm) {
      llm_ = std::make_unique<MockLlm>(dir, options_.llm_fixtures);
      if (!llm_->ok()) return;
    }
    Start();
  }

  // Starts the server process on `listen_port` (0: any free one); on failure ok() stays false (and
  // the test has failed).
  void Start(int listen_port = 0) {
    ok_ = false;
    std::vector<std::string> args = {Bin("ltlcg-server"),
                                     "--listen",
                                     absl::StrCat("127.0.0.1:", listen_port),
                                     "--metrics_listen",
                                     "127.0.0.1:0",
                                     "--prompt_dir",
                                     std::string(LTLCG_SOURCE_DIR) + "/prompts",
                                     "--llm_max_attempts",
                                     "2",
                                     "--llm_initial_backoff",
                                     "10ms"};
    if (llm_) {
      args.insert(args.end(), {"--llm_url", llm_->url(), "--llm_model", "mock"});
    }
    if (!options_.session_subdir.empty()) {
      args.insert(args.end(), {"--session_dir", session_dir()});
    }
    if (!options_.auth_token.empty()) {
      args.insert(args.end(),
                  {"--auth_token_file", dir_.File("auth-token", options_.auth_token + "\n")});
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
    channel_ = grpc::CreateChannel(target(), grpc::InsecureChannelCredentials());
    stub_ = pb::PlannerService::NewStub(channel_);
    ok_ = true;
  }

  // SIGTERM (graceful shutdown), then start again; returns the first process's exit status.
  testing::ExitStatus Restart(std::chrono::milliseconds grace = 15s) {
    testing::ExitStatus st = Stop(grace);
    Start();
    return st;
  }
  // SIGKILL (a crash), then start again: on a new port, or on the same one.
  void KillAndRestart() {
    Kill();
    Start();
  }
  void KillAndRestartOnSamePort() {
    Kill();
    Start(port_);
  }

  // SIGTERM, wait up to `grace`, then SIGKILL; returns the exit status.
  testing::ExitStatus Stop(std::chrono::milliseconds grace = 15s) {
    return server_->Terminate(grace);
  }
  testing::ExitStatus Kill() { return server_->Kill(); }
  // Stop() and expect a clean exit: status 0 and no sanitizer report on stderr (under ASan,
  // LeakSanitizer runs at exit and fails it on a leak; under TSan a race report does).
  void ExpectCleanStop() {
    const testing::ExitStatus st = Stop();
    const std::string err = server_->ReadStderr();
    EXPECT_EQ(st.exit_code, 0) << st.ToString() << "\n" << err;
    EXPECT_EQ(err.find("Sanitizer"), std::string::npos) << err;
  }

  bool ok() const { return ok_; }
  // The PlannerService stub; calls carry the token only through Ctx().
  pb::PlannerService::Stub& stub() { return *stub_; }
  std::shared_ptr<grpc::Channel> channel() { return channel_; }
  // A new channel to the server (e.g. for a client that must not share connection state).
  std::shared_ptr<grpc::Channel> NewChannel() const {
    return grpc::CreateChannel(target(), grpc::InsecureChannelCredentials());
  }
  testing::Process& process() { return *server_; }
  MockLlm* llm() { return llm_.get(); }
  std::string target() const { return absl::StrCat("127.0.0.1:", port_); }
  int port() const { return port_; }
  int metrics_port() const { return metrics_port_; }
  const std::string& token() const { return options_.auth_token; }
  std::string session_dir() const { return dir_.path() + "/" + options_.session_subdir; }
  std::string LlmLog() const { return llm_ ? llm_->Log() : ""; }

  // A context with `timeout` and, when the server runs with auth, the right bearer token.
  std::unique_ptr<grpc::ClientContext> Ctx(std::chrono::milliseconds timeout = 20s) const;

 private:
  const TempDir& dir_;
  ServerOptions options_;
  std::unique_ptr<MockLlm> llm_;
  std::unique_ptr<testing::Process> server_;
  int port_ = 0, metrics_port_ = 0;
  bool ok_ = false;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<pb::PlannerService::Stub> stub_;
};

// A context with a deadline and, when `token` is non-empty, "authorization: Bearer <token>".
inline std::unique_ptr<grpc::ClientContext> Ctx(std::chrono::milliseconds timeout = 20s,
                                                const std::string& token = "") {
  auto ctx = std::make_unique<grpc::ClientContext>();
  ctx->set_deadline(std::chrono::system_clock::now() + timeout);
  if (!token.empty()) ctx->AddMetadata("authorization", "Bearer " + token);
  return ctx;
}

inline std::unique_ptr<grpc::ClientContext> Server::Ctx(std::chrono::milliseconds timeout) const {
  return server_test::Ctx(timeout, options_.auth_token);
}

// One scan from `origin` to `points` (x, y, class id), all at z = 1.0.
inline pb::LabelledScan Scan(double ox, double oy, std::vector<std::array<double, 3>> points) {
  pb::LabelledScan scan;
  scan.mutable_origin()->set_x(ox);
  scan.mutable_origin()->set_y(oy);
  scan.mutable_origin()->set_z(1.0);
  for (const auto& [x, y, cls] : points) {
    pb::LabelledPoint* p = scan.add_points();
    p->set_x(static_cast<float>(x));
    p->set_y(static_cast<float>(y));
    p->set_z(1.0f);
    p->set_class_id(static_cast<int>(cls));
  }
  return scan;
}

// Sends `scans` as one StreamPointCloud call, one scan per chunk.
inline grpc::Status StreamScans(pb::PlannerService::Stub& stub, const std::string& session,
                                const pb::PointCloudOptions* options,
                                const std::vector<pb::LabelledScan>& scans,
                                pb::UploadMapResponse* resp) {
  auto ctx = Ctx();
  auto writer = stub.StreamPointCloud(ctx.get(), resp);
  for (std::size_t i = 0; i < scans.size(); ++i) {
    pb::PointCloudChunk chunk;
    if (i == 0) {
      chunk.set_session_id(session);
      if (options != nullptr) *chunk.mutable_options() = *options;
    }
    *chunk.add_scans() = scans[i];
    if (!writer->Write(chunk)) break;
  }
  writer->WritesDone();
  return writer->Finish();
}

// Creates a session holding `map_json`; returns its id ("" after a failed expectation).
inline std::string NewRoomSession(pb::PlannerService::Stub& stub, const std::string& map_json,
                                  const std::string& token = "") {
  pb::CreateSessionRequest create;
  create.set_name("room");
  pb::Session session;
  grpc::Status s = stub.CreateSession(Ctx(20s, token).get(), create, &session);
  EXPECT_TRUE(s.ok()) << s.error_message();
  if (!s.ok()) return "";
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

// ---------------------------------------------------------------------------------------------
// Prometheus text exposition format (version 0.0.4).

struct MetricSample {
  std::string name;
  std::map<std::string, std::string> labels;
  double value = 0;
};

struct MetricFamilies {
  std::vector<MetricSample> samples;
  std::map<std::string, std::string> types;  // # TYPE name counter|gauge|histogram|...
  std::vector<std::string> errors;           // lines that are not valid exposition format

  // Sum of the samples named `name` whose labels include `labels`; nullopt when none match.
  std::optional<double> Sum(const std::string& name,
                            const std::map<std::string, std::string>& labels = {}) const {
    std::optional<double> sum;
    for (const auto& s : samples) {
      if (s.name != name) continue;
      bool match = true;
      for (const auto& [k, v] : labels) {
        auto it = s.labels.find(k);
        match &= it != s.labels.end() && it->second == v;
      }
      if (match) sum = sum.value_or(0) + s.value;
    }
    return sum;
  }
  // Sum(...) or -1 when absent: for EXPECT_EQ(Value(...), n) with a readable failure.
  double Value(const std::string& name,
               const std::map<std::string, std::string>& labels = {}) const {
    return Sum(name, labels).value_or(-1);
  }
};

// Parses the exposition text strictly: metric names [a-zA-Z_:][a-zA-Z0-9_:]*, label values
// quoted with \\, \" and \n escapes, a float value (NaN, +Inf, -Inf allowed), an optional
// timestamp. Every malformed line is recorded in `errors`.
inline MetricFamilies ParsePrometheus(const std::string& text) {
  MetricFamilies out;
  auto is_name_char = [](char c, bool first) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' ||
           (!first && c >= '0' && c <= '9');
  };
  for (absl::string_view line : absl::StrSplit(text, '\n')) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      std::vector<std::string> parts = absl::StrSplit(line, absl::MaxSplits(' ', 3));
      if (parts.size() >= 4 && parts[1] == "TYPE") out.types[parts[2]] = parts[3];
      continue;
    }
    MetricSample s;
    std::size_t i = 0;
    while (i < line.size() && is_name_char(line[i], i == 0)) ++i;
    s.name = std::string(line.substr(0, i));
    bool ok = !s.name.empty();
    if (ok && i < line.size() && line[i] == '{') {
      ++i;
      while (ok && i < line.size() && line[i] != '}') {
        std::size_t k = i;
        while (i < line.size() && is_name_char(line[i], i == k)) ++i;
        std::string key(line.substr(k, i - k));
        if (key.empty() || i + 1 >= line.size() || line[i] != '=' || line[i + 1] != '"') {
          ok = false;
          break;
        }
        i += 2;
        std::string value;
        while (i < line.size() && line[i] != '"') {
          if (line[i] == '\\' && i + 1 < line.size()) {
            ++i;
            value += line[i] == 'n' ? '\n' : line[i];
          } else {
            value += line[i];
          }
          ++i;
        }
        if (i >= line.size()) {
          ok = false;
          break;
        }
        ++i;  // closing quote
        s.labels[key] = value;
        if (i < line.size() && line[i] == ',') ++i;
      }
      if (ok && (i >= line.size() || line[i] != '}')) ok = false;
      ++i;
    }
    if (ok && (i >= line.size() || line[i] != ' ')) ok = false;
    if (ok) {
      std::vector<std::string> rest = absl::StrSplit(line.substr(i + 1), ' ');
      ok = !rest.empty() && rest.size() <= 2;
      if (ok) {
        const std::string& v = rest[0];
        if (v == "+Inf") {
          s.value = std::numeric_limits<double>::infinity();
        } else if (v == "-Inf") {
          s.value = -std::numeric_limits<double>::infinity();
        } else if (v == "NaN") {
          s.value = std::numeric_limits<double>::quiet_NaN();
        } else {
          ok = absl::SimpleAtod(v, &s.value);
        }
      }
    }
    if (ok) {
      out.samples.push_back(std::move(s));
    } else {
      out.errors.emplace_back(line);
    }
  }
  return out;
}

// GET /metrics of `server`, parsed.
inline MetricFamilies ScrapeMetrics(const Server& server) {
  return ParsePrometheus(HttpGet(server.metrics_port(), "/metrics"));
}

}  // namespace ltlcg::server_test
