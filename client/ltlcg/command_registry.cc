#include "client/ltlcg/command_registry.h"

namespace ltlcg::cli {

std::vector<Command>& Commands() {
  static auto* commands = new std::vector<Command>();
  return *commands;
}

Registration::Registration(std::string path, std::string summary, CommandFn run) {
  Commands().push_back({std::move(path), std::move(summary), std::move(run)});
}

}  // namespace ltlcg::cli
