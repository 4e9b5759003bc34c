#include "tests/integration/support/process.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
// GCC 12 with sanitizers reports a false -Wmaybe-uninitialized inside <regex> (libstdc++'s
// _StateT); the pragma covers only that header.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <regex>
#pragma GCC diagnostic pop
#include <sstream>
#include <thread>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

extern char** environ;

namespace ltlcg::testing {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPollInterval = std::chrono::milliseconds(5);

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Opens `path` for the child's output, or creates a unique temporary file when it is empty.
absl::StatusOr<int> OpenOutput(std::string& path, bool& is_temporary) {
  int fd;
  if (path.empty()) {
    const char* dir = std::getenv("TMPDIR");
    std::string tmpl = absl::StrCat(dir && *dir ? dir : "/tmp", "/ltlcg-child-XXXXXX");
    fd = mkostemp(tmpl.data(), O_CLOEXEC);
    path = tmpl;
    is_temporary = true;
  } else {
    fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    is_temporary = false;
  }
  if (fd < 0) return absl::InternalError(absl::StrCat("cannot open ", path, ": ", strerror(errno)));
  return fd;
}

ExitStatus Decode(int wstatus) {
  ExitStatus s;
  if (WIFEXITED(wstatus)) s.exit_code = WEXITSTATUS(wstatus);
  if (WIFSIGNALED(wstatus)) s.signal = WTERMSIG(wstatus);
  return s;
}

}  // namespace

std::string ExitStatus::ToString() const {
  if (signal > 0) return absl::StrCat("signal ", signal, " (", strsignal(signal), ")");
  return absl::StrCat("exit ", exit_code);
}

absl::StatusOr<std::unique_ptr<Process>> Process::Start(const ProcessOptions& options) {
  if (options.args.empty()) return absl::InvalidArgumentError("Process::Start: empty args");
  std::unique_ptr<Process> p(new Process());
  p->stdout_path_ = options.stdout_path;
  p->stderr_path_ = options.stderr_path;
  auto out_fd = OpenOutput(p->stdout_path_, p->remove_stdout_);
  if (!out_fd.ok()) return out_fd.status();
  auto err_fd = OpenOutput(p->stderr_path_, p->remove_stderr_);
  if (!err_fd.ok()) {
    close(*out_fd);
    return err_fd.status();
  }

  // Everything the child needs is built before fork(): after it only async-signal-safe calls.
  std::vector<std::string> env_strings;
  for (char** e = environ; *e != nullptr; ++e) {
    std::string entry(*e);
    bool overridden = false;
    for (const auto& [k, v] : options.env) overridden |= entry.rfind(k + "=", 0) == 0;
    if (!overridden) env_strings.push_back(std::move(entry));
  }
  for (const auto& [k, v] : options.env) env_strings.push_back(k + "=" + v);
  std::vector<char*> argv, envp;
  for (const auto& a : options.args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (auto& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  // The child reports a failed exec through this close-on-exec pipe: EOF means exec succeeded.
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) {
    close(*out_fd);
    close(*err_fd);
    return absl::InternalError(absl::StrCat("pipe2: ", strerror(errno)));
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    int e = errno;
    for (int fd : {*out_fd, *err_fd, report[0], report[1]}) close(fd);
    return absl::InternalError(absl::StrCat("fork: ", strerror(e)));
  }
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the parent died before prctl took effect
    int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    dup2(*out_fd, 1);
    dup2(*err_fd, 2);
    // Descriptors the test opened without O_CLOEXEC (sockets, files) must not leak into the
    // child, or e.g. a listening socket would outlive the test's own close().
    // close_range only marks them close-on-exec, so the report pipe still works until exec.
    if (close_range(3, ~0U, CLOSE_RANGE_CLOEXEC) != 0) {
      for (int fd = 3; fd < 1024; ++fd) {
        if (fd != report[1]) close(fd);
      }
    }
    if (!options.working_dir.empty() && chdir(options.working_dir.c_str()) != 0) {
      int e = errno;
      (void)!write(report[1], &e, sizeof e);
      _exit(127);
    }
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);  // a test may block signals; the child must not
    execve(argv[0], argv.data(), envp.data());
    int e = errno;
    (void)!write(report[1], &e, sizeof e);
    _exit(127);
  }
  close(*out_fd);
  close(*err_fd);
  close(report[1]);
  p->pid_ = pid;
  int child_errno = 0;
  ssize_t n;
  do {
    n = read(report[0], &child_errno, sizeof child_errno);
  } while (n < 0 && errno == EINTR);
  close(report[0]);
  if (n > 0) {
    p->Kill();  // reaps the child that failed to exec
    return absl::FailedPreconditionError(
        absl::StrCat("cannot execute ", options.args[0], ": ", strerror(child_errno)));
  }
  return p;
}

Process::~Process() {
  if (pid_ > 0) Kill();
  if (remove_stdout_) unlink(stdout_path_.c_str());
  if (remove_stderr_) unlink(stderr_path_.c_str());
}

std::string Process::ReadStdout() const { return ReadWholeFile(stdout_path_); }
std::string Process::ReadStderr() const { return ReadWholeFile(stderr_path_); }

std::string Process::StderrTail() const {
  std::string err = ReadStderr();
  constexpr std::size_t kTail = 2000;
  if (err.size() > kTail) err = "..." + err.substr(err.size() - kTail);
  return err;
}

absl::StatusOr<std::vector<std::string>> Process::WaitForLine(const std::string& regex,
                                                              std::chrono::milliseconds timeout) {
  const std::regex re(regex);
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    // Check the status before reading, so that output written just before exiting is seen.
    const bool exited = !running();
    const std::string out = ReadStdout();
    std::size_t pos = stdout_cursor_;
    for (std::size_t nl; (nl = out.find('\n', pos)) != std::string::npos; pos = nl + 1) {
      std::smatch m;
      const std::string line = out.substr(pos, nl - pos);
      if (std::regex_search(line, m, re)) {
        stdout_cursor_ = nl + 1;
        return std::vector<std::string>(m.begin(), m.end());
      }
    }
    if (exited) {
      return absl::FailedPreconditionError(absl::StrCat("process exited (", status_->ToString(),
                                                        ") before printing a line matching /",
                                                        regex, "/; stderr: ", StderrTail()));
    }
    if (Clock::now() >= deadline) {
      return absl::DeadlineExceededError(
          absl::StrCat("no stdout line matched /", regex, "/ in time; stderr: ", StderrTail()));
    }
    std::this_thread::sleep_for(kPollInterval);
  }
}

absl::StatusOr<int> Process::WaitForListeningPort(std::chrono::milliseconds timeout) {
  auto m = WaitForLine(R"(listening on 127\.0\.0\.1:([0-9]+))", timeout);
  if (!m.ok()) return m.status();
  return std::stoi((*m)[1]);
}

std::optional<ExitStatus> Process::TryWait() {
  if (status_ || pid_ <= 0) return status_;
  int wstatus = 0;
  pid_t r;
  do {
    r = waitpid(pid_, &wstatus, WNOHANG);
  } while (r < 0 && errno == EINTR);
  if (r == pid_) status_ = Decode(wstatus);
  if (r < 0) status_ = ExitStatus{};  // already reaped by someone else: nothing left to wait for
  return status_;
}

std::optional<ExitStatus> Process::Wait(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (!TryWait()) {
    if (Clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(kPollInterval);
  }
  return status_;
}

void Process::Signal(int signo) {
  if (pid_ > 0 && !TryWait()) kill(pid_, signo);
}

ExitStatus Process::Terminate(std::chrono::milliseconds grace) {
  Signal(SIGTERM);
  if (auto s = Wait(grace)) return *s;
  return Kill();
}

ExitStatus Process::Kill() {
  if (pid_ <= 0) return ExitStatus{};
  if (!TryWait()) {
    kill(pid_, SIGKILL);
    int wstatus = 0;
    pid_t r;
    do {
      r = waitpid(pid_, &wstatus, 0);
    } while (r < 0 && errno == EINTR);
    status_ = r == pid_ ? Decode(wstatus) : ExitStatus{};
  }
  return *status_;
}

absl::StatusOr<int> PickFreePort() {
  int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return absl::InternalError(absl::StrCat("socket: ", strerror(errno)));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof addr;
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    int e = errno;
    close(fd);
    return absl::InternalError(absl::StrCat("bind/getsockname: ", strerror(e)));
  }
  close(fd);
  return ntohs(addr.sin_port);
}

bool WaitForTcpPort(const std::string& host, int port, std::chrono::milliseconds timeout) {
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) return false;
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return false;
    const bool ok = connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    close(fd);
    if (ok) return true;
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace ltlcg::testing
