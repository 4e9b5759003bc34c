// Recursive-descent parser for the sandbox's Python subset (grammar of CPython 3, reduced to
// what LLMs write for this task; see sandbox.h for the list).
//
// Computes the syntax tree of `code` (tokenized with lexer.h). Anything outside the subset
// (while, class, try, with, lambda, dict literals, decorators, *args...) is a SyntaxError
// that names the construct and the line, so the model can rewrite it. Nesting is bounded by
// SandboxLimits::max_nesting (brackets, unary operators, blocks) and every expression tree's
// height by max_eval_depth, so neither the parser nor anything walking the tree can overflow
// the stack. O(tokens).
#pragma once

#include <string_view>

#include "absl/status/statusor.h"
#include "core/codegen/ast.h"
#include "core/codegen/limits.h"

namespace ltlcg::codegen {

absl::StatusOr<Module> ParseModule(std::string_view code, const SandboxLimits& limits);

}  // namespace ltlcg::codegen
