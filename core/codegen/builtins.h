// The functions the generated code may call: the paper's LTL library (module
// `ltl_operators`) and the few Python builtins LLM code uses, plus list and str methods.
//
// LTL library (they build core/ltl Formulas directly, never LTL text):
//   ap(obj), ap(action, obj)      proposition `obj` (the action is informational)
//   ltl_and(a, b, ...), ltl_or(a, b, ...)   two or more formulas, or one list/tuple of them
//   ltl_not(a), ltl_next(a), ltl_eventually(a), ltl_always(a)
//   ltl_until(a, b), ltl_imply(a, b), ltl_equiv(a, b)
// Where a formula is expected, a formula or a bool (the constant true/false) is accepted. A
// str is a TypeError whose hint says to write ap('name'): a string may be a proposition name
// or LTL text the model wrote by hand, and guessing would silently change the task.
//
// Python builtins: len range reversed zip enumerate list tuple str int bool print (print
// discards its output). List methods: append extend pop insert index count; str methods:
// format lower upper strip replace join split startswith endswith.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/codegen/interpreter.h"
#include "core/codegen/value.h"

namespace ltlcg::codegen {

inline constexpr std::string_view kLtlModule = "ltl_operators";

std::optional<int> FindBuiltin(std::string_view name);
std::string_view BuiltinName(int id);
// Every builtin's name (for "did you mean" hints).
const std::vector<std::string>& BuiltinNames();
// The names `from ltl_operators import ...` accepts: the LTL functions and `prefix`.
const std::vector<std::string>& LtlModuleNames();

absl::StatusOr<Value> CallBuiltin(Interpreter& in, int id, CallArgs args, int line);

std::optional<MethodId> FindMethod(const Value& receiver, std::string_view name);
absl::StatusOr<Value> CallMethod(Interpreter& in, const BoundMethod& m, CallArgs args, int line);

// The hint for an undefined name: how to express operators the library lacks (release, weak
// until), the library's name for a synonym (ltl_finally -> ltl_eventually), else the closest
// visible name, else the list of LTL functions for an unknown ltl_* name. May be empty.
std::string MissingNameHint(std::string_view name, const std::vector<std::string>& visible);

}  // namespace ltlcg::codegen
