// ltlcg-mock-llm: a TEST / OFFLINE-DEMO fake of an OpenAI-compatible chat-completions server.
// It runs no model: it replays the canned replies and faults of a fixture file (fixtures.h) so
// that integration tests and the offline demo exercise the real HTTP client path.
//
//   ltlcg-mock-llm --port P --fixtures FILE.jsonl [--log FILE.jsonl] [--threads N] [--bind ADDR]
//
// Binds 127.0.0.1 only. Prints "listening on 127.0.0.1:PORT ..." on stdout once it accepts
// connections (--port 0 picks a free port). SIGTERM / SIGINT: clean shutdown, exit 0.
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "httplib.h"
#include "nlohmann/json.hpp"
#include "server/mock_llm/fixtures.h"

namespace {

using Json = nlohmann::json;
using ltlcg::mock_llm::FixtureSet;

constexpr const char* kUsage =
    R"(ltlcg-mock-llm: a TEST / OFFLINE-DEMO fake LLM server (no model; replays fixtures)

usage: ltlcg-mock-llm --port P --fixtures FILE.jsonl [--log FILE.jsonl] [--threads N] [--bind ADDR]

Serves POST /v1/chat/completions (OpenAI format; also Azure's
/openai/deployments/NAME/chat/completions) on 127.0.0.1:P; --port 0 picks a free port.
Prints "listening on 127.0.0.1:PORT" on stdout when ready. GET /health answers "ok".

Fixture lines: {"match":["substring",...],"responses":[...]}
  A request matches a line when every substring occurs in its messages' contents; the first
  matching line wins; its n-th matching request gets responses[n] (the last one repeats).
  A response is a string (the assistant's content) or a fault object:
    {"status":500}  {"status":429,"retry_after":1}  {"delay_ms":3000,"content":"..."}
    {"malformed":true}
  No matching line: HTTP 404 with a JSON error.
--log FILE.jsonl appends one JSON line per request: the request, the fixture line, the answer.
--threads N: worker threads, i.e. concurrent requests served (default 256).
)";

struct Flags {
  int port = -1;
  // Loopback by default: the mock is a test tool. Containers (deploy/docker-compose.yml) need
  // --bind 0.0.0.0 so the server container can reach it.
  std::string bind = "127.0.0.1";
  std::string fixtures, log;
  int threads = 256;
};

std::optional<Flags> ParseFlags(int argc, char** argv, int* exit_code) {
  Flags f;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      *exit_code = 0;
      return std::nullopt;
    }
    std::string value;
    const auto eq = arg.find('=');
    if (eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      std::cerr << "ltlcg-mock-llm: " << arg << " needs a value\n";
      *exit_code = 2;
      return std::nullopt;
    }
    int number = 0;
    if (arg == "--port" && absl::SimpleAtoi(value, &number) && number >= 0 && number <= 65535) {
      f.port = number;
    } else if (arg == "--threads" && absl::SimpleAtoi(value, &number) && number >= 1 &&
               number <= 4096) {
      f.threads = number;
    } else if (arg == "--bind") {
      f.bind = value;
    } else if (arg == "--fixtures") {
      f.fixtures = value;
    } else if (arg == "--log") {
      f.log = value;
    } else {
      std::cerr << "ltlcg-mock-llm: bad flag " << arg << " " << value << "\n\n" << kUsage;
      *exit_code = 2;
      return std::nullopt;
    }
  }
  if (f.port < 0 || f.fixtures.empty()) {
    std::cerr << "ltlcg-mock-llm: --port and --fixtures are required\n\n" << kUsage;
    *exit_code = 2;
    return std::nullopt;
  }
  return f;
}

// Appends one JSON line per request; flushed per line so a test can read it at any time.
class RequestLog {
 public:
  bool Open(const std::string& path) {
    if (path.empty()) return true;
    out_.open(path, std::ios::app | std::ios::binary);
    return static_cast<bool>(out_);
  }
  void Write(const Json& entry) {
    if (!out_.is_open()) return;
    const std::string line = entry.dump(-1, ' ', false, Json::error_handler_t::replace);
    std::lock_guard<std::mutex> lock(mu_);
    out_ << line << '\n';
    out_.flush();
  }

 private:
  std::mutex mu_;
  std::ofstream out_;
};

// Delayed replies wait on this, so that shutdown does not wait for them.
struct Shutdown {
  std::mutex mu;
  std::condition_variable cv;
  bool stopping = false;

  // False when shutdown began before `delay` elapsed.
  bool SleepFor(std::chrono::milliseconds delay) {
    std::unique_lock<std::mutex> lock(mu);
    return !cv.wait_for(lock, delay, [this] { return stopping; });
  }
  void Begin() {
    {
      std::lock_guard<std::mutex> lock(mu);
      stopping = true;
    }
    cv.notify_all();
  }
};

void Answer(httplib::Response& res, int status, const std::string& body) {
  res.status = status;
  res.set_content(body, "application/json");
}

void HandleCompletion(const httplib::Request& req, httplib::Response& res, FixtureSet& fixtures,
                      RequestLog& log, Shutdown& shutdown, std::atomic<std::uint64_t>& seq) {
  using ltlcg::mock_llm::ErrorBody;
  const std::uint64_t id = ++seq;
  const auto received = std::chrono::system_clock::now();
  Json entry = {
      {"seq", id},
      {"time_ms",
       std::chrono::duration_cast<std::chrono::milliseconds>(received.time_since_epoch()).count()}};
  const Json request = Json::parse(req.body, nullptr, /*allow_exceptions=*/false);
  auto conversation =
      request.is_discarded()
          ? absl::StatusOr<std::string>(absl::InvalidArgumentError("request body is not JSON"))
          : ltlcg::mock_llm::ConversationText(request);
  if (!conversation.ok()) {
    entry["request_body"] = req.body;
    entry["status"] = 400;
    entry["error"] = std::string(conversation.status().message());
    log.Write(entry);
    Answer(res, 400,
           ErrorBody(std::string(conversation.status().message()), "invalid_request_error"));
    return;
  }
  entry["request"] = request;
  entry["path"] = req.path;
  // Which credential arrived, never its value: tests check that a key is sent, logs stay clean.
  entry["auth"] = req.has_header("api-key")                                        ? "api-key"
                  : req.get_header_value("Authorization").rfind("Bearer ", 0) == 0 ? "bearer"
                                                                                   : "none";
  const auto match = fixtures.Match(*conversation);
  if (!match) {
    entry["fixture_line"] = nullptr;
    entry["status"] = 404;
    log.Write(entry);
    Answer(res, 404,
           ErrorBody("ltlcg-mock-llm: no fixture line matches this request", "not_found"));
    return;
  }
  const auto& r = match->response;
  entry["fixture_line"] = match->line_number;
  entry["response_index"] = match->response_index;
  if (r.delay_ms > 0) {
    entry["delay_ms"] = r.delay_ms;
    if (!shutdown.SleepFor(std::chrono::milliseconds(r.delay_ms))) {
      entry["status"] = 503;
      log.Write(entry);
      Answer(res, 503, ErrorBody("ltlcg-mock-llm is shutting down", "server_error"));
      return;
    }
  }
  if (r.malformed) {
    entry["status"] = 200;
    entry["malformed"] = true;
    log.Write(entry);
    res.status = 200;
    res.set_content(ltlcg::mock_llm::MalformedBody(), "application/json");
    return;
  }
  if (r.status >= 300) {
    entry["status"] = r.status;
    if (r.retry_after) {
      // Integral seconds per RFC 9110 unless the fixture asks for a fraction.
      const double s = *r.retry_after;
      res.set_header("Retry-After", s == static_cast<double>(static_cast<long long>(s))
                                        ? std::to_string(static_cast<long long>(s))
                                        : absl::StrCat(s));
      entry["retry_after"] = s;
    }
    log.Write(entry);
    Answer(res, r.status,
           ErrorBody(absl::StrCat("ltlcg-mock-llm: scripted fault HTTP ", r.status),
                     r.status == 429 ? "rate_limit_error" : "server_error"));
    return;
  }
  const std::string model = request.contains("model") && request["model"].is_string()
                                ? request["model"].get<std::string>()
                                : "ltlcg-mock";
  entry["status"] = r.status;
  entry["content"] = r.content;
  log.Write(entry);
  Answer(res, r.status, ltlcg::mock_llm::CompletionBody(r.content, model, *conversation, id));
}

}  // namespace

int main(int argc, char** argv) {
  int exit_code = 0;
  const auto flags = ParseFlags(argc, argv, &exit_code);
  if (!flags) return exit_code;
  auto fixtures = FixtureSet::Load(flags->fixtures);
  if (!fixtures.ok()) {
    std::cerr << "ltlcg-mock-llm: " << fixtures.status().message() << "\n";
    return 2;
  }
  RequestLog log;
  if (!log.Open(flags->log)) {
    std::cerr << "ltlcg-mock-llm: cannot open log file " << flags->log << "\n";
    return 2;
  }

  // Signals are taken by one thread with sigwait, so shutdown runs as ordinary code; every
  // thread created from here on inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  httplib::Server server;
  Shutdown shutdown;
  std::atomic<std::uint64_t> seq{0};
  const int threads = flags->threads;
  server.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  int listen_fd = -1;
  server.set_socket_options([&listen_fd](int fd) {
    listen_fd = fd;  // only the listening socket passes through here
    int yes = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  const auto completion = [&](const httplib::Request& req, httplib::Response& res) {
    HandleCompletion(req, res, *fixtures, log, shutdown, seq);
  };
  server.Post("/v1/chat/completions", completion);
  server.Post(R"(/openai/deployments/([^/]+)/chat/completions)", completion);  // Azure's path
  server.Get("/health", [](const httplib::Request&, httplib::Response& res) {
    res.set_content("ok\n", "text/plain");
  });

  int port = flags->port;
  if (port == 0) {
    port = server.bind_to_any_port(flags->bind);
  } else if (!server.bind_to_port(flags->bind, port)) {
    port = -1;
  }
  if (port <= 0) {
    std::cerr << "ltlcg-mock-llm: cannot bind " << flags->bind << ":" << flags->port << "\n";
    return 1;
  }
  // httplib listens with a backlog of 5; a burst of 100+ clients needs more, and listen() on a
  // listening socket just updates the backlog.
  if (listen_fd >= 0) ::listen(listen_fd, 1024);

  std::thread signal_thread([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    shutdown.Begin();
    server.stop();
  });
  std::cout << "listening on " << flags->bind << ":" << port
            << " (ltlcg-mock-llm: TEST/OFFLINE-DEMO fake LLM replaying " << fixtures->size()
            << " fixture lines from " << flags->fixtures << ")" << std::endl;
  const bool ok = server.listen_after_bind();
  shutdown.Begin();
  kill(getpid(), SIGTERM);  // wakes the signal thread if the server stopped on its own
  signal_thread.join();
  return ok ? 0 : 1;
}
