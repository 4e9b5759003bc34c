// Runtime values of the sandbox: None, bool, int, str, list, tuple, range, LTL formula,
// functions (user-defined and built-in) and bound methods (list.append, str.format, ...).
//
// Lists and tuples are owned by the interpreter's arena (interpreter.h) and referenced by raw
// pointer, so aliasing and mutation behave as in Python, reference cycles (`a.append(a)`)
// cannot leak, and freeing deep structures never recurses.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "absl/status/statusor.h"
#include "core/ltl/formula.h"

namespace ltlcg::codegen {

struct ListObj;
struct FunctionObj;

struct NoneValue {};

// A built-in function: an index into the table of builtins.h.
struct BuiltinRef {
  int id;
};

enum class MethodId : std::uint8_t {
  kAppend,
  kExtend,
  kPop,
  kInsert,
  kIndex,
  kCount,  // list
  kFormat,
  kLower,
  kUpper,
  kStrip,
  kReplace,
  kJoin,
  kSplit,
  kStartswith,  // str
  kEndswith,
};

struct BoundMethod {
  MethodId id;
  ListObj* list = nullptr;  // receiver when a list method
  std::string str;          // receiver when a str method
};

// range(start, stop, step), kept lazy so `for i in range(10**9)` costs nothing until run
// (and then runs out of steps).
struct RangeValue {
  std::int64_t start = 0, stop = 0, step = 1;
  std::int64_t size() const;
  std::int64_t at(std::int64_t i) const { return start + i * step; }
};

using Value = std::variant<NoneValue, bool, std::int64_t, std::string, ListObj*, ltl::Formula,
                           FunctionObj*, BuiltinRef, BoundMethod, RangeValue>;

struct ListObj {
  std::vector<Value> items;
  bool is_tuple = false;
};

// Python's type name ('str', 'list', 'NoneType', ...); formulas are 'LTL formula'.
std::string TypeName(const Value& v);
bool Truthy(const Value& v);

// Python's == (deep on lists and tuples). Fails only on structures nested deeper than
// `max_depth` (a cyclic list compared with itself).
absl::StatusOr<bool> ValuesEqual(const Value& a, const Value& b, int max_depth = 100);

// Python's repr() / str(), stopping once the text exceeds `max_length` (the caller reports
// the overflow), so a cyclic or huge list cannot blow up. Formulas print as Spot infix.
std::string Repr(const Value& v, std::size_t max_length);
std::string Str(const Value& v, std::size_t max_length);

}  // namespace ltlcg::codegen
