// `ltlcg`: the LTLCodeGen command line. Dispatches to the command groups registered by the
// cmd_*.cc files of this folder; `ltlcg help` lists them.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "client/ltlcg/command_registry.h"
#include "core/plan/memory_policy.h"

namespace {

std::vector<std::string> SplitWords(const std::string& path) {
  std::istringstream in(path);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

int PrintHelp(std::ostream& out) {
  auto commands = ltlcg::cli::Commands();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.path < b.path; });
  out << "usage: ltlcg COMMAND [ARGS...]\n\ncommands:\n";
  for (const auto& c : commands) out << "  " << c.path << "\n      " << c.summary << "\n";
  return ltlcg::cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  // Commands like `bench plan`, `eval gtb` and `loadtest` plan many times in one process.
  ltlcg::plan::KeepFreedMemoryMapped();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    PrintHelp(std::cerr);
    return ltlcg::cli::kExitBadInput;
  }
  if (args[0] == "help" || args[0] == "--help" || args[0] == "-h") return PrintHelp(std::cout);

  const ltlcg::cli::Command* best = nullptr;
  std::size_t best_len = 0;
  for (const auto& c : ltlcg::cli::Commands()) {
    auto words = SplitWords(c.path);
    if (words.size() <= best_len || words.size() > args.size()) continue;
    if (std::equal(words.begin(), words.end(), args.begin())) {
      best = &c;
      best_len = words.size();
    }
  }
  if (best == nullptr) {
    std::cerr << "ltlcg: unknown command '" << args[0] << "' (see 'ltlcg help')\n";
    return ltlcg::cli::kExitBadInput;
  }
  return best->run(std::vector<std::string>(args.begin() + best_len, args.end()));
}
