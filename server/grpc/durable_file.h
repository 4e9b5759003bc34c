// Crash-safe files for session persistence. A record is written to a temporary file in the same
// directory, fsync'ed, renamed over the target and the directory fsync'ed, so after a crash the
// target holds either the old or the new record, never a mix. Every record also carries its
// length and an FNV-1a 64 checksum in a header line, so a file damaged any other way (a torn
// write on a filesystem without ordered rename, a truncated copy) is refused on load, never
// half-loaded.
//
// File layout: "LTLCG-RECORD v1 <body bytes> <fnv1a64 hex>\n" followed by the body.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace ltlcg::server {

std::uint64_t Fnv1a64(absl::string_view data);

// Writes `body` as dir/name durably (see above). O(body size) plus two fsyncs.
absl::Status WriteRecordDurably(const std::string& dir, const std::string& name,
                                absl::string_view body);

// Reads and verifies a record; DATA_LOSS when the header, length or checksum do not match.
absl::StatusOr<std::string> ReadRecord(const std::string& path);

// Unlinks dir/name (absent is fine) and fsyncs the directory.
absl::Status RemoveRecordDurably(const std::string& dir, const std::string& name);

}  // namespace ltlcg::server
