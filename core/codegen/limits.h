// Resource limits of the code-generation sandbox. Every limit turns hostile or runaway code
// into an error with a Python-like message, never a crash, a hang or a stack overflow. The
// defaults are far above what a real reply needs (a typical reply runs a few hundred steps)
// and small enough that one run costs at most a few milliseconds and a few megabytes.
#pragma once

#include <cstddef>
#include <cstdint>

namespace ltlcg::codegen {

struct SandboxLimits {
  std::size_t max_reply_bytes = 1 << 20;   // raw LLM reply, prose included
  std::size_t max_code_bytes = 256 << 10;  // extracted code
  std::size_t max_tokens = 100000;
  // Nesting of brackets, unary operators and indented blocks in the source (parser depth).
  int max_nesting = 100;
  // Work units: one per statement and expression evaluated, plus one per element or 16
  // characters copied, so big loops and big copies both run out.
  std::int64_t max_steps = 200000;
  // Python-level call depth (recursion in helper functions).
  int max_call_depth = 50;
  // Nesting of the evaluator itself (expressions within calls within expressions); bounds
  // the C++ stack independently of how the depth is reached.
  int max_eval_depth = 400;
  std::size_t max_string_length = 100000;
  std::size_t max_list_length = 100000;
  std::uint32_t max_formula_size = 10000;  // tree nodes (Formula::tree_size)
  std::uint32_t max_formula_depth = 200;
};

}  // namespace ltlcg::codegen
