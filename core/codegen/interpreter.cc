#include "core/codegen/interpreter.h"

#include <algorithm>
#include <limits>

#include "absl/cleanup/cleanup.h"
#include "absl/strings/str_join.h"
#include "core/codegen/builtins.h"
#include "core/codegen/errors.h"
#include "core/util/status_macros.h"

namespace ltlcg::codegen {
namespace {

using ltl::Formula;

bool AsNumber(const Value& v, std::int64_t* out) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) {
    *out = *i;
    return true;
  }
  if (const auto* b = std::get_if<bool>(&v)) {
    *out = *b ? 1 : 0;
    return true;
  }
  return false;
}

std::string_view BinaryOpText(BinaryOp op) {
  switch (op) {
    case BinaryOp::kAdd:
      return "+";
    case BinaryOp::kSub:
      return "-";
    case BinaryOp::kMul:
      return "*";
    case BinaryOp::kDiv:
      return "/";
    case BinaryOp::kFloorDiv:
      return "//";
    case BinaryOp::kMod:
      return "%";
    case BinaryOp::kPow:
      return "**";
    case BinaryOp::kBitOr:
      return "|";
    case BinaryOp::kBitAnd:
      return "&";
    case BinaryOp::kBitXor:
      return "^";
    case BinaryOp::kLShift:
      return "<<";
    default:
      return ">>";
  }
}

absl::Status Overflow(int line) {
  return PyError("OverflowError", line, "integer result too large");
}

absl::StatusOr<std::int64_t> IntArithmetic(BinaryOp op, std::int64_t x, std::int64_t y, int line) {
  std::int64_t r = 0;
  switch (op) {
    case BinaryOp::kAdd:
      if (__builtin_add_overflow(x, y, &r)) return Overflow(line);
      return r;
    case BinaryOp::kSub:
      if (__builtin_sub_overflow(x, y, &r)) return Overflow(line);
      return r;
    case BinaryOp::kMul:
      if (__builtin_mul_overflow(x, y, &r)) return Overflow(line);
      return r;
    case BinaryOp::kFloorDiv:
    case BinaryOp::kMod: {
      if (y == 0) return PyError("ZeroDivisionError", line, "integer division or modulo by zero");
      if (x == std::numeric_limits<std::int64_t>::min() && y == -1) {
        if (op == BinaryOp::kMod) return std::int64_t{0};
        return Overflow(line);
      }
      std::int64_t q = x / y, m = x % y;
      if (m != 0 && ((m < 0) != (y < 0))) {
        --q;
        m += y;
      }
      return op == BinaryOp::kFloorDiv ? q : m;
    }
    case BinaryOp::kPow: {
      if (y < 0) {
        return PyError("ValueError", line, "negative exponents are not supported (no floats)");
      }
      std::int64_t result = 1, base = x;
      while (y > 0) {
        if (y & 1 && __builtin_mul_overflow(result, base, &result)) return Overflow(line);
        y >>= 1;
        if (y > 0 && __builtin_mul_overflow(base, base, &base)) return Overflow(line);
      }
      return result;
    }
    case BinaryOp::kBitOr:
      return x | y;
    case BinaryOp::kBitAnd:
      return x & y;
    case BinaryOp::kBitXor:
      return x ^ y;
    case BinaryOp::kLShift:
      if (y < 0) return PyError("ValueError", line, "negative shift count");
      if (y >= 63 || (x != 0 && (x > (std::numeric_limits<std::int64_t>::max() >> y) ||
                                 x < (std::numeric_limits<std::int64_t>::min() >> y)))) {
        return Overflow(line);
      }
      return x * (std::int64_t{1} << y);
    case BinaryOp::kRShift:
      if (y < 0) return PyError("ValueError", line, "negative shift count");
      return y >= 63 ? (x < 0 ? -1 : 0) : x >> y;
    default:
      return PyError("TypeError", line, "true division '/' is not supported (no floats)",
                     "use '//' for integer division");
  }
}

// Sequence repetition (`s * n`, `[x] * n`), sized before anything is allocated.
absl::StatusOr<Value> Repeat(Interpreter& in, const Value& seq, std::int64_t n, int line) {
  n = std::max<std::int64_t>(n, 0);
  if (const auto* s = std::get_if<std::string>(&seq)) {
    if (s->empty()) return std::string();  // also keeps '' * 10**18 from looping
    if (!s->empty() && n > static_cast<std::int64_t>(in.limits().max_string_length / s->size())) {
      return in.CheckStringSize(in.limits().max_string_length + 1, line);
    }
    std::string out;
    out.reserve(s->size() * static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i) out += *s;
    LTLCG_RETURN_IF_ERROR(in.Charge(line, static_cast<std::int64_t>(out.size() / 16)));
    return out;
  }
  const ListObj* l = std::get<ListObj*>(seq);
  if (l->items.empty()) return in.NewList(l->is_tuple);
  if (n > static_cast<std::int64_t>(in.limits().max_list_length / l->items.size())) {
    return in.CheckListSize(in.limits().max_list_length + 1, line);
  }
  const std::int64_t total = n * static_cast<std::int64_t>(l->items.size());
  LTLCG_RETURN_IF_ERROR(in.Charge(line, total));
  ListObj* out = in.NewList(l->is_tuple);
  out->items.reserve(static_cast<std::size_t>(total));
  for (std::int64_t i = 0; i < n; ++i) {
    out->items.insert(out->items.end(), l->items.begin(), l->items.end());
  }
  return out;
}

bool IsSequence(const Value& v) {
  return std::holds_alternative<std::string>(v) || std::holds_alternative<ListObj*>(v);
}

}  // namespace

absl::StatusOr<Value> ApplyBinary(Interpreter& in, BinaryOp op, const Value& a, const Value& b,
                                  int line) {
  std::int64_t x, y;
  if (AsNumber(a, &x) && AsNumber(b, &y)) {
    // bool op bool stays bool for the bitwise operators, as in Python.
    if (std::holds_alternative<bool>(a) && std::holds_alternative<bool>(b) &&
        (op == BinaryOp::kBitAnd || op == BinaryOp::kBitOr || op == BinaryOp::kBitXor)) {
      LTLCG_ASSIGN_OR_RETURN(std::int64_t r, IntArithmetic(op, x, y, line));
      return r != 0;
    }
    LTLCG_ASSIGN_OR_RETURN(std::int64_t r, IntArithmetic(op, x, y, line));
    return r;
  }
  if (op == BinaryOp::kAdd) {
    const auto* s1 = std::get_if<std::string>(&a);
    const auto* s2 = std::get_if<std::string>(&b);
    if (s1 && s2) {
      LTLCG_RETURN_IF_ERROR(in.CheckStringSize(s1->size() + s2->size(), line));
      LTLCG_RETURN_IF_ERROR(
          in.Charge(line, static_cast<std::int64_t>((s1->size() + s2->size()) / 16)));
      return *s1 + *s2;
    }
    const auto* l1 = std::get_if<ListObj*>(&a);
    const auto* l2 = std::get_if<ListObj*>(&b);
    if (l1 && l2 && (*l1)->is_tuple == (*l2)->is_tuple) {
      const std::size_t n = (*l1)->items.size() + (*l2)->items.size();
      LTLCG_RETURN_IF_ERROR(in.CheckListSize(n, line));
      LTLCG_RETURN_IF_ERROR(in.Charge(line, static_cast<std::int64_t>(n)));
      ListObj* out = in.NewList((*l1)->is_tuple);
      out->items = (*l1)->items;
      out->items.insert(out->items.end(), (*l2)->items.begin(), (*l2)->items.end());
      return out;
    }
  }
  if (op == BinaryOp::kMul) {
    if (IsSequence(a) && AsNumber(b, &y)) return Repeat(in, a, y, line);
    if (IsSequence(b) && AsNumber(a, &x)) return Repeat(in, b, x, line);
  }
  const std::string msg = Cat("unsupported operand type(s) for ", BinaryOpText(op), ": '",
                              TypeName(a), "' and '", TypeName(b), "'");
  const bool formula = std::holds_alternative<Formula>(a) || std::holds_alternative<Formula>(b);
  if (formula) {
    return PyError("TypeError", line, msg,
                   "combine formulas with ltl_and(a, b), ltl_or(a, b), ltl_not(a) and the other "
                   "ltl_* functions");
  }
  if (op == BinaryOp::kMod && std::holds_alternative<std::string>(a)) {
    return PyError("TypeError", line, "'%' string formatting is not supported", "use an f-string");
  }
  if (op == BinaryOp::kDiv) {
    return PyError("TypeError", line, "true division '/' is not supported (no floats)",
                   "use '//' for integer division");
  }
  return PyError("TypeError", line, msg);
}

absl::StatusOr<Value> ApplyCompare(Interpreter& in, CompareOp op, const Value& a, const Value& b,
                                   int line) {
  switch (op) {
    case CompareOp::kEq:
    case CompareOp::kNe: {
      LTLCG_ASSIGN_OR_RETURN(bool eq, ValuesEqual(a, b));
      return eq == (op == CompareOp::kEq);
    }
    case CompareOp::kIs:
    case CompareOp::kIsNot: {
      bool same;
      if (a.index() != b.index()) {
        same = false;
      } else if (const auto* l = std::get_if<ListObj*>(&a)) {
        same = *l == std::get<ListObj*>(b);
      } else {
        LTLCG_ASSIGN_OR_RETURN(same, ValuesEqual(a, b));
      }
      return same == (op == CompareOp::kIs);
    }
    case CompareOp::kIn:
    case CompareOp::kNotIn: {
      bool found = false;
      if (const auto* hay = std::get_if<std::string>(&b)) {
        const auto* needle = std::get_if<std::string>(&a);
        if (needle == nullptr) {
          return PyError("TypeError", line,
                         Cat("'in <string>' requires string as left operand, not ", TypeName(a)));
        }
        LTLCG_RETURN_IF_ERROR(in.Charge(line, static_cast<std::int64_t>(hay->size() / 16)));
        found = hay->find(*needle) != std::string::npos;
      } else if (const auto* l = std::get_if<ListObj*>(&b)) {
        LTLCG_RETURN_IF_ERROR(in.Charge(line, static_cast<std::int64_t>((*l)->items.size())));
        for (const Value& item : (*l)->items) {
          LTLCG_ASSIGN_OR_RETURN(found, ValuesEqual(a, item));
          if (found) break;
        }
      } else if (const auto* r = std::get_if<RangeValue>(&b)) {
        std::int64_t x;
        if (AsNumber(a, &x)) {
          found = r->step > 0 ? (x >= r->start && x < r->stop) : (x <= r->start && x > r->stop);
          found = found && (x - r->start) % r->step == 0;
        }
      } else {
        return PyError("TypeError", line,
                       Cat("argument of type '", TypeName(b), "' is not iterable"));
      }
      return found == (op == CompareOp::kIn);
    }
    default:
      break;
  }
  int cmp = 0;
  std::int64_t x, y;
  if (AsNumber(a, &x) && AsNumber(b, &y)) {
    cmp = x < y ? -1 : x > y ? 1 : 0;
  } else if (std::holds_alternative<std::string>(a) && std::holds_alternative<std::string>(b)) {
    cmp = std::get<std::string>(a).compare(std::get<std::string>(b));
  } else {
    static constexpr std::string_view kText[] = {"==", "!=", "<", "<=", ">", ">="};
    return PyError("TypeError", line,
                   Cat("'", kText[static_cast<int>(op)], "' not supported between instances of '",
                       TypeName(a), "' and '", TypeName(b), "'"));
  }
  switch (op) {
    case CompareOp::kLt:
      return cmp < 0;
    case CompareOp::kLe:
      return cmp <= 0;
    case CompareOp::kGt:
      return cmp > 0;
    default:
      return cmp >= 0;
  }
}

namespace {

std::string_view SequenceName(const Value& v) {
  if (std::holds_alternative<std::string>(v)) return "string";
  if (std::holds_alternative<RangeValue>(v)) return "range object";
  return std::get<ListObj*>(v)->is_tuple ? "tuple" : "list";
}

std::int64_t Length(const Value& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return static_cast<std::int64_t>(s->size());
  if (const auto* r = std::get_if<RangeValue>(&v)) return r->size();
  return static_cast<std::int64_t>(std::get<ListObj*>(v)->items.size());
}

absl::Status NotSubscriptable(const Value& v, int line) {
  if (std::holds_alternative<Formula>(v)) {
    return PyError("TypeError", line, "'LTL formula' object is not subscriptable",
                   "formulas are built with the ltl_* functions and cannot be taken apart");
  }
  return PyError("TypeError", line, Cat("'", TypeName(v), "' object is not subscriptable"));
}

}  // namespace

absl::StatusOr<Value> GetItem(Interpreter& in, const Value& container, const Value& index,
                              int line) {
  (void)in;
  if (!IsSequence(container) && !std::holds_alternative<RangeValue>(container)) {
    return NotSubscriptable(container, line);
  }
  std::int64_t i;
  if (!AsNumber(index, &i)) {
    return PyError(
        "TypeError", line,
        Cat(SequenceName(container), " indices must be integers, not ", TypeName(index)));
  }
  const std::int64_t n = Length(container);
  if (i < 0) i += n;
  if (i < 0 || i >= n) {
    return PyError("IndexError", line, Cat(SequenceName(container), " index out of range"));
  }
  if (const auto* s = std::get_if<std::string>(&container)) {
    return std::string(1, (*s)[static_cast<std::size_t>(i)]);
  }
  if (const auto* r = std::get_if<RangeValue>(&container)) return r->at(i);
  return std::get<ListObj*>(container)->items[static_cast<std::size_t>(i)];
}

absl::StatusOr<Value> GetSlice(Interpreter& in, const Value& container, const Value* lower,
                               const Value* upper, const Value* step, int line) {
  if (!IsSequence(container) && !std::holds_alternative<RangeValue>(container)) {
    return NotSubscriptable(container, line);
  }
  auto bound = [&](const Value* v, std::int64_t* out) -> absl::StatusOr<bool> {
    if (v == nullptr || std::holds_alternative<NoneValue>(*v)) return false;
    if (!AsNumber(*v, out)) {
      return PyError("TypeError", line, "slice indices must be integers or None");
    }
    return true;
  };
  std::int64_t st = 1, lo = 0, hi = 0;
  LTLCG_RETURN_IF_ERROR(bound(step, &st).status());
  if (st == 0) return PyError("ValueError", line, "slice step cannot be zero");
  const std::int64_t n = Length(container);
  LTLCG_ASSIGN_OR_RETURN(bool has_lo, bound(lower, &lo));
  LTLCG_ASSIGN_OR_RETURN(bool has_hi, bound(upper, &hi));
  // CPython's PySlice_AdjustIndices.
  auto adjust = [&](bool has, std::int64_t v, std::int64_t def) {
    if (!has) return def;
    if (v < 0) {
      v += n;
      if (v < 0) v = st < 0 ? -1 : 0;
    } else if (v >= n) {
      v = st < 0 ? n - 1 : n;
    }
    return v;
  };
  lo = adjust(has_lo, lo, st < 0 ? n - 1 : 0);
  hi = adjust(has_hi, hi, st < 0 ? -1 : n);
  // Count first: a slice of range(2**40) must fail on its size, not allocate it.
  std::int64_t count = 0;
  if (st > 0 && lo < hi) count = (hi - lo - 1) / st + 1;
  if (st < 0 && lo > hi) count = (lo - hi - 1) / (-st) + 1;
  if (std::holds_alternative<std::string>(container)) {
    LTLCG_RETURN_IF_ERROR(in.CheckStringSize(static_cast<std::size_t>(count), line));
  } else {
    LTLCG_RETURN_IF_ERROR(in.CheckListSize(static_cast<std::size_t>(count), line));
  }
  LTLCG_RETURN_IF_ERROR(in.Charge(line, count));
  std::vector<std::int64_t> picks;
  picks.reserve(static_cast<std::size_t>(count));
  for (std::int64_t k = 0, i = lo; k < count; ++k, i += st) picks.push_back(i);
  if (const auto* s = std::get_if<std::string>(&container)) {
    std::string out;
    for (std::int64_t i : picks) out += (*s)[static_cast<std::size_t>(i)];
    return out;
  }
  ListObj* out = in.NewList(false);
  if (const auto* r = std::get_if<RangeValue>(&container)) {
    for (std::int64_t i : picks) out->items.emplace_back(r->at(i));
    return out;
  }
  const ListObj* l = std::get<ListObj*>(container);
  out->is_tuple = l->is_tuple;
  for (std::int64_t i : picks) out->items.push_back(l->items[static_cast<std::size_t>(i)]);
  return out;
}

Interpreter::Interpreter(const SandboxLimits& limits) : limits_(limits) {
  // So that the usual `if __name__ == "__main__": print(question())` tail runs harmlessly.
  globals_.vars["__name__"] = std::string("__main__");
}
Interpreter::~Interpreter() = default;

ListObj* Interpreter::NewList(bool tuple) {
  lists_.push_back(std::make_unique<ListObj>());
  lists_.back()->is_tuple = tuple;
  return lists_.back().get();
}

absl::Status Interpreter::Charge(int line, std::int64_t units) {
  steps_ += std::max<std::int64_t>(units, 0);
  if (steps_ <= limits_.max_steps) return absl::OkStatus();
  return LimitError("TimeoutError", line,
                    Cat("the code ran for more than ", limits_.max_steps,
                        " steps; loops must be small and finite"));
}

absl::Status Interpreter::CheckStringSize(std::size_t size, int line) const {
  if (size <= limits_.max_string_length) return absl::OkStatus();
  return LimitError("MemoryError", line,
                    Cat("string longer than ", limits_.max_string_length, " characters"));
}

absl::Status Interpreter::CheckListSize(std::size_t size, int line) const {
  if (size <= limits_.max_list_length) return absl::OkStatus();
  return LimitError("MemoryError", line,
                    Cat("list longer than ", limits_.max_list_length, " elements"));
}

absl::Status Interpreter::CheckFormula(const Formula& f, int line) const {
  if (f.tree_size() > limits_.max_formula_size) {
    return LimitError(
        "MemoryError", line,
        Cat("LTL formula too large (more than ", limits_.max_formula_size, " nodes)"));
  }
  if (f.depth() > limits_.max_formula_depth) {
    return LimitError(
        "MemoryError", line,
        Cat("LTL formula nested too deeply (more than ", limits_.max_formula_depth, " levels)"));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::vector<Value>> Interpreter::Materialize(const Value& v, int line) {
  std::vector<Value> out;
  if (const auto* l = std::get_if<ListObj*>(&v)) {
    LTLCG_RETURN_IF_ERROR(Charge(line, static_cast<std::int64_t>((*l)->items.size())));
    return (*l)->items;
  }
  if (const auto* r = std::get_if<RangeValue>(&v)) {
    const std::int64_t n = r->size();
    LTLCG_RETURN_IF_ERROR(CheckListSize(static_cast<std::size_t>(n), line));
    LTLCG_RETURN_IF_ERROR(Charge(line, n));
    for (std::int64_t i = 0; i < n; ++i) out.emplace_back(r->at(i));
    return out;
  }
  if (const auto* s = std::get_if<std::string>(&v)) {
    LTLCG_RETURN_IF_ERROR(Charge(line, static_cast<std::int64_t>(s->size())));
    // One element per UTF-8 code point, as Python iterates characters.
    for (std::size_t i = 0; i < s->size();) {
      std::size_t j = i + 1;
      while (j < s->size() && (static_cast<unsigned char>((*s)[j]) & 0xC0) == 0x80) ++j;
      out.emplace_back(s->substr(i, j - i));
      i = j;
    }
    return out;
  }
  std::string hint;
  if (std::holds_alternative<Formula>(v)) hint = "only lists, tuples, strings and range() are";
  return PyError("TypeError", line, Cat("'", TypeName(v), "' object is not iterable"),
                 hint.empty() ? "" : Cat(hint, " iterable"));
}

const Value* Interpreter::Global(std::string_view name) const {
  auto it = globals_.vars.find(std::string(name));
  return it == globals_.vars.end() ? nullptr : &it->second;
}

absl::Status Interpreter::Run(const Module& module) {
  LTLCG_ASSIGN_OR_RETURN(Flow flow, ExecBlock(module.body, globals_));
  if (flow == Flow::kNormal) return absl::OkStatus();
  // The parser accepts break/continue anywhere; Python rejects them outside loops.
  return PyError("SyntaxError", 0,
                 flow == Flow::kBreak ? "'break' outside loop" : "'continue' outside loop");
}

// ---- statements ----

absl::StatusOr<Interpreter::Flow> Interpreter::ExecBlock(const Block& block, Env& env) {
  for (const auto& s : block) {
    LTLCG_ASSIGN_OR_RETURN(Flow flow, Exec(*s, env));
    if (flow != Flow::kNormal) return flow;
  }
  return Flow::kNormal;
}

absl::StatusOr<Interpreter::Flow> Interpreter::Exec(const Stmt& s, Env& env) {
  LTLCG_RETURN_IF_ERROR(Charge(s.line, 1));
  if (++eval_depth_ > limits_.max_eval_depth) {
    --eval_depth_;
    return LimitError("RecursionError", s.line, "maximum recursion depth exceeded");
  }
  absl::Cleanup leave = [this] { --eval_depth_; };
  switch (s.kind) {
    case StmtKind::kExpr: {
      LTLCG_RETURN_IF_ERROR(Eval(*s.value, env).status());
      return Flow::kNormal;
    }
    case StmtKind::kAssign: {
      LTLCG_ASSIGN_OR_RETURN(Value v, Eval(*s.value, env));
      for (const auto& t : s.targets) LTLCG_RETURN_IF_ERROR(Assign(*t, v, env));
      return Flow::kNormal;
    }
    case StmtKind::kAugAssign:
      LTLCG_RETURN_IF_ERROR(AugAssign(s, env));
      return Flow::kNormal;
    case StmtKind::kReturn:
      if (s.value) {
        LTLCG_ASSIGN_OR_RETURN(return_value_, Eval(*s.value, env));
      } else {
        return_value_ = NoneValue{};
      }
      if (&env == &globals_) return PyError("SyntaxError", s.line, "'return' outside function");
      return Flow::kReturn;
    case StmtKind::kIf: {
      LTLCG_ASSIGN_OR_RETURN(Value test, Eval(*s.test, env));
      return ExecBlock(Truthy(test) ? s.body : s.orelse, env);
    }
    case StmtKind::kFor:
      return ExecFor(s, env);
    case StmtKind::kDef: {
      auto fn = std::make_unique<FunctionObj>();
      fn->def = &s;
      fn->closure = &env;
      for (const auto& p : s.params) {
        if (p.default_value) {
          LTLCG_ASSIGN_OR_RETURN(Value d, Eval(*p.default_value, env));
          fn->defaults.push_back(std::move(d));
        } else {
          fn->defaults.emplace_back(NoneValue{});
        }
      }
      env.captured = true;
      env.vars[s.name] = fn.get();
      functions_.push_back(std::move(fn));
      return Flow::kNormal;
    }
    case StmtKind::kPass:
      return Flow::kNormal;
    case StmtKind::kBreak:
      return Flow::kBreak;
    case StmtKind::kContinue:
      return Flow::kContinue;
    case StmtKind::kImportFrom:
    case StmtKind::kImport:
      LTLCG_RETURN_IF_ERROR(ExecImport(s, env));
      return Flow::kNormal;
  }
  return absl::InternalError("unknown statement");
}

absl::StatusOr<Interpreter::Flow> Interpreter::ExecFor(const Stmt& s, Env& env) {
  LTLCG_ASSIGN_OR_RETURN(Value iterable, Eval(*s.value, env));
  auto body = [&](Value item) -> absl::StatusOr<Flow> {
    LTLCG_RETURN_IF_ERROR(Assign(*s.target, std::move(item), env));
    LTLCG_ASSIGN_OR_RETURN(Flow flow, ExecBlock(s.body, env));
    return flow;
  };
  if (const auto* r = std::get_if<RangeValue>(&iterable)) {
    const RangeValue range = *r;
    for (std::int64_t i = 0, n = range.size(); i < n; ++i) {
      LTLCG_RETURN_IF_ERROR(Charge(s.line, 1));
      LTLCG_ASSIGN_OR_RETURN(Flow flow, body(range.at(i)));
      if (flow == Flow::kBreak) break;
      if (flow == Flow::kReturn) return flow;
    }
    return Flow::kNormal;
  }
  LTLCG_ASSIGN_OR_RETURN(std::vector<Value> items, Materialize(iterable, s.value->line));
  for (Value& item : items) {
    LTLCG_RETURN_IF_ERROR(Charge(s.line, 1));
    LTLCG_ASSIGN_OR_RETURN(Flow flow, body(std::move(item)));
    if (flow == Flow::kBreak) break;
    if (flow == Flow::kReturn) return flow;
  }
  return Flow::kNormal;
}

absl::Status Interpreter::ExecImport(const Stmt& s, Env& env) {
  const std::string only = "only 'from ltl_operators import ...' is available";
  if (s.kind == StmtKind::kImport) {
    if (s.name == kLtlModule) {
      return PyError("ImportError", s.line, "'import ltl_operators' is not supported",
                     "write 'from ltl_operators import ap, ltl_and, ...'");
    }
    return PyError("ImportError", s.line,
                   Cat("import of '", s.name, "' is not allowed in the sandbox"), only);
  }
  if (s.name != kLtlModule) {
    return PyError("ImportError", s.line,
                   Cat("import from '", s.name, "' is not allowed in the sandbox"), only);
  }
  const auto& names = LtlModuleNames();
  for (const ImportName& n : s.names) {
    if (std::find(names.begin(), names.end(), n.name) == names.end()) {
      std::string hint = MissingNameHint(n.name, names);
      if (hint.empty()) {
        std::vector<std::string> fns(names.begin(), names.end() - 1);
        hint = Cat("the available functions are ", absl::StrJoin(fns, ", "));
      }
      return PyError("ImportError", s.line,
                     Cat("cannot import name '", n.name, "' from 'ltl_operators'"), hint);
    }
    // The paper's library exposes `prefix` (output format); here printing is the caller's
    // choice, so it is an ordinary flag. Functions bind under their (possibly aliased) name.
    if (n.name == "prefix") {
      env.vars[n.alias] = true;
    } else if (n.alias != n.name) {
      env.vars[n.alias] = BuiltinRef{*FindBuiltin(n.name)};
    }
  }
  return absl::OkStatus();
}

absl::Status Interpreter::Assign(const Expr& target, Value value, Env& env) {
  switch (target.kind) {
    case ExprKind::kName:
      env.vars[target.text] = std::move(value);
      return absl::OkStatus();
    case ExprKind::kTuple:
    case ExprKind::kList: {
      if (!std::holds_alternative<ListObj*>(value) && !std::holds_alternative<RangeValue>(value) &&
          !std::holds_alternative<std::string>(value)) {
        return PyError("TypeError", target.line,
                       Cat("cannot unpack non-iterable ", TypeName(value), " object"));
      }
      LTLCG_ASSIGN_OR_RETURN(std::vector<Value> items, Materialize(value, target.line));
      const std::size_t want = target.items.size();
      if (items.size() > want) {
        return PyError("ValueError", target.line,
                       Cat("too many values to unpack (expected ", want, ")"));
      }
      if (items.size() < want) {
        return PyError(
            "ValueError", target.line,
            Cat("not enough values to unpack (expected ", want, ", got ", items.size(), ")"));
      }
      for (std::size_t i = 0; i < want; ++i) {
        LTLCG_RETURN_IF_ERROR(Assign(*target.items[i], std::move(items[i]), env));
      }
      return absl::OkStatus();
    }
    case ExprKind::kSubscript: {
      LTLCG_ASSIGN_OR_RETURN(Value container, Eval(*target.a, env));
      LTLCG_ASSIGN_OR_RETURN(Value index, Eval(*target.b, env));
      auto* list = std::get_if<ListObj*>(&container);
      if (list == nullptr || (*list)->is_tuple) {
        return PyError("TypeError", target.line,
                       Cat("'", TypeName(container), "' object does not support item assignment"));
      }
      std::int64_t i;
      if (!AsNumber(index, &i)) {
        return PyError("TypeError", target.line,
                       Cat("list indices must be integers, not ", TypeName(index)));
      }
      const auto n = static_cast<std::int64_t>((*list)->items.size());
      if (i < 0) i += n;
      if (i < 0 || i >= n) {
        return PyError("IndexError", target.line, "list assignment index out of range");
      }
      (*list)->items[static_cast<std::size_t>(i)] = std::move(value);
      return absl::OkStatus();
    }
    default:
      return PyError("SyntaxError", target.line, "cannot assign to expression");
  }
}

absl::Status Interpreter::AugAssign(const Stmt& s, Env& env) {
  const Expr& t = *s.target;
  LTLCG_ASSIGN_OR_RETURN(Value rhs, Eval(*s.value, env));
  if (t.kind == ExprKind::kName) {
    LTLCG_ASSIGN_OR_RETURN(Value current, Lookup(t.text, env, t.line));
    // `lst += iterable` extends the list in place, as in Python.
    if (auto* l = std::get_if<ListObj*>(&current);
        l && !(*l)->is_tuple && s.binary_op == BinaryOp::kAdd) {
      LTLCG_ASSIGN_OR_RETURN(std::vector<Value> more, Materialize(rhs, t.line));
      LTLCG_RETURN_IF_ERROR(CheckListSize((*l)->items.size() + more.size(), t.line));
      for (auto& v : more) (*l)->items.push_back(std::move(v));
      env.vars[t.text] = current;
      return absl::OkStatus();
    }
    LTLCG_ASSIGN_OR_RETURN(Value result, ApplyBinary(*this, s.binary_op, current, rhs, s.line));
    env.vars[t.text] = std::move(result);
    return absl::OkStatus();
  }
  LTLCG_ASSIGN_OR_RETURN(Value container, Eval(*t.a, env));
  LTLCG_ASSIGN_OR_RETURN(Value index, Eval(*t.b, env));
  LTLCG_ASSIGN_OR_RETURN(Value current, GetItem(*this, container, index, t.line));
  LTLCG_ASSIGN_OR_RETURN(Value result, ApplyBinary(*this, s.binary_op, current, rhs, s.line));
  auto* list = std::get_if<ListObj*>(&container);
  if (list == nullptr || (*list)->is_tuple) {
    return PyError("TypeError", t.line,
                   Cat("'", TypeName(container), "' object does not support item assignment"));
  }
  std::int64_t i = 0;
  AsNumber(index, &i);
  if (i < 0) i += static_cast<std::int64_t>((*list)->items.size());
  (*list)->items[static_cast<std::size_t>(i)] = std::move(result);
  return absl::OkStatus();
}

// ---- expressions ----

absl::StatusOr<Value> Interpreter::Eval(const Expr& e, Env& env) {
  LTLCG_RETURN_IF_ERROR(Charge(e.line, 1));
  if (++eval_depth_ > limits_.max_eval_depth) {
    --eval_depth_;
    return LimitError("RecursionError", e.line, "maximum recursion depth exceeded");
  }
  absl::Cleanup leave = [this] { --eval_depth_; };
  return EvalInner(e, env);
}

absl::StatusOr<Value> Interpreter::EvalInner(const Expr& e, Env& env) {
  switch (e.kind) {
    case ExprKind::kName:
      return Lookup(e.text, env, e.line);
    case ExprKind::kInt:
      return e.int_value;
    case ExprKind::kStr:
      return e.text;
    case ExprKind::kBool:
      return e.int_value != 0;
    case ExprKind::kNone:
      return NoneValue{};
    case ExprKind::kFString: {
      std::string out;
      for (const auto& part : e.parts) {
        if (!part.expr) {
          out += part.literal;
        } else {
          LTLCG_ASSIGN_OR_RETURN(Value v, Eval(*part.expr, env));
          out += part.conversion == 'r' ? Repr(v, limits_.max_string_length)
                                        : Str(v, limits_.max_string_length);
        }
        LTLCG_RETURN_IF_ERROR(CheckStringSize(out.size(), e.line));
      }
      LTLCG_RETURN_IF_ERROR(Charge(e.line, static_cast<std::int64_t>(out.size() / 16)));
      return out;
    }
    case ExprKind::kList:
    case ExprKind::kTuple: {
      std::vector<Value> items;
      items.reserve(e.items.size());
      for (const auto& item : e.items) {
        LTLCG_ASSIGN_OR_RETURN(Value v, Eval(*item, env));
        items.push_back(std::move(v));
      }
      ListObj* l = NewList(e.kind == ExprKind::kTuple);
      l->items = std::move(items);
      return l;
    }
    case ExprKind::kListComp:
      return EvalListComp(e, env);
    case ExprKind::kUnary: {
      LTLCG_ASSIGN_OR_RETURN(Value v, Eval(*e.a, env));
      if (e.unary_op == UnaryOp::kNot) return !Truthy(v);
      std::int64_t x;
      if (!AsNumber(v, &x)) {
        static constexpr std::string_view kText[] = {"-", "+", "not", "~"};
        std::string_view hint =
            std::holds_alternative<Formula>(v) ? "negate a formula with ltl_not(f)" : "";
        return PyError("TypeError", e.line,
                       Cat("bad operand type for unary ", kText[static_cast<int>(e.unary_op)],
                           ": '", TypeName(v), "'"),
                       hint);
      }
      if (e.unary_op == UnaryOp::kPos) return x;
      if (e.unary_op == UnaryOp::kInvert) return ~x;
      if (x == std::numeric_limits<std::int64_t>::min()) return Overflow(e.line);
      return -x;
    }
    case ExprKind::kBinary: {
      LTLCG_ASSIGN_OR_RETURN(Value a, Eval(*e.a, env));
      LTLCG_ASSIGN_OR_RETURN(Value b, Eval(*e.b, env));
      return ApplyBinary(*this, e.binary_op, a, b, e.line);
    }
    case ExprKind::kBoolOp: {
      Value v;
      for (const auto& item : e.items) {
        LTLCG_ASSIGN_OR_RETURN(v, Eval(*item, env));
        if (Truthy(v) != e.bool_and) return v;
      }
      return v;
    }
    case ExprKind::kCompare:
      return EvalCompare(e, env);
    case ExprKind::kIfExp: {
      LTLCG_ASSIGN_OR_RETURN(Value test, Eval(*e.b, env));
      return Eval(Truthy(test) ? *e.a : *e.c, env);
    }
    case ExprKind::kCall:
      return EvalCall(e, env);
    case ExprKind::kSubscript: {
      LTLCG_ASSIGN_OR_RETURN(Value c, Eval(*e.a, env));
      LTLCG_ASSIGN_OR_RETURN(Value i, Eval(*e.b, env));
      return GetItem(*this, c, i, e.line);
    }
    case ExprKind::kSlice: {
      LTLCG_ASSIGN_OR_RETURN(Value c, Eval(*e.a, env));
      Value bounds[3];
      const Expr* exprs[3] = {e.b.get(), e.c.get(), e.d.get()};
      for (int k = 0; k < 3; ++k) {
        if (exprs[k]) {
          LTLCG_ASSIGN_OR_RETURN(bounds[k], Eval(*exprs[k], env));
        }
      }
      return GetSlice(*this, c, &bounds[0], &bounds[1], &bounds[2], e.line);
    }
    case ExprKind::kAttribute:
      return EvalAttribute(e, env);
    case ExprKind::kStarred:
      return PyError("SyntaxError", e.line, "starred expressions are only allowed in calls");
  }
  return absl::InternalError("unknown expression");
}

absl::StatusOr<Value> Interpreter::EvalCompare(const Expr& e, Env& env) {
  LTLCG_ASSIGN_OR_RETURN(Value left, Eval(*e.items[0], env));
  for (std::size_t i = 0; i < e.compare_ops.size(); ++i) {
    LTLCG_ASSIGN_OR_RETURN(Value right, Eval(*e.items[i + 1], env));
    LTLCG_ASSIGN_OR_RETURN(Value r, ApplyCompare(*this, e.compare_ops[i], left, right, e.line));
    if (!std::get<bool>(r)) return false;
    left = std::move(right);
  }
  return true;
}

absl::StatusOr<Value> Interpreter::EvalListComp(const Expr& e, Env& env) {
  Env scope;  // comprehension variables do not leak, as in Python 3
  scope.parent = &env;
  ListObj* out = NewList(false);
  LTLCG_RETURN_IF_ERROR(CompLoop(e, 0, scope, out));
  return out;
}

absl::Status Interpreter::CompLoop(const Expr& e, std::size_t gen, Env& scope, ListObj* out) {
  if (gen == e.generators.size()) {
    LTLCG_ASSIGN_OR_RETURN(Value v, Eval(*e.a, scope));
    LTLCG_RETURN_IF_ERROR(CheckListSize(out->items.size() + 1, e.line));
    out->items.push_back(std::move(v));
    return absl::OkStatus();
  }
  const Comprehension& g = e.generators[gen];
  LTLCG_ASSIGN_OR_RETURN(Value iterable, Eval(*g.iter, scope));
  auto one = [&](Value item) -> absl::Status {
    LTLCG_RETURN_IF_ERROR(Assign(*g.target, std::move(item), scope));
    for (const auto& cond : g.conditions) {
      LTLCG_ASSIGN_OR_RETURN(Value c, Eval(*cond, scope));
      if (!Truthy(c)) return absl::OkStatus();
    }
    return CompLoop(e, gen + 1, scope, out);
  };
  if (const auto* r = std::get_if<RangeValue>(&iterable)) {
    const RangeValue range = *r;
    for (std::int64_t i = 0, n = range.size(); i < n; ++i) {
      LTLCG_RETURN_IF_ERROR(Charge(e.line, 1));
      LTLCG_RETURN_IF_ERROR(one(range.at(i)));
    }
    return absl::OkStatus();
  }
  LTLCG_ASSIGN_OR_RETURN(std::vector<Value> items, Materialize(iterable, g.iter->line));
  for (Value& item : items) LTLCG_RETURN_IF_ERROR(one(std::move(item)));
  return absl::OkStatus();
}

absl::StatusOr<Value> Interpreter::EvalAttribute(const Expr& e, Env& env) {
  LTLCG_ASSIGN_OR_RETURN(Value receiver, Eval(*e.a, env));
  if (std::optional<MethodId> m = FindMethod(receiver, e.text)) {
    BoundMethod bound;
    bound.id = *m;
    if (auto* l = std::get_if<ListObj*>(&receiver)) {
      bound.list = *l;
    } else {
      bound.str = std::get<std::string>(std::move(receiver));
    }
    return bound;
  }
  std::string hint;
  if (std::holds_alternative<Formula>(receiver)) {
    hint = "formulas have no attributes; combine them with the ltl_* functions";
  } else if (const auto* l = std::get_if<ListObj*>(&receiver); l && !(*l)->is_tuple) {
    hint = "lists support append, extend, pop, insert, index and count";
  } else if (std::holds_alternative<std::string>(receiver)) {
    hint =
        "strings support format, lower, upper, strip, replace, join, split, startswith and "
        "endswith";
  }
  return PyError("AttributeError", e.line,
                 Cat("'", TypeName(receiver), "' object has no attribute '", e.text, "'"), hint);
}

absl::StatusOr<Value> Interpreter::EvalCall(const Expr& e, Env& env) {
  LTLCG_ASSIGN_OR_RETURN(Value callee, Eval(*e.a, env));
  CallArgs args;
  for (const auto& item : e.items) {
    if (item->kind == ExprKind::kStarred) {
      LTLCG_ASSIGN_OR_RETURN(Value seq, Eval(*item->a, env));
      if (!std::holds_alternative<ListObj*>(seq) && !std::holds_alternative<RangeValue>(seq) &&
          !std::holds_alternative<std::string>(seq)) {
        return PyError("TypeError", item->line,
                       Cat("argument after * must be an iterable, not ", TypeName(seq)));
      }
      LTLCG_ASSIGN_OR_RETURN(std::vector<Value> more, Materialize(seq, item->line));
      for (auto& v : more) args.positional.push_back(std::move(v));
    } else {
      LTLCG_ASSIGN_OR_RETURN(Value v, Eval(*item, env));
      args.positional.push_back(std::move(v));
    }
  }
  for (const auto& k : e.keywords) {
    LTLCG_ASSIGN_OR_RETURN(Value v, Eval(*k.value, env));
    args.keywords.emplace_back(k.name, std::move(v));
  }
  return Call(callee, std::move(args), e.line);
}

absl::StatusOr<Value> Interpreter::Call(const Value& callee, CallArgs args, int line) {
  if (auto* fn = std::get_if<FunctionObj*>(&callee)) return CallUser(*fn, std::move(args), line);
  if (const auto* b = std::get_if<BuiltinRef>(&callee)) {
    return CallBuiltin(*this, b->id, std::move(args), line);
  }
  if (const auto* m = std::get_if<BoundMethod>(&callee)) {
    return CallMethod(*this, *m, std::move(args), line);
  }
  std::string hint;
  if (std::holds_alternative<Formula>(callee)) {
    hint = "a variable holding a formula was called like a function";
  }
  return PyError("TypeError", line, Cat("'", TypeName(callee), "' object is not callable"), hint);
}

absl::StatusOr<Value> Interpreter::CallUser(FunctionObj* fn, CallArgs args, int line) {
  const Stmt& def = *fn->def;
  const std::string& name = def.name;
  const std::size_t n = def.params.size();
  if (args.positional.size() > n) {
    return PyError(
        "TypeError", line,
        Cat(name, "() takes ", n, n == 1 ? " argument" : " arguments", " but ",
            args.positional.size(), args.positional.size() == 1 ? " was" : " were", " given"));
  }
  std::vector<std::optional<Value>> bound(n);
  for (std::size_t i = 0; i < args.positional.size(); ++i) {
    bound[i] = std::move(args.positional[i]);
  }
  for (auto& [key, value] : args.keywords) {
    std::size_t i = 0;
    while (i < n && def.params[i].name != key) ++i;
    if (i == n) {
      return PyError("TypeError", line,
                     Cat(name, "() got an unexpected keyword argument '", key, "'"));
    }
    if (bound[i]) {
      return PyError("TypeError", line,
                     Cat(name, "() got multiple values for argument '", key, "'"));
    }
    bound[i] = std::move(value);
  }
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < n; ++i) {
    if (bound[i]) continue;
    if (def.params[i].default_value) {
      bound[i] = fn->defaults[i];
    } else {
      missing.push_back(Cat("'", def.params[i].name, "'"));
    }
  }
  if (!missing.empty()) {
    return PyError("TypeError", line,
                   Cat(name, "() missing ", missing.size(), " required argument",
                       missing.size() == 1 ? "" : "s", ": ", absl::StrJoin(missing, ", ")));
  }
  if (call_depth_ >= limits_.max_call_depth) {
    return LimitError("RecursionError", line,
                      Cat("maximum recursion depth exceeded in ", name, "()"));
  }
  auto frame = std::make_unique<Env>();
  frame->parent = fn->closure;
  for (std::size_t i = 0; i < n; ++i) frame->vars[def.params[i].name] = std::move(*bound[i]);
  ++call_depth_;
  absl::StatusOr<Flow> flow = ExecBlock(def.body, *frame);
  --call_depth_;
  if (frame->captured) retained_.push_back(std::move(frame));
  if (!flow.ok()) return flow.status();
  if (*flow == Flow::kReturn) {
    Value v = std::move(return_value_);
    return_value_ = NoneValue{};
    return v;
  }
  if (*flow != Flow::kNormal) {
    return PyError(
        "SyntaxError", def.line,
        Cat("'", *flow == Flow::kBreak ? "break" : "continue", "' outside loop in ", name, "()"));
  }
  return NoneValue{};
}

absl::StatusOr<Value> Interpreter::Lookup(const std::string& name, Env& env, int line) {
  for (Env* e = &env; e != nullptr; e = e->parent) {
    auto it = e->vars.find(name);
    if (it != e->vars.end()) return it->second;
  }
  if (std::optional<int> b = FindBuiltin(name)) return BuiltinRef{*b};
  return NameError(name, env, line);
}

absl::Status Interpreter::NameError(const std::string& name, Env& env, int line) {
  std::vector<std::string> visible = BuiltinNames();
  for (Env* e = &env; e != nullptr; e = e->parent) {
    for (const auto& [n, v] : e->vars) visible.push_back(n);
  }
  std::sort(visible.begin(), visible.end());  // deterministic hints
  return PyError("NameError", line, Cat("name '", name, "' is not defined"),
                 MissingNameHint(name, visible));
}

}  // namespace ltlcg::codegen
