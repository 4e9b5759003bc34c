// libFuzzer target for the code-generation sandbox: the input is Python source run as the
// body of a reply. Whatever the bytes, RunCode must return a formula or an error (INVALID_
// ARGUMENT for wrong code, RESOURCE_EXHAUSTED for a broken limit), never crash, hang or
// overflow the stack; an error has a message; a formula respects the size limits and prints
// to Spot text that parses back to the identical formula. Any violation aborts.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/codegen/sandbox.h"
#include "core/ltl/parser.h"
#include "core/ltl/printer.h"

namespace {

[[noreturn]] void Fail(const char* what, std::string_view input, std::string_view detail) {
  std::fprintf(stderr, "%s\ninput: %.*s\n%.*s\n", what, static_cast<int>(input.size()),
               input.data(), static_cast<int>(detail.size()), detail.data());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view code(reinterpret_cast<const char*>(data), size);
  ltlcg::codegen::SandboxLimits limits;
  limits.max_steps = 20000;  // keeps each run short; the limits are exercised all the same
  auto result = ltlcg::codegen::RunCode(code, limits);
  if (!result.ok()) {
    const auto c = result.status().code();
    if (c != absl::StatusCode::kInvalidArgument && c != absl::StatusCode::kResourceExhausted) {
      Fail("unexpected status code", code, result.status().ToString());
    }
    if (result.status().message().empty()) Fail("empty failure reason", code, "");
    return 0;
  }
  if (result->tree_size() > limits.max_formula_size || result->depth() > limits.max_formula_depth) {
    Fail("formula over the limits", code, ltlcg::ltl::ToSpot(*result));
  }
  const std::string spot = ltlcg::ltl::ToSpot(*result);
  ltlcg::ltl::ParseOptions options;
  options.syntax = ltlcg::ltl::Syntax::kSpot;
  options.limits.max_length = spot.size() + 16;
  options.limits.max_depth = 4 * limits.max_formula_depth;
  options.limits.max_nodes = 4 * limits.max_formula_size;
  auto back = ltlcg::ltl::ParseFormula(spot, options);
  if (!back.ok() || *back != *result) {
    Fail("printed formula does not parse back", code,
         back.ok() ? ltlcg::ltl::ToSpot(*back) : back.status().ToString());
  }
  return 0;
}
