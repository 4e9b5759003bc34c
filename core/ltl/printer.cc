// Iterative printers: a stack of pending pieces (literal text or a subformula), so that deep
// formulas cost heap, not C stack. Parenthesisation follows the precedence table of parser.h.
#include "core/ltl/printer.h"

#include <string_view>
#include <vector>

#include "core/ltl/internal/lexing.h"

namespace ltlcg::ltl {
namespace {

// A piece of output: literal text, or a subformula still to print.
struct Piece {
  const Formula* f;
  std::string_view text;
};

// Binding strength in infix: atoms 6, unary 5, U R W 4, & 3, | 2, -> <-> 1.
int Level(Op op) {
  switch (op) {
    case Op::kTrue:
    case Op::kFalse:
    case Op::kAp:
      return 6;
    case Op::kNot:
    case Op::kNext:
    case Op::kFinally:
    case Op::kGlobally:
      return 5;
    case Op::kUntil:
    case Op::kRelease:
    case Op::kWeakUntil:
      return 4;
    case Op::kAnd:
      return 3;
    case Op::kOr:
      return 2;
    case Op::kImplies:
    case Op::kEquiv:
      return 1;
  }
  return 0;
}

std::string_view InfixSymbol(Op op) {
  switch (op) {
    case Op::kAnd:
      return " & ";
    case Op::kOr:
      return " | ";
    case Op::kImplies:
      return " -> ";
    case Op::kEquiv:
      return " <-> ";
    case Op::kUntil:
      return " U ";
    case Op::kRelease:
      return " R ";
    case Op::kWeakUntil:
      return " W ";
    default:
      return "";
  }
}

bool SpotNeedsQuotes(std::string_view name) {
  if (!internal::IsIdentifier(name)) return true;
  if (name == "true" || name == "false") return true;
  if (name.size() == 1 && std::string_view("URW").find(name[0]) != std::string_view::npos) {
    return true;
  }
  // X F G and every word made of them only are operators (see parser.h).
  return name.find_first_not_of("FGX") == std::string_view::npos;
}

bool LbtNeedsQuotes(std::string_view name) {
  if (!internal::IsIdentifier(name)) return true;
  return name.size() == 1 &&
         std::string_view("tfieXFGURVW").find(name[0]) != std::string_view::npos;
}

void AppendName(std::string_view name, bool quote, std::string* out) {
  if (quote) {
    internal::AppendQuoted(name, out);
  } else {
    out->append(name);
  }
}

}  // namespace

std::string ToSpot(const Formula& root) {
  std::string out;
  out.reserve(root.tree_size() * 4);
  std::vector<Piece> stack;
  stack.push_back({&root, {}});
  // Pushes (in reverse, since the stack pops last-in first) one operand with or without
  // parentheses.
  auto push_operand = [&stack](const Formula& child, bool parens) {
    if (parens) stack.push_back({nullptr, ")"});
    stack.push_back({&child, {}});
    if (parens) stack.push_back({nullptr, "("});
  };
  while (!stack.empty()) {
    const Piece piece = stack.back();
    stack.pop_back();
    if (piece.f == nullptr) {
      out.append(piece.text);
      continue;
    }
    const Formula& f = *piece.f;
    const Op op = f.op();
    switch (op) {
      case Op::kTrue:
        out.append("true");
        break;
      case Op::kFalse:
        out.append("false");
        break;
      case Op::kAp:
        AppendName(f.ap_name(), SpotNeedsQuotes(f.ap_name()), &out);
        break;
      case Op::kNot:
      case Op::kNext:
      case Op::kFinally:
      case Op::kGlobally: {
        const bool parens = Level(f.child(0).op()) < 5;
        out.append(op == Op::kNot ? "!" : OpName(op));
        push_operand(f.child(0), parens);
        if (op != Op::kNot && !parens) stack.push_back({nullptr, " "});
        break;
      }
      case Op::kAnd:
      case Op::kOr: {
        const int level = Level(op);
        for (std::size_t i = f.num_children(); i-- > 0;) {
          push_operand(f.child(i), Level(f.child(i).op()) <= level);
          if (i > 0) stack.push_back({nullptr, InfixSymbol(op)});
        }
        break;
      }
      default: {  // right-associative binary operators: -> <-> U R W
        const int level = Level(op);
        push_operand(f.child(1), Level(f.child(1).op()) < level);
        stack.push_back({nullptr, InfixSymbol(op)});
        push_operand(f.child(0), Level(f.child(0).op()) <= level);
        break;
      }
    }
  }
  return out;
}

std::string ToLbt(const Formula& root) {
  std::string out;
  out.reserve(root.tree_size() * 3);
  // A stack item is the formula f, or, for & and |, the operand range [begin, end) of f. An
  // n-ary & or | prints as a balanced tree of binary operators (`& & a b & c d`), so the
  // reader's pending-operator stack grows with log2(n), not n: a long conjunction printed
  // here re-parses within the same depth limits as the formula it came from.
  struct Item {
    const Formula* f;
    std::size_t begin, end;
  };
  std::vector<Item> stack{{&root, 0, root.num_children()}};
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const Formula& f = *item.f;
    if (!out.empty()) out.push_back(' ');
    const Op op = f.op();
    auto kids = f.children();
    if (op == Op::kAnd || op == Op::kOr) {
      out.push_back(op == Op::kAnd ? '&' : '|');
      const std::size_t mid = item.begin + (item.end - item.begin) / 2;
      const std::size_t halves[2][2] = {{mid, item.end}, {item.begin, mid}};
      for (const auto& [b, e] : halves) {  // right half first: the stack pops the left first
        if (e - b == 1) {
          stack.push_back({&kids[b], 0, kids[b].num_children()});
        } else {
          stack.push_back({&f, b, e});
        }
      }
      continue;
    }
    switch (op) {
      case Op::kTrue:
        out.push_back('t');
        break;
      case Op::kFalse:
        out.push_back('f');
        break;
      case Op::kAp:
        AppendName(f.ap_name(), LbtNeedsQuotes(f.ap_name()), &out);
        break;
      case Op::kImplies:
        out.push_back('i');
        break;
      case Op::kEquiv:
        out.push_back('e');
        break;
      default:
        out.append(OpName(op));
        break;  // ! X F G U R W
    }
    for (std::size_t i = kids.size(); i-- > 0;)
      stack.push_back({&kids[i], 0, kids[i].num_children()});
  }
  return out;
}

}  // namespace ltlcg::ltl

namespace ltlcg::ltl {
std::string Formula::ToString() const { return ToSpot(*this); }
}  // namespace ltlcg::ltl
