// Tree-walking evaluator for the sandbox's Python subset (syntax tree of parser.h).
//
// Executes a module's top level (defs, imports, assignments), then lets the caller call a
// function it defined. Semantics follow CPython where the subset overlaps: lexical scopes
// (locals, enclosing functions, module globals, then builtins.h), reference semantics for
// lists, short-circuit and/or returning an operand, Python's slicing and floor division.
//
// Budgets (SandboxLimits): every statement and expression costs one step and copies cost
// by size, so any loop ends by max_steps; call depth and evaluator depth are bounded, so
// recursion ends in a RecursionError instead of a stack overflow; strings, lists and
// formulas are bounded in size. There is no way to reach files, the network, modules or
// object internals: names resolve only to what the code defined and to builtins.h, and
// attribute access exists only for the list and str methods listed in value.h.
//
// All objects (lists, functions, captured scopes) live in an arena freed with the
// interpreter, so nothing the code builds can leak or outlive the run.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "core/codegen/ast.h"
#include "core/codegen/limits.h"
#include "core/codegen/value.h"

namespace ltlcg::codegen {

// A scope: a function call's locals, a comprehension's variables, or the module globals.
struct Env {
  absl::flat_hash_map<std::string, Value> vars;
  Env* parent = nullptr;
  bool captured = false;  // a function defined here refers to it: keep it after the call
};

struct FunctionObj {
  const Stmt* def = nullptr;  // the `def` statement (owned by the Module)
  Env* closure = nullptr;
  std::vector<Value> defaults;  // one per parameter; meaningful where the param has one
};

struct CallArgs {
  std::vector<Value> positional;
  std::vector<std::pair<std::string, Value>> keywords;
};

class Interpreter {
 public:
  explicit Interpreter(const SandboxLimits& limits);
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  // Runs the module's top-level statements. The module must outlive the interpreter.
  absl::Status Run(const Module& module);
  // A module-level name, or null.
  const Value* Global(std::string_view name) const;
  // Calls any callable value as `callee(args)` written at `line`.
  absl::StatusOr<Value> Call(const Value& callee, CallArgs args, int line);

  // ---- services for builtins.cc ----
  const SandboxLimits& limits() const { return limits_; }
  ListObj* NewList(bool tuple = false);
  // Charges `units` steps; a RESOURCE_EXHAUSTED TimeoutError past max_steps.
  absl::Status Charge(int line, std::int64_t units);
  absl::Status CheckStringSize(std::size_t size, int line) const;
  absl::Status CheckListSize(std::size_t size, int line) const;
  absl::Status CheckFormula(const ltl::Formula& f, int line) const;
  // The elements of an iterable (list, tuple, str, range), copied.
  absl::StatusOr<std::vector<Value>> Materialize(const Value& v, int line);
  std::int64_t steps_used() const { return steps_; }

 private:
  enum class Flow { kNormal, kReturn, kBreak, kContinue };

  absl::StatusOr<Flow> ExecBlock(const Block& block, Env& env);
  absl::StatusOr<Flow> Exec(const Stmt& s, Env& env);
  absl::StatusOr<Flow> ExecFor(const Stmt& s, Env& env);
  absl::Status ExecImport(const Stmt& s, Env& env);
  absl::Status Assign(const Expr& target, Value value, Env& env);
  absl::Status AugAssign(const Stmt& s, Env& env);

  absl::StatusOr<Value> Eval(const Expr& e, Env& env);
  absl::StatusOr<Value> EvalInner(const Expr& e, Env& env);
  absl::StatusOr<Value> EvalCall(const Expr& e, Env& env);
  absl::StatusOr<Value> EvalCompare(const Expr& e, Env& env);
  absl::StatusOr<Value> EvalListComp(const Expr& e, Env& env);
  absl::Status CompLoop(const Expr& e, std::size_t gen, Env& scope, ListObj* out);
  absl::StatusOr<Value> EvalAttribute(const Expr& e, Env& env);
  absl::StatusOr<Value> Lookup(const std::string& name, Env& env, int line);
  absl::Status NameError(const std::string& name, Env& env, int line);

  absl::StatusOr<Value> CallUser(FunctionObj* fn, CallArgs args, int line);

  const SandboxLimits limits_;
  Env globals_;
  std::vector<std::unique_ptr<ListObj>> lists_;
  std::vector<std::unique_ptr<FunctionObj>> functions_;
  std::vector<std::unique_ptr<Env>> retained_;
  std::int64_t steps_ = 0;
  int call_depth_ = 0;
  int eval_depth_ = 0;
  Value return_value_;
};

// Python operators on values, shared by the evaluator and augmented assignment.
absl::StatusOr<Value> ApplyBinary(Interpreter& in, BinaryOp op, const Value& a, const Value& b,
                                  int line);
absl::StatusOr<Value> ApplyCompare(Interpreter& in, CompareOp op, const Value& a, const Value& b,
                                   int line);
// Python's indexing and slicing on list, tuple, str and range.
absl::StatusOr<Value> GetItem(Interpreter& in, const Value& container, const Value& index,
                              int line);
absl::StatusOr<Value> GetSlice(Interpreter& in, const Value& container, const Value* lower,
                               const Value* upper, const Value* step, int line);

}  // namespace ltlcg::codegen
