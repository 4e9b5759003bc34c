// Child processes for integration tests: start a project executable (fork/exec), wait until it
// prints its bound port or accepts TCP connections, signal it, and collect its exit status.
// A Process owns its child: the destructor kills and reaps it, so a failing test leaks neither
// zombies nor running servers. On Linux the child also gets SIGKILL when the spawning thread
// exits (PR_SET_PDEATHSIG), which covers a test binary that crashes or is killed by ctest;
// therefore start processes from a thread that outlives them (the test's own thread).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"

namespace ltlcg::testing {

// Members have default initializers so designated initializers may name only some of them.
struct ProcessOptions {
  // args[0] is the executable path (not searched in PATH); the rest are its arguments.
  std::vector<std::string> args = {};
  // Added to (or overriding) the parent's environment.
  std::vector<std::pair<std::string, std::string>> env = {};
  // Files receiving the child's stdout / stderr (truncated). Empty: a temporary file that is
  // deleted with the Process.
  std::string stdout_path = {}, stderr_path = {};
  std::string working_dir = {};  // empty: inherit
};

struct ExitStatus {
  int exit_code = -1;  // >= 0 when the child exited normally
  int signal = 0;      // > 0 when a signal terminated it
  bool success() const { return exit_code == 0; }
  std::string ToString() const;  // "exit 0" | "signal 9 (Killed)"
};

class Process {
 public:
  // Fails (and starts nothing) when the executable cannot be executed.
  static absl::StatusOr<std::unique_ptr<Process>> Start(const ProcessOptions& options);
  ~Process();  // Kill() and reap, remove temporary output files
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  const std::string& stdout_path() const { return stdout_path_; }
  const std::string& stderr_path() const { return stderr_path_; }
  std::string ReadStdout() const;
  std::string ReadStderr() const;

  // Waits until a complete stdout line (newline-terminated) after the previously matched line
  // contains a match of `regex` (ECMAScript); returns the match and its groups ([0] = match).
  // DEADLINE_EXCEEDED on timeout, FAILED_PRECONDITION when the child exits first; both errors
  // quote the tail of stderr.
  absl::StatusOr<std::vector<std::string>> WaitForLine(const std::string& regex,
                                                       std::chrono::milliseconds timeout);
  // Convenience for servers that print "listening on 127.0.0.1:PORT": returns PORT.
  absl::StatusOr<int> WaitForListeningPort(std::chrono::milliseconds timeout);

  // Non-blocking: the exit status once the child has terminated (it is reaped once, cached).
  std::optional<ExitStatus> TryWait();
  // Blocks up to `timeout` for the child to terminate.
  std::optional<ExitStatus> Wait(std::chrono::milliseconds timeout);
  bool running() { return !TryWait().has_value(); }

  void Signal(int signo);  // no-op once reaped
  // SIGTERM, wait up to `grace`, then SIGKILL; returns the final status.
  ExitStatus Terminate(std::chrono::milliseconds grace = std::chrono::seconds(5));
  ExitStatus Kill();  // SIGKILL and reap

 private:
  Process() = default;
  std::string StderrTail() const;

  pid_t pid_ = -1;
  std::optional<ExitStatus> status_;
  std::string stdout_path_, stderr_path_;
  bool remove_stdout_ = false, remove_stderr_ = false;
  std::size_t stdout_cursor_ = 0;  // byte offset just after the last line WaitForLine matched
};

// A loopback TCP port that was free a moment ago (bind 127.0.0.1:0, read it, close). Prefer
// `--port 0` plus WaitForListeningPort where the server supports it: this helper races with
// other processes grabbing the same port.
absl::StatusOr<int> PickFreePort();

// True once a TCP connection to host:port succeeds, retrying until `timeout`.
bool WaitForTcpPort(const std::string& host, int port, std::chrono::milliseconds timeout);

}  // namespace ltlcg::testing
