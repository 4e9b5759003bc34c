// Registry of `ltlcg` command groups. A command is a path of one or more words ("ltl",
// "eval gtb", "bench plan"); the longest registered path that prefixes argv wins and gets the
// remaining arguments. Each cmd_*.cc registers its commands with a static Registration.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace ltlcg::cli {

// Exit codes shared by every command: 0 success, 1 runtime failure (e.g. an unreachable
// server), 2 bad input (syntax errors, unknown flags, invalid files).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

using CommandFn = std::function<int(const std::vector<std::string>& args)>;

struct Command {
  std::string path;     // "eval gtb"
  std::string summary;  // one line for `ltlcg help`
  CommandFn run;
};

std::vector<Command>& Commands();

struct Registration {
  Registration(std::string path, std::string summary, CommandFn run);
};

}  // namespace ltlcg::cli
