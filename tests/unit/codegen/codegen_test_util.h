// Shared helpers of the codegen tests: run code and get the formula in Spot syntax or the
// failure reason, and parse expected formulas.
#pragma once

#include <string>
#include <string_view>

#include "core/codegen/sandbox.h"
#include "core/ltl/parser.h"
#include "core/ltl/printer.h"
#include "gtest/gtest.h"

namespace ltlcg::codegen::testing {

inline ltl::Formula Spot(std::string_view text) {
  ltl::ParseOptions options;
  options.syntax = ltl::Syntax::kSpot;
  auto f = ltl::ParseFormula(text, options);
  EXPECT_TRUE(f.ok()) << f.status();
  return f.ok() ? *f : ltl::Formula::False();
}

// The formula as Spot text, or "ERROR: <failure reason>".
inline std::string RunReply(std::string_view reply, const SandboxLimits& limits = {}) {
  auto out = RunGeneratedCode(reply, limits);
  if (!out.ok()) return "ERROR: " + std::string(out.status().message());
  return ltl::ToSpot(out->formula);
}

// The failure reason of a reply that must fail (empty when it unexpectedly succeeds).
inline std::string FailureOf(std::string_view reply, const SandboxLimits& limits = {}) {
  auto out = RunGeneratedCode(reply, limits);
  EXPECT_FALSE(out.ok()) << "unexpectedly produced " << ltl::ToSpot(out->formula);
  return out.ok() ? "" : std::string(out.status().message());
}

}  // namespace ltlcg::codegen::testing
