// Minimal command-line parsing shared by every `ltlcg` command group: `--name value`,
// `--name=value`, boolean `--flag`, and positionals, with errors as absl::Status.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace ltlcg::cli {

class Args {
 public:
  // `value_flags` take a value; `bool_flags` do not. Anything else starting with "--" is an
  // error, so typos are reported rather than ignored.
  static absl::StatusOr<Args> Parse(const std::vector<std::string>& argv,
                                    const std::set<std::string>& value_flags,
                                    const std::set<std::string>& bool_flags = {});

  bool Has(const std::string& flag) const { return values_.count(flag) || bools_.count(flag); }
  std::optional<std::string> Get(const std::string& flag) const;
  std::string GetOr(const std::string& flag, const std::string& fallback) const;
  absl::StatusOr<int> GetInt(const std::string& flag, int fallback) const;
  absl::StatusOr<double> GetDouble(const std::string& flag, double fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> bools_;
  std::vector<std::string> positional_;
};

}  // namespace ltlcg::cli
