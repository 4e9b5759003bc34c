// Running an LLM reply in the sandbox: the paper's "execute the generated code", without a
// Python interpreter.
//
// RunGeneratedCode extracts the code from the reply (extract.h), parses it (parser.h), runs
// its top level and then `question()` (interpreter.h) with the LTL library of builtins.h, and
// returns the formula question() returned together with the code that ran.
//
// The Python subset: def (with defaults and keyword arguments; helpers and nested functions),
// return, if/elif/else, for over lists, tuples, strings, range, reversed, zip and enumerate
// (with break/continue), assignment (chained, tuple unpacking, item assignment, augmented
// += -= *= ...), expressions with str (single, double, triple-quoted, escapes, f-strings),
// int, bool, None, lists, tuples, list comprehensions with if, indexing and slicing, + on
// strings and lists, * repetition, comparisons, in, is, not/and/or, conditional expressions,
// calls with *args unpacking; imports only as `from ltl_operators import ...`. Not supported
// (a SyntaxError that says so): while, lambda, class, try, with, global, dict/set literals,
// decorators, floats.
//
// On failure the status message IS the failure reason for the retry loop, Python-like and
// with the line in the returned code, e.g.
//   NameError: name 'ltl_release' is not defined (line 7); there is no release operator; ...
//   TypeError: ltl_until() takes 2 arguments but 3 were given (line 9)
//   SyntaxError: expected ':' (line 4); found the end of the line
//   question() returned a list, expected an LTL formula; ...
//   no function 'question' found in the reply
// Status codes: INVALID_ARGUMENT for wrong code, RESOURCE_EXHAUSTED for a broken limit
// (steps, recursion, sizes). Thread-safe: runs share nothing.
#pragma once

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/codegen/limits.h"
#include "core/ltl/formula.h"

namespace ltlcg::codegen {

struct CodegenOutput {
  ltl::Formula formula;
  std::string code;  // the extracted code that ran (line numbers of errors refer to it)
};

absl::StatusOr<CodegenOutput> RunGeneratedCode(std::string_view llm_reply,
                                               const SandboxLimits& limits = {});

// The same on code that is already extracted (tests, fuzzing, the CLI's --code mode).
absl::StatusOr<ltl::Formula> RunCode(std::string_view code, const SandboxLimits& limits = {});

}  // namespace ltlcg::codegen
