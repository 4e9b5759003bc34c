#include "core/codegen/builtins.h"

#include <algorithm>
#include <array>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "core/codegen/errors.h"
#include "core/util/status_macros.h"

namespace ltlcg::codegen {
namespace {

using ltl::Formula;

enum Id : int {
  kAp,
  kAnd,
  kOr,
  kNot,
  kNext,
  kUntil,
  kEventually,
  kAlways,
  kImply,
  kEquiv,  // ltl_operators
  kLen,
  kRange,
  kReversed,
  kZip,
  kEnumerate,
  kList,
  kTuple,
  kStr,
  kInt,
  kBool,
  kPrint,
  kNumBuiltins,
};
constexpr int kVariadic = -1;

struct Spec {
  std::string_view name;
  int min_args;
  int max_args;                            // kVariadic: no maximum
  std::array<std::string_view, 3> params;  // keyword names of the first parameters
};

constexpr std::array<Spec, kNumBuiltins> kSpecs = {{
    {"ap", 1, 2, {"action", "obj"}},
    {"ltl_and", 1, kVariadic, {"a", "b"}},
    {"ltl_or", 1, kVariadic, {"a", "b"}},
    {"ltl_not", 1, 1, {"a"}},
    {"ltl_next", 1, 1, {"a"}},
    {"ltl_until", 2, 2, {"a", "b"}},
    {"ltl_eventually", 1, 1, {"a"}},
    {"ltl_always", 1, 1, {"a"}},
    {"ltl_imply", 2, 2, {"a", "b"}},
    {"ltl_equiv", 2, 2, {"a", "b"}},
    {"len", 1, 1, {"obj"}},
    {"range", 1, 3, {}},
    {"reversed", 1, 1, {"sequence"}},
    {"zip", 0, kVariadic, {}},
    {"enumerate", 1, 2, {"iterable", "start"}},
    {"list", 0, 1, {"iterable"}},
    {"tuple", 0, 1, {"iterable"}},
    {"str", 0, 1, {"object"}},
    {"int", 0, 1, {"x"}},
    {"bool", 0, 1, {"x"}},
    {"print", 0, kVariadic, {}},
}};
constexpr int kLtlCount = kLen;

std::string Plural(std::int64_t n, std::string_view word) {
  return Cat(n, " ", word, n == 1 ? "" : "s");
}

std::string Given(std::size_t n) { return Cat(n, n == 1 ? " was" : " were", " given"); }

absl::Status ArityError(const Spec& s, std::size_t given, int line) {
  std::string takes;
  if (s.name == "ltl_and" || s.name == "ltl_or") {
    takes = "at least 2 arguments (or one list of formulas)";
  } else if (s.max_args == s.min_args) {
    takes = Plural(s.min_args, "argument");
  } else if (s.max_args == s.min_args + 1) {
    takes = Cat(s.min_args, " or ", s.max_args, " arguments");
  } else if (s.max_args == kVariadic) {
    takes = Cat("at least ", Plural(s.min_args, "argument"));
  } else {
    takes = Cat("from ", s.min_args, " to ", s.max_args, " arguments");
  }
  return PyError("TypeError", line, Cat(s.name, "() takes ", takes, " but ", Given(given)));
}

// Positional arguments after folding in keywords by parameter name.
absl::StatusOr<std::vector<Value>> Bind(const Spec& s, CallArgs args, int line) {
  if (s.name == "print") return std::move(args.positional);  // sep=, end= are ignored
  std::vector<Value> out = std::move(args.positional);
  std::vector<bool> set(out.size(), true);
  for (auto& [name, value] : args.keywords) {
    auto it = std::find(s.params.begin(), s.params.end(), name);
    if (name.empty() || it == s.params.end()) {
      return PyError("TypeError", line,
                     Cat(s.name, "() got an unexpected keyword argument '", name, "'"));
    }
    std::size_t index = static_cast<std::size_t>(it - s.params.begin());
    // ap(obj=...) names the one-argument form's only parameter.
    if (s.name == "ap" && name == "obj" && out.empty() && args.keywords.size() == 1) index = 0;
    if (index < out.size() && set[index]) {
      return PyError("TypeError", line,
                     Cat(s.name, "() got multiple values for argument '", name, "'"));
    }
    if (index >= out.size()) {
      out.resize(index + 1);
      set.resize(index + 1, false);
    }
    out[index] = std::move(value);
    set[index] = true;
  }
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (!set[i]) {
      return PyError("TypeError", line,
                     Cat(s.name, "() missing required argument '", s.params[i], "'"));
    }
  }
  const int n = static_cast<int>(out.size());
  if (n < s.min_args || (s.max_args != kVariadic && n > s.max_args)) {
    return ArityError(s, out.size(), line);
  }
  return out;
}

bool LooksLikeName(std::string_view s) {
  if (s.empty() || s.size() > 200) return false;
  for (unsigned char c : s) {
    if (!(absl::ascii_isalnum(c) || c == '_' || c == '.' || c == '-' || c >= 0x80)) return false;
  }
  return true;
}

// A formula argument: a formula, or a bool as the constant. See builtins.h for str.
absl::StatusOr<Formula> AsFormula(const Value& v, std::string_view fn, std::size_t position,
                                  int line) {
  if (const auto* f = std::get_if<Formula>(&v)) return *f;
  if (const auto* b = std::get_if<bool>(&v)) return Formula::Constant(*b);
  std::string what =
      Cat(fn, "() argument ", position, " must be an LTL formula, not ", TypeName(v));
  if (const auto* s = std::get_if<std::string>(&v)) {
    Append(&what, " ", QuoteForMessage(*s));
    if (LooksLikeName(*s)) {
      return PyError("TypeError", line, what,
                     Cat("use ap(", QuoteForMessage(*s), ") to make a proposition"));
    }
    return PyError("TypeError", line, what,
                   "build formulas with ap() and the ltl_* functions instead of writing LTL text");
  }
  if (std::holds_alternative<ListObj*>(v)) {
    return PyError("TypeError", line, what,
                   "combine the elements with ltl_and(...) or ltl_or(...) first");
  }
  if (std::holds_alternative<NoneValue>(v)) {
    return PyError("TypeError", line, what, "did a helper function forget to return its formula?");
  }
  if (std::holds_alternative<FunctionObj*>(v) || std::holds_alternative<BuiltinRef>(v)) {
    return PyError("TypeError", line, what, "did you forget to call it with ()?");
  }
  return PyError("TypeError", line, what);
}

absl::StatusOr<std::string> AsStr(const Value& v, std::string_view fn, std::string_view param,
                                  int line) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return PyError("TypeError", line,
                 Cat(fn, "() argument '", param, "' must be str, not ", TypeName(v)));
}

absl::StatusOr<std::int64_t> AsInt(const Value& v, std::string_view what, int line) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return *i;
  if (const auto* b = std::get_if<bool>(&v)) return *b ? 1 : 0;
  return PyError("TypeError", line, Cat(what, " must be an integer, not ", TypeName(v)));
}

absl::StatusOr<Value> MakeAp(Interpreter& in, const std::vector<Value>& args, int line) {
  const Value& obj = args.back();
  if (args.size() == 2) LTLCG_RETURN_IF_ERROR(AsStr(args[0], "ap", "action", line).status());
  if (const auto* f = std::get_if<Formula>(&obj); f && f->is_ap()) return *f;
  LTLCG_ASSIGN_OR_RETURN(std::string name, AsStr(obj, "ap", "obj", line));
  if (!LooksLikeName(name)) {
    return PyError(
        "ValueError", line,
        Cat("ap() expects one object name such as 'object_1', got ", QuoteForMessage(name)),
        "make one proposition per object and combine them with the ltl_* functions");
  }
  LTLCG_RETURN_IF_ERROR(in.Charge(line, 1));
  return Formula::Ap(name);
}

absl::StatusOr<Value> MakeFormula(Interpreter& in, int id, std::vector<Value> args, int line) {
  const Spec& s = kSpecs[id];
  std::vector<Formula> f;
  if ((id == kAnd || id == kOr) && args.size() == 1) {
    auto* list = std::get_if<ListObj*>(&args[0]);
    if (list == nullptr) return ArityError(s, 1, line);
    if ((*list)->items.empty()) {
      return PyError("ValueError", line, Cat(s.name, "() got an empty list"));
    }
    args = (*list)->items;
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    LTLCG_ASSIGN_OR_RETURN(Formula one, AsFormula(args[i], s.name, i + 1, line));
    f.push_back(std::move(one));
  }
  LTLCG_RETURN_IF_ERROR(in.Charge(line, static_cast<std::int64_t>(f.size())));
  Formula result;
  switch (id) {
    case kAnd:
      result = f.size() == 1 ? f[0] : Formula::And(std::move(f));
      break;
    case kOr:
      result = f.size() == 1 ? f[0] : Formula::Or(std::move(f));
      break;
    case kNot:
      result = Formula::Not(f[0]);
      break;
    case kNext:
      result = Formula::Next(f[0]);
      break;
    case kEventually:
      result = Formula::Finally(f[0]);
      break;
    case kAlways:
      result = Formula::Globally(f[0]);
      break;
    case kUntil:
      result = Formula::Until(f[0], f[1]);
      break;
    case kImply:
      result = Formula::Implies(f[0], f[1]);
      break;
    default:
      result = Formula::Equiv(f[0], f[1]);
      break;
  }
  LTLCG_RETURN_IF_ERROR(in.CheckFormula(result, line));
  return result;
}

Value NewSequence(Interpreter& in, std::vector<Value> items, bool tuple) {
  ListObj* l = in.NewList(tuple);
  l->items = std::move(items);
  return l;
}

absl::StatusOr<Value> PythonBuiltin(Interpreter& in, int id, std::vector<Value> args, int line) {
  switch (id) {
    case kLen: {
      const Value& v = args[0];
      if (const auto* s = std::get_if<std::string>(&v)) {
        return static_cast<std::int64_t>(s->size());
      }
      if (const auto* l = std::get_if<ListObj*>(&v)) {
        return static_cast<std::int64_t>((*l)->items.size());
      }
      if (const auto* r = std::get_if<RangeValue>(&v)) return r->size();
      return PyError("TypeError", line, Cat("object of type '", TypeName(v), "' has no len()"));
    }
    case kRange: {
      std::array<std::int64_t, 3> n = {0, 0, 1};
      for (std::size_t i = 0; i < args.size(); ++i) {
        LTLCG_ASSIGN_OR_RETURN(n[i], AsInt(args[i], "range() argument", line));
      }
      RangeValue r;
      if (args.size() == 1) {
        r.stop = n[0];
      } else {
        r.start = n[0];
        r.stop = n[1];
        r.step = n[2];
      }
      if (r.step == 0) return PyError("ValueError", line, "range() arg 3 must not be zero");
      // Keep start + size * step inside int64 (sizes beyond the list limit are useless).
      constexpr std::int64_t kBound = std::int64_t{1} << 40;
      if (std::abs(r.start) > kBound || std::abs(r.stop) > kBound || std::abs(r.step) > kBound) {
        return PyError("OverflowError", line, "range() arguments are too large");
      }
      return r;
    }
    case kReversed: {
      if (const auto* r = std::get_if<RangeValue>(&args[0])) {
        RangeValue out;
        std::int64_t n = r->size();
        out.start = n == 0 ? 0 : r->at(n - 1);
        out.step = -r->step;
        out.stop = n == 0 ? 0 : r->start - r->step;
        return out;
      }
      if (!std::holds_alternative<ListObj*>(args[0]) &&
          !std::holds_alternative<std::string>(args[0])) {
        return PyError("TypeError", line,
                       Cat("'", TypeName(args[0]), "' object is not reversible"));
      }
      LTLCG_ASSIGN_OR_RETURN(std::vector<Value> items, in.Materialize(args[0], line));
      std::reverse(items.begin(), items.end());
      return NewSequence(in, std::move(items), false);
    }
    case kZip: {
      std::vector<std::vector<Value>> columns;
      std::size_t n = args.empty() ? 0 : SIZE_MAX;
      for (const Value& a : args) {
        LTLCG_ASSIGN_OR_RETURN(std::vector<Value> c, in.Materialize(a, line));
        n = std::min(n, c.size());
        columns.push_back(std::move(c));
      }
      std::vector<Value> rows;
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<Value> row;
        for (auto& c : columns) row.push_back(std::move(c[i]));
        rows.push_back(NewSequence(in, std::move(row), true));
      }
      LTLCG_RETURN_IF_ERROR(in.Charge(line, static_cast<std::int64_t>(n)));
      return NewSequence(in, std::move(rows), false);
    }
    case kEnumerate: {
      std::int64_t start = 0;
      if (args.size() == 2) {
        LTLCG_ASSIGN_OR_RETURN(start, AsInt(args[1], "enumerate() start", line));
      }
      LTLCG_ASSIGN_OR_RETURN(std::vector<Value> items, in.Materialize(args[0], line));
      std::vector<Value> rows;
      for (std::size_t i = 0; i < items.size(); ++i) {
        rows.push_back(NewSequence(
            in, {Value(start + static_cast<std::int64_t>(i)), std::move(items[i])}, true));
      }
      LTLCG_RETURN_IF_ERROR(in.Charge(line, static_cast<std::int64_t>(rows.size())));
      return NewSequence(in, std::move(rows), false);
    }
    case kList:
    case kTuple: {
      std::vector<Value> items;
      if (!args.empty()) {
        LTLCG_ASSIGN_OR_RETURN(items, in.Materialize(args[0], line));
      }
      return NewSequence(in, std::move(items), id == kTuple);
    }
    case kStr: {
      if (args.empty()) return std::string();
      std::string s = Str(args[0], in.limits().max_string_length);
      LTLCG_RETURN_IF_ERROR(in.CheckStringSize(s.size(), line));
      LTLCG_RETURN_IF_ERROR(in.Charge(line, static_cast<std::int64_t>(s.size() / 16)));
      return s;
    }
    case kInt: {
      if (args.empty()) return std::int64_t{0};
      if (const auto* s = std::get_if<std::string>(&args[0])) {
        std::int64_t v;
        if (!absl::SimpleAtoi(absl::StripAsciiWhitespace(*s), &v)) {
          return PyError("ValueError", line,
                         Cat("invalid literal for int() with base 10: ", QuoteForMessage(*s)));
        }
        return v;
      }
      return AsInt(args[0], "int() argument", line);
    }
    case kBool:
      return args.empty() ? false : Truthy(args[0]);
    default:
      return NoneValue{};  // print: output is discarded
  }
}

// ---- methods ----

struct MethodSpec {
  std::string_view name;
  MethodId id;
  bool on_list, on_tuple, on_str;
};

constexpr std::array<MethodSpec, 15> kMethods = {{
    {"append", MethodId::kAppend, true, false, false},
    {"extend", MethodId::kExtend, true, false, false},
    {"pop", MethodId::kPop, true, false, false},
    {"insert", MethodId::kInsert, true, false, false},
    {"index", MethodId::kIndex, true, true, false},
    {"count", MethodId::kCount, true, true, false},
    {"format", MethodId::kFormat, false, false, true},
    {"lower", MethodId::kLower, false, false, true},
    {"upper", MethodId::kUpper, false, false, true},
    {"strip", MethodId::kStrip, false, false, true},
    {"replace", MethodId::kReplace, false, false, true},
    {"join", MethodId::kJoin, false, false, true},
    {"split", MethodId::kSplit, false, false, true},
    {"startswith", MethodId::kStartswith, false, false, true},
    {"endswith", MethodId::kEndswith, false, false, true},
}};

std::string_view MethodName(MethodId id) {
  for (const auto& m : kMethods) {
    if (m.id == id) return m.name;
  }
  return "?";
}

absl::Status MethodArity(MethodId id, std::size_t given, std::size_t min, std::size_t max,
                         int line) {
  if (given >= min && given <= max) return absl::OkStatus();
  std::string takes = min == max ? Plural(static_cast<std::int64_t>(min), "argument")
                                 : Cat(min, " to ", max, " arguments");
  return PyError("TypeError", line, Cat(MethodName(id), "() takes ", takes, " but ", Given(given)));
}

absl::StatusOr<std::string> FormatString(Interpreter& in, const std::string& templ,
                                         const CallArgs& args, int line) {
  std::string out;
  std::size_t next_auto = 0;
  for (std::size_t i = 0; i < templ.size(); ++i) {
    char c = templ[i];
    if (c == '}' && i + 1 < templ.size() && templ[i + 1] == '}') {
      out += '}';
      ++i;
    } else if (c == '{' && i + 1 < templ.size() && templ[i + 1] == '{') {
      out += '{';
      ++i;
    } else if (c == '{') {
      std::size_t end = templ.find('}', i);
      if (end == std::string::npos) {
        return PyError("ValueError", line, "single '{' encountered in format string");
      }
      std::string field = templ.substr(i + 1, end - i - 1);
      if (field.find_first_of(":!.[") != std::string::npos) {
        return PyError("ValueError", line,
                       "format specifications in str.format() are not supported");
      }
      const Value* v = nullptr;
      std::size_t index;
      if (field.empty()) {
        index = next_auto++;
        if (index < args.positional.size()) v = &args.positional[index];
      } else if (absl::SimpleAtoi(field, &index)) {
        if (index < args.positional.size()) v = &args.positional[index];
      } else {
        for (const auto& [name, value] : args.keywords) {
          if (name == field) v = &value;
        }
        if (v == nullptr) return PyError("KeyError", line, QuoteForMessage(field));
      }
      if (v == nullptr) {
        return PyError("IndexError", line,
                       "Replacement index out of range for positional args tuple");
      }
      out += Str(*v, in.limits().max_string_length);
      LTLCG_RETURN_IF_ERROR(in.CheckStringSize(out.size(), line));
      i = end;
    } else if (c == '}') {
      return PyError("ValueError", line, "single '}' encountered in format string");
    } else {
      out += c;
    }
  }
  return out;
}

absl::StatusOr<Value> ListMethod(Interpreter& in, MethodId id, ListObj* list, CallArgs& args,
                                 int line) {
  auto& a = args.positional;
  auto& items = list->items;
  switch (id) {
    case MethodId::kAppend:
      LTLCG_RETURN_IF_ERROR(MethodArity(id, a.size(), 1, 1, line));
      LTLCG_RETURN_IF_ERROR(in.CheckListSize(items.size() + 1, line));
      items.push_back(std::move(a[0]));
      return NoneValue{};
    case MethodId::kExtend: {
      LTLCG_RETURN_IF_ERROR(MethodArity(id, a.size(), 1, 1, line));
      LTLCG_ASSIGN_OR_RETURN(std::vector<Value> more, in.Materialize(a[0], line));
      LTLCG_RETURN_IF_ERROR(in.CheckListSize(items.size() + more.size(), line));
      for (auto& v : more) items.push_back(std::move(v));
      return NoneValue{};
    }
    case MethodId::kPop: {
      LTLCG_RETURN_IF_ERROR(MethodArity(id, a.size(), 0, 1, line));
      if (items.empty()) return PyError("IndexError", line, "pop from empty list");
      std::int64_t i = -1;
      if (!a.empty()) {
        LTLCG_ASSIGN_OR_RETURN(i, AsInt(a[0], "pop() index", line));
      }
      const auto n = static_cast<std::int64_t>(items.size());
      if (i < 0) i += n;
      if (i < 0 || i >= n) return PyError("IndexError", line, "pop index out of range");
      Value v = std::move(items[static_cast<std::size_t>(i)]);
      items.erase(items.begin() + i);
      LTLCG_RETURN_IF_ERROR(in.Charge(line, n - i));
      return v;
    }
    case MethodId::kInsert: {
      LTLCG_RETURN_IF_ERROR(MethodArity(id, a.size(), 2, 2, line));
      LTLCG_ASSIGN_OR_RETURN(std::int64_t i, AsInt(a[0], "insert() index", line));
      LTLCG_RETURN_IF_ERROR(in.CheckListSize(items.size() + 1, line));
      const auto n = static_cast<std::int64_t>(items.size());
      if (i < 0) i = std::max<std::int64_t>(0, i + n);
      i = std::min(i, n);
      items.insert(items.begin() + i, std::move(a[1]));
      LTLCG_RETURN_IF_ERROR(in.Charge(line, n - i));
      return NoneValue{};
    }
    case MethodId::kIndex:
    case MethodId::kCount: {
      LTLCG_RETURN_IF_ERROR(MethodArity(id, a.size(), 1, 1, line));
      LTLCG_RETURN_IF_ERROR(in.Charge(line, static_cast<std::int64_t>(items.size())));
      std::int64_t count = 0;
      for (std::size_t i = 0; i < items.size(); ++i) {
        LTLCG_ASSIGN_OR_RETURN(bool eq, ValuesEqual(items[i], a[0]));
        if (eq && id == MethodId::kIndex) return static_cast<std::int64_t>(i);
        count += eq;
      }
      if (id == MethodId::kCount) return count;
      return PyError("ValueError", line,
                     Cat(Repr(a[0], 60), " is not in ", list->is_tuple ? "tuple" : "list"));
    }
    default:
      return absl::InternalError("not a list method");
  }
}

absl::StatusOr<Value> StrMethod(Interpreter& in, MethodId id, const std::string& s, CallArgs& args,
                                int line) {
  auto& a = args.positional;
  const std::string_view name = MethodName(id);
  LTLCG_RETURN_IF_ERROR(in.Charge(line, static_cast<std::int64_t>(s.size() / 16)));
  if (id != MethodId::kFormat && !args.keywords.empty()) {
    return PyError("TypeError", line, Cat(name, "() takes no keyword arguments"));
  }
  auto str_arg = [&](std::size_t i) { return AsStr(a[i], name, "argument", line); };
  switch (id) {
    case MethodId::kFormat:
      return FormatString(in, s, args, line);
    case MethodId::kLower:
      LTLCG_RETURN_IF_ERROR(MethodArity(id, a.size(), 0, 0, line));
      return absl::AsciiStrToLower(s);
    case MethodId::kUpper:
      LTLCG_RETURN_IF_ERROR(MethodArity(id, a.size(), 0, 0, line));
      return absl::AsciiStrToUpper(s);
    case MethodId::kStrip: {
      LTLCG_RETURN_IF_ERROR(MethodArity(id, a.size(), 0, 1, line));
      std::string chars = " \t\n\r\f\v";
      if (!a.empty()) {
        LTLCG_ASSIGN_OR_RETURN(chars, str_arg(0));
      }
      std::size_t b = s.find_first_not_of(chars);
      if (b == std::string::npos) return std::string();
      return s.substr(b, s.find_last_not_of(chars) - b + 1);
    }
    case MethodId::kReplace: {
      LTLCG_RETURN_IF_ERROR(MethodArity(id, a.size(), 2, 2, line));
      LTLCG_ASSIGN_OR_RETURN(std::string from, str_arg(0));
      LTLCG_ASSIGN_OR_RETURN(std::string to, str_arg(1));
      if (from.empty()) return s;
      std::string out;
      std::size_t pos = 0;
      for (std::size_t hit; (hit = s.find(from, pos)) != std::string::npos;) {
        out.append(s, pos, hit - pos).append(to);
        pos = hit + from.size();
        LTLCG_RETURN_IF_ERROR(in.CheckStringSize(out.size(), line));
      }
      out.append(s, pos);
      LTLCG_RETURN_IF_ERROR(in.CheckStringSize(out.size(), line));
      return out;
    }
    case MethodId::kJoin: {
      LTLCG_RETURN_IF_ERROR(MethodArity(id, a.size(), 1, 1, line));
      LTLCG_ASSIGN_OR_RETURN(std::vector<Value> items, in.Materialize(a[0], line));
      std::string out;
      for (std::size_t i = 0; i < items.size(); ++i) {
        const auto* part = std::get_if<std::string>(&items[i]);
        if (part == nullptr) {
          return PyError(
              "TypeError", line,
              Cat("sequence item ", i, ": expected str instance, ", TypeName(items[i]), " found"));
        }
        if (i) out += s;
        out += *part;
        LTLCG_RETURN_IF_ERROR(in.CheckStringSize(out.size(), line));
      }
      LTLCG_RETURN_IF_ERROR(in.Charge(line, static_cast<std::int64_t>(out.size() / 16)));
      return out;
    }
    case MethodId::kSplit: {
      LTLCG_RETURN_IF_ERROR(MethodArity(id, a.size(), 0, 1, line));
      std::vector<Value> parts;
      if (a.empty() || std::holds_alternative<NoneValue>(a[0])) {
        for (absl::string_view w :
             absl::StrSplit(s, absl::ByAnyChar(" \t\n\r\f\v"), absl::SkipEmpty())) {
          parts.emplace_back(std::string(w));
        }
      } else {
        LTLCG_ASSIGN_OR_RETURN(std::string sep, str_arg(0));
        if (sep.empty()) return PyError("ValueError", line, "empty separator");
        for (absl::string_view w : absl::StrSplit(s, sep)) parts.emplace_back(std::string(w));
      }
      LTLCG_RETURN_IF_ERROR(in.CheckListSize(parts.size(), line));
      ListObj* l = in.NewList();
      l->items = std::move(parts);
      return l;
    }
    case MethodId::kStartswith:
    case MethodId::kEndswith: {
      LTLCG_RETURN_IF_ERROR(MethodArity(id, a.size(), 1, 1, line));
      std::vector<Value> options;
      if (const auto* t = std::get_if<ListObj*>(&a[0]); t && (*t)->is_tuple) {
        options = (*t)->items;
      } else {
        options.push_back(a[0]);
      }
      for (const Value& o : options) {
        LTLCG_ASSIGN_OR_RETURN(std::string p, AsStr(o, name, "prefix", line));
        if (id == MethodId::kStartswith ? absl::StartsWith(s, p) : absl::EndsWith(s, p)) {
          return true;
        }
      }
      return false;
    }
    default:
      return absl::InternalError("not a str method");
  }
}

}  // namespace

std::optional<int> FindBuiltin(std::string_view name) {
  for (int i = 0; i < kNumBuiltins; ++i) {
    if (kSpecs[i].name == name) return i;
  }
  return std::nullopt;
}

std::string_view BuiltinName(int id) { return kSpecs[id].name; }

const std::vector<std::string>& BuiltinNames() {
  static const auto* names = [] {
    auto* v = new std::vector<std::string>;
    for (const auto& s : kSpecs) v->emplace_back(s.name);
    return v;
  }();
  return *names;
}

const std::vector<std::string>& LtlModuleNames() {
  static const auto* names = [] {
    auto* v = new std::vector<std::string>;
    for (int i = 0; i < kLtlCount; ++i) v->emplace_back(kSpecs[i].name);
    v->emplace_back("prefix");
    return v;
  }();
  return *names;
}

absl::StatusOr<Value> CallBuiltin(Interpreter& in, int id, CallArgs args, int line) {
  LTLCG_ASSIGN_OR_RETURN(std::vector<Value> bound, Bind(kSpecs[id], std::move(args), line));
  if (id == kAp) return MakeAp(in, bound, line);
  if (id < kLtlCount) return MakeFormula(in, id, std::move(bound), line);
  return PythonBuiltin(in, id, std::move(bound), line);
}

std::optional<MethodId> FindMethod(const Value& receiver, std::string_view name) {
  const auto* list = std::get_if<ListObj*>(&receiver);
  const bool is_str = std::holds_alternative<std::string>(receiver);
  for (const auto& m : kMethods) {
    if (m.name != name) continue;
    if ((list && ((*list)->is_tuple ? m.on_tuple : m.on_list)) || (is_str && m.on_str)) {
      return m.id;
    }
  }
  return std::nullopt;
}

absl::StatusOr<Value> CallMethod(Interpreter& in, const BoundMethod& m, CallArgs args, int line) {
  if (m.list != nullptr) {
    if (!args.keywords.empty()) {
      return PyError("TypeError", line, Cat(MethodName(m.id), "() takes no keyword arguments"));
    }
    return ListMethod(in, m.id, m.list, args, line);
  }
  return StrMethod(in, m.id, m.str, args, line);
}

std::string MissingNameHint(std::string_view name, const std::vector<std::string>& visible) {
  std::string lower = absl::AsciiStrToLower(std::string(name));
  if (lower == "ltl_release" || lower == "ltl_r" || lower == "release") {
    return "there is no release operator; write 'a R b' as "
           "ltl_not(ltl_until(ltl_not(a), ltl_not(b)))";
  }
  if (lower == "ltl_weak_until" || lower == "ltl_weakuntil" || lower == "ltl_w" ||
      lower == "ltl_wuntil" || lower == "weak_until") {
    return "there is no weak until; write 'a W b' as ltl_or(ltl_until(a, b), ltl_always(a))";
  }
  static const std::vector<std::pair<std::vector<std::string_view>, std::string_view>> kSynonyms = {
      {{"ltl_finally", "ltl_future", "ltl_f", "ltl_eventual", "eventually", "finally",
        "ltl_sometime", "ltl_diamond"},
       "ltl_eventually"},
      {{"ltl_globally", "ltl_g", "ltl_forever", "ltl_box", "always", "globally", "ltl_henceforth"},
       "ltl_always"},
      {{"ltl_x", "ltl_nxt", "next"}, "ltl_next"},
      {{"ltl_implies", "ltl_implication", "ltl_impl", "implies"}, "ltl_imply"},
      {{"ltl_iff", "ltl_equivalent", "ltl_equivalence", "ltl_eq"}, "ltl_equiv"},
      {{"ltl_u", "until"}, "ltl_until"},
      {{"ltl_neg", "ltl_negate", "ltl_negation"}, "ltl_not"},
      {{"ltl_conj", "ltl_conjunction", "ltl_all"}, "ltl_and"},
      {{"ltl_disj", "ltl_disjunction", "ltl_any"}, "ltl_or"},
      {{"ltl_ap", "atomic_proposition", "prop", "proposition", "atom"}, "ap"}};
  for (const auto& [names, target] : kSynonyms) {
    if (std::find(names.begin(), names.end(), lower) != names.end()) {
      return Cat("did you mean ", target, "?");
    }
  }
  std::string close = ClosestName(name, visible);
  if (!close.empty()) return Cat("did you mean ", close, "?");
  if (absl::StartsWith(lower, "ltl_")) {
    std::vector<std::string> fns(LtlModuleNames().begin(), LtlModuleNames().end() - 1);
    return Cat("the available functions are ", absl::StrJoin(fns, ", "));
  }
  return "";
}

}  // namespace ltlcg::codegen
