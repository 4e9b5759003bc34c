#include "server/grpc/durable_file.h"
#include "absl/strings/string_view.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"

namespace ltlcg::server {
namespace {

constexpr absl::string_view kMagic = "LTLCG-RECORD";
constexpr absl::string_view kVersion = "v1";

absl::Status Errno(absl::string_view what, const std::string& path) {
  return absl::InternalError(absl::StrCat(what, " ", path, ": ", std::strerror(errno)));
}

absl::Status FsyncDir(const std::string& dir) {
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return Errno("open directory", dir);
  int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) return Errno("fsync directory", dir);
  return absl::OkStatus();
}

absl::Status WriteAll(int fd, absl::string_view data, const std::string& path) {
  while (!data.empty()) {
    ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return Errno("write", path);
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return absl::OkStatus();
}

}  // namespace

std::uint64_t Fnv1a64(absl::string_view data) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : data) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

absl::Status WriteRecordDurably(const std::string& dir, const std::string& name,
                                absl::string_view body) {
  static std::atomic<std::uint64_t> counter{0};
  const std::string target = absl::StrCat(dir, "/", name);
  const std::string tmp = absl::StrCat(dir, "/.", name, ".tmp.", ::getpid(), ".", counter++);
  const std::string header =
      absl::StrFormat("%s %s %d %016x\n", kMagic, kVersion, body.size(), Fnv1a64(body));

  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) return Errno("create", tmp);
  absl::Status s = WriteAll(fd, header, tmp);
  if (s.ok()) s = WriteAll(fd, body, tmp);
  if (s.ok() && ::fsync(fd) != 0) s = Errno("fsync", tmp);
  if (::close(fd) != 0 && s.ok()) s = Errno("close", tmp);
  if (s.ok() && ::rename(tmp.c_str(), target.c_str()) != 0) s = Errno("rename", target);
  if (!s.ok()) {
    ::unlink(tmp.c_str());
    return s;
  }
  return FsyncDir(dir);
}

absl::StatusOr<std::string> ReadRecord(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", path));
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string data = buf.str();
  const auto eol = data.find('\n');
  if (eol == std::string::npos) return absl::DataLossError(absl::StrCat(path, ": no header"));
  std::vector<absl::string_view> parts =
      absl::StrSplit(absl::string_view(data).substr(0, eol), ' ');
  std::uint64_t size = 0, sum = 0;
  if (parts.size() != 4 || parts[0] != kMagic || parts[1] != kVersion ||
      !absl::SimpleAtoi(parts[2], &size) || !absl::SimpleHexAtoi(parts[3], &sum)) {
    return absl::DataLossError(absl::StrCat(path, ": bad record header"));
  }
  std::string body = data.substr(eol + 1);
  if (body.size() != size) {
    return absl::DataLossError(
        absl::StrCat(path, ": truncated record (", body.size(), " of ", size, " bytes)"));
  }
  if (Fnv1a64(body) != sum) return absl::DataLossError(absl::StrCat(path, ": checksum mismatch"));
  return body;
}

absl::Status RemoveRecordDurably(const std::string& dir, const std::string& name) {
  const std::string target = absl::StrCat(dir, "/", name);
  if (::unlink(target.c_str()) != 0 && errno != ENOENT) return Errno("unlink", target);
  return FsyncDir(dir);
}

}  // namespace ltlcg::server
