#include "core/codegen/sandbox.h"

#include "core/codegen/errors.h"
#include "core/codegen/extract.h"
#include "core/codegen/interpreter.h"
#include "core/codegen/parser.h"
#include "core/util/status_macros.h"

namespace ltlcg::codegen {
namespace {

constexpr std::string_view kNoQuestion = "no function 'question' found in the reply";

absl::Status WrongResult(const Value& v) {
  std::string what = std::holds_alternative<NoneValue>(v) ? "None" : Cat("a ", TypeName(v));
  std::string hint;
  if (std::holds_alternative<NoneValue>(v)) {
    hint = "end question() with 'return <formula>'";
  } else if (std::holds_alternative<std::string>(v)) {
    hint = "build the formula with ap() and the ltl_* functions instead of returning text";
  } else if (std::holds_alternative<ListObj*>(v)) {
    hint = "combine the elements with ltl_and(...) or ltl_or(...)";
  } else if (std::holds_alternative<bool>(v)) {
    hint = "return a formula built with ap() and the ltl_* functions";
  }
  return absl::InvalidArgumentError(Cat("question() returned ", what, ", expected an LTL formula",
                                        hint.empty() ? "" : "; ", hint));
}

}  // namespace

absl::StatusOr<ltl::Formula> RunCode(std::string_view code, const SandboxLimits& limits) {
  if (code.size() > limits.max_code_bytes) {
    return LimitError("MemoryError", 0,
                      Cat("the code is longer than ", limits.max_code_bytes, " bytes"));
  }
  LTLCG_ASSIGN_OR_RETURN(Module module, ParseModule(code, limits));
  Interpreter interpreter(limits);
  LTLCG_RETURN_IF_ERROR(interpreter.Run(module));
  const Value* question = interpreter.Global("question");
  if (question == nullptr || !std::holds_alternative<FunctionObj*>(*question)) {
    return absl::InvalidArgumentError(std::string(kNoQuestion));
  }
  const int line = std::get<FunctionObj*>(*question)->def->line;
  LTLCG_ASSIGN_OR_RETURN(Value result, interpreter.Call(*question, CallArgs{}, line));
  if (const auto* f = std::get_if<ltl::Formula>(&result)) return *f;
  return WrongResult(result);
}

absl::StatusOr<CodegenOutput> RunGeneratedCode(std::string_view llm_reply,
                                               const SandboxLimits& limits) {
  if (llm_reply.size() > limits.max_reply_bytes) {
    return LimitError("MemoryError", 0,
                      Cat("the reply is longer than ", limits.max_reply_bytes, " bytes"));
  }
  CodegenOutput out;
  LTLCG_ASSIGN_OR_RETURN(out.code, ExtractCode(llm_reply));
  LTLCG_ASSIGN_OR_RETURN(out.formula, RunCode(out.code, limits));
  return out;
}

}  // namespace ltlcg::codegen
