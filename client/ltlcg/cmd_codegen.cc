// `ltlcg codegen run [--out spot|lbt] FILE`: runs an LLM reply (FILE, or - for stdin) in the
// sandbox and prints the formula its question() returns; on failure prints the failure
// reason (the text the translation loop feeds back to the LLM) on stderr and exits 2.
// `ltlcg codegen extract FILE`: prints the code the sandbox would run from the reply.
#include <fstream>
#include <iostream>
#include <sstream>

#include "client/ltlcg/args.h"
#include "client/ltlcg/command_registry.h"
#include "core/codegen/extract.h"
#include "core/codegen/sandbox.h"
#include "core/ltl/printer.h"

namespace ltlcg::cli {
namespace {

bool ReadInput(const std::string& path, std::string* out) {
  std::ostringstream text;
  if (path == "-") {
    text << std::cin.rdbuf();
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    text << in.rdbuf();
  }
  *out = text.str();
  return true;
}

// Parses flags and reads the one FILE argument; returns the exit code on failure.
std::optional<int> LoadReply(const std::vector<std::string>& argv, const char* usage, Args* args,
                             std::string* reply) {
  auto parsed = Args::Parse(argv, {"out"});
  if (!parsed.ok()) {
    std::cerr << "ltlcg codegen: " << parsed.status().message() << "\nusage: " << usage << "\n";
    return kExitBadInput;
  }
  *args = *std::move(parsed);
  if (args->positional().size() != 1) {
    std::cerr << "usage: " << usage << "\n";
    return kExitBadInput;
  }
  if (!ReadInput(args->positional()[0], reply)) {
    std::cerr << "ltlcg codegen: cannot read " << args->positional()[0] << "\n";
    return kExitBadInput;
  }
  return std::nullopt;
}

int RunCommand(const std::vector<std::string>& argv) {
  constexpr const char* kUsage = "ltlcg codegen run [--out spot|lbt] FILE";
  Args args;
  std::string reply;
  if (auto code = LoadReply(argv, kUsage, &args, &reply)) return *code;
  const std::string out = args.GetOr("out", "spot");
  if (out != "spot" && out != "lbt") {
    std::cerr << "ltlcg codegen: --out must be spot or lbt, not '" << out << "'\n";
    return kExitBadInput;
  }
  auto result = codegen::RunGeneratedCode(reply);
  if (!result.ok()) {
    std::cerr << result.status().message() << "\n";
    return kExitBadInput;
  }
  std::cout << (out == "lbt" ? ltl::ToLbt(result->formula) : ltl::ToSpot(result->formula)) << "\n";
  return kExitOk;
}

int ExtractCommand(const std::vector<std::string>& argv) {
  constexpr const char* kUsage = "ltlcg codegen extract FILE";
  Args args;
  std::string reply;
  if (auto code = LoadReply(argv, kUsage, &args, &reply)) return *code;
  auto code = codegen::ExtractCode(reply);
  if (!code.ok()) {
    std::cerr << code.status().message() << "\n";
    return kExitBadInput;
  }
  std::cout << *code;
  return kExitOk;
}

Registration run_reg("codegen run",
                     "run an LLM reply in the sandbox and print its formula "
                     "([--out spot|lbt] FILE|-)",
                     RunCommand);
Registration extract_reg("codegen extract",
                         "print the code the sandbox would run from an LLM reply (FILE|-)",
                         ExtractCommand);

}  // namespace
}  // namespace ltlcg::cli
