#include "core/codegen/value.h"

#include "core/codegen/errors.h"
#include "core/ltl/printer.h"

namespace ltlcg::codegen {

std::int64_t RangeValue::size() const {
  if (step > 0 && start < stop) return (stop - start - 1) / step + 1;
  if (step < 0 && start > stop) return (start - stop - 1) / (-step) + 1;
  return 0;
}

std::string TypeName(const Value& v) {
  switch (v.index()) {
    case 0:
      return "NoneType";
    case 1:
      return "bool";
    case 2:
      return "int";
    case 3:
      return "str";
    case 4:
      return std::get<ListObj*>(v)->is_tuple ? "tuple" : "list";
    case 5:
      return "LTL formula";
    case 6:
      return "function";
    case 7:
      return "builtin_function_or_method";
    case 8:
      return "method";
    default:
      return "range";
  }
}

bool Truthy(const Value& v) {
  switch (v.index()) {
    case 0:
      return false;
    case 1:
      return std::get<bool>(v);
    case 2:
      return std::get<std::int64_t>(v) != 0;
    case 3:
      return !std::get<std::string>(v).empty();
    case 4:
      return !std::get<ListObj*>(v)->items.empty();
    case 9:
      return std::get<RangeValue>(v).size() > 0;
    default:
      return true;
  }
}

namespace {

// bool is an int subtype in Python: True == 1.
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

void AppendRepr(const Value& v, std::string& out, std::size_t max_length, int depth, bool as_str) {
  if (out.size() > max_length) return;
  switch (v.index()) {
    case 0:
      out += "None";
      return;
    case 1:
      out += std::get<bool>(v) ? "True" : "False";
      return;
    case 2:
      Append(&out, std::get<std::int64_t>(v));
      return;
    case 3: {
      const auto& s = std::get<std::string>(v);
      if (as_str) {
        out += s;
      } else {
        out += QuoteForMessage(s, max_length);
      }
      return;
    }
    case 4: {
      const ListObj* list = std::get<ListObj*>(v);
      if (depth > 20) {
        out += list->is_tuple ? "(...)" : "[...]";
        return;
      }
      out += list->is_tuple ? '(' : '[';
      for (std::size_t i = 0; i < list->items.size() && out.size() <= max_length; ++i) {
        if (i) out += ", ";
        AppendRepr(list->items[i], out, max_length, depth + 1, false);
      }
      if (list->is_tuple && list->items.size() == 1) out += ',';
      out += list->is_tuple ? ')' : ']';
      return;
    }
    case 5:
      out += ltl::ToSpot(std::get<ltl::Formula>(v));
      return;
    case 6:
      out += "<function>";
      return;
    case 7:
      out += "<built-in function>";
      return;
    case 8:
      out += "<method>";
      return;
    default: {
      const auto& r = std::get<RangeValue>(v);
      Append(&out, "range(", r.start, ", ", r.stop);
      if (r.step != 1) Append(&out, ", ", r.step);
      out += ')';
    }
  }
}

}  // namespace

absl::StatusOr<bool> ValuesEqual(const Value& a, const Value& b, int max_depth) {
  std::int64_t x, y;
  if (AsNumber(a, &x) && AsNumber(b, &y)) return x == y;
  if (a.index() != b.index()) return false;
  switch (a.index()) {
    case 0:
      return true;
    case 3:
      return std::get<std::string>(a) == std::get<std::string>(b);
    case 4: {
      const ListObj* l = std::get<ListObj*>(a);
      const ListObj* r = std::get<ListObj*>(b);
      if (l == r) return true;
      if (l->is_tuple != r->is_tuple || l->items.size() != r->items.size()) return false;
      if (max_depth <= 0) {
        return LimitError("RecursionError", 0, "maximum recursion depth exceeded in comparison");
      }
      for (std::size_t i = 0; i < l->items.size(); ++i) {
        auto eq = ValuesEqual(l->items[i], r->items[i], max_depth - 1);
        if (!eq.ok() || !*eq) return eq;
      }
      return true;
    }
    case 5:
      return std::get<ltl::Formula>(a) == std::get<ltl::Formula>(b);
    case 6:
      return std::get<FunctionObj*>(a) == std::get<FunctionObj*>(b);
    case 7:
      return std::get<BuiltinRef>(a).id == std::get<BuiltinRef>(b).id;
    case 9: {
      const auto& l = std::get<RangeValue>(a);
      const auto& r = std::get<RangeValue>(b);
      return l.start == r.start && l.stop == r.stop && l.step == r.step;
    }
    default:
      return false;
  }
}

std::string Repr(const Value& v, std::size_t max_length) {
  std::string out;
  AppendRepr(v, out, max_length, 0, false);
  return out;
}

std::string Str(const Value& v, std::size_t max_length) {
  std::string out;
  AppendRepr(v, out, max_length, 0, true);
  return out;
}

}  // namespace ltlcg::codegen
