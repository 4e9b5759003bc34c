// libFuzzer target for the LLM-reply extractor. For every input: ExtractCode returns code or
// the "no function 'question'" error, never crashes; extracted code contains a def line and
// every one of its lines comes from the reply (possibly dedented), so the extractor never
// invents text (replies with <think> sections, which are cut out, excepted); then the whole reply
// runs through RunGeneratedCode, which must answer with a formula or a well-formed error. Any
// violation aborts.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/codegen/extract.h"
#include "core/codegen/sandbox.h"

namespace {

[[noreturn]] void Fail(const char* what, std::string_view input, std::string_view detail) {
  std::fprintf(stderr, "%s\ninput: %.*s\n%.*s\n", what, static_cast<int>(input.size()),
               input.data(), static_cast<int>(detail.size()), detail.data());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view reply(reinterpret_cast<const char*>(data), size);
  auto code = ltlcg::codegen::ExtractCode(reply);
  if (!code.ok()) {
    if (code.status().message() != "no function 'question' found in the reply") {
      Fail("unexpected extraction error", reply, code.status().ToString());
    }
  } else if (reply.find("<think>") == std::string_view::npos) {  // removal joins lines
    if (code->find("def") == std::string::npos) Fail("code without a def", reply, *code);
    std::size_t start = 0;
    while (start < code->size()) {
      std::size_t end = code->find('\n', start);
      if (end == std::string::npos) end = code->size();
      std::string_view line(code->data() + start, end - start);
      if (!line.empty() && reply.find(line) == std::string_view::npos) {
        // CRLF is normalised; allow a line that appears with a trailing \r in the reply.
        if (reply.find(std::string(line) + "\r") == std::string_view::npos) {
          Fail("extracted line not in the reply", reply, line);
        }
      }
      start = end + 1;
    }
  }
  ltlcg::codegen::SandboxLimits limits;
  limits.max_steps = 20000;
  auto run = ltlcg::codegen::RunGeneratedCode(reply, limits);
  if (!run.ok() && run.status().message().empty()) Fail("empty failure reason", reply, "");
  if (!run.ok() && run.status().code() != absl::StatusCode::kInvalidArgument &&
      run.status().code() != absl::StatusCode::kResourceExhausted) {
    Fail("unexpected status code", reply, run.status().ToString());
  }
  return 0;
}
