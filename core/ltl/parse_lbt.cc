// LBT-style prefix parser (grammar in parser.h). Iterative: a stack of operators still
// waiting for operands; each completed operand is folded into the operators above it.
// Depth is bounded by ParseLimits::max_depth, never by the C stack.
// Complexity: O(n) for n bytes of input, plus interning.
#include <cstdint>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/ltl/internal/lexing.h"

namespace ltlcg::ltl::internal {
namespace {

struct Pending {
  Op op;
  std::uint8_t arity;
  std::size_t base;  // operand-stack size when the operator was read
  std::size_t pos, end;
};

// Operator meaning of an LBT word, or kAp for a proposition.
Op WordOp(std::string_view w, std::uint8_t* arity) {
  *arity = 0;
  if (w.size() != 1) return Op::kAp;
  switch (w[0]) {
    case 't':
      return Op::kTrue;
    case 'f':
      return Op::kFalse;
    case 'X':
      *arity = 1;
      return Op::kNext;
    case 'F':
      *arity = 1;
      return Op::kFinally;
    case 'G':
      *arity = 1;
      return Op::kGlobally;
    case 'i':
      *arity = 2;
      return Op::kImplies;
    case 'e':
      *arity = 2;
      return Op::kEquiv;
    case 'U':
      *arity = 2;
      return Op::kUntil;
    case 'R':
    case 'V':
      *arity = 2;
      return Op::kRelease;
    case 'W':
      *arity = 2;
      return Op::kWeakUntil;
    default:
      return Op::kAp;
  }
}

bool IsLetterAp(std::string_view w, const std::vector<std::string>& letters) {
  for (const std::string& l : letters) {
    if (l == w) return true;
  }
  return false;
}

Formula Build(Op op, Formula* args) {
  switch (op) {
    case Op::kNot:
      return Formula::Not(std::move(args[0]));
    case Op::kNext:
      return Formula::Next(std::move(args[0]));
    case Op::kFinally:
      return Formula::Finally(std::move(args[0]));
    case Op::kGlobally:
      return Formula::Globally(std::move(args[0]));
    case Op::kAnd:
      return Formula::And(std::move(args[0]), std::move(args[1]));
    case Op::kOr:
      return Formula::Or(std::move(args[0]), std::move(args[1]));
    case Op::kImplies:
      return Formula::Implies(std::move(args[0]), std::move(args[1]));
    case Op::kEquiv:
      return Formula::Equiv(std::move(args[0]), std::move(args[1]));
    case Op::kUntil:
      return Formula::Until(std::move(args[0]), std::move(args[1]));
    case Op::kRelease:
      return Formula::Release(std::move(args[0]), std::move(args[1]));
    default:
      return Formula::WeakUntil(std::move(args[0]), std::move(args[1]));
  }
}

}  // namespace

absl::StatusOr<Formula> ParseLbt(std::string_view text, const ParseOptions& options) {
  const ParseLimits& limits = options.limits;
  std::vector<Pending> ops;
  std::vector<Formula> vals;
  ops.reserve(16);
  vals.reserve(16);
  std::string buffer;
  std::size_t pos = 0, nodes = 0;
  for (;;) {
    while (pos < text.size() && IsSpace(text[pos])) ++pos;
    const std::size_t start = pos;
    if (pos >= text.size()) {
      if (ops.empty()) return SyntaxError(pos, "expected a formula, found end of input");
      const Pending& p = ops.back();
      return SyntaxError(pos, absl::StrCat("expected operand ", vals.size() - p.base + 1, " of ",
                                           DescribeToken(text.substr(p.pos, p.end - p.pos), false),
                                           " at column ", p.pos + 1, ", found end of input"));
    }
    const char c = text[pos];
    Op op = Op::kAp;
    std::uint8_t arity = 0;
    std::string_view name;
    if (c == '!') {
      op = Op::kNot, arity = 1, ++pos;
    } else if (c == '&') {
      op = Op::kAnd, arity = 2, ++pos;
    } else if (c == '|') {
      op = Op::kOr, arity = 2, ++pos;
    } else if (c == '"') {
      std::size_t end = 0;
      if (auto s = LexQuoted(text, pos, &end, &buffer); !s.ok()) return s;
      name = buffer;
      pos = end;
    } else if (IsIdentStart(c)) {
      const std::size_t len = IdentifierLength(text, pos);
      name = text.substr(pos, len);
      pos += len;
      if (!IsLetterAp(name, options.prefix_letter_aps)) op = WordOp(name, &arity);
    } else {
      return SyntaxError(pos, absl::StrCat("expected an LBT operator or a name, found ",
                                           DescribeToken(text.substr(pos, 1), false)));
    }
    if (++nodes > limits.max_nodes) return NodesError(start, limits);
    if (arity > 0) {
      ops.push_back({op, arity, vals.size(), start, pos});
      if (ops.size() > limits.max_depth) return DepthError(start, limits);
      continue;
    }
    vals.push_back(op == Op::kAp ? Formula::Ap(name) : Formula::Constant(op == Op::kTrue));
    // Fold every operator whose operands are now complete.
    while (!ops.empty() && vals.size() - ops.back().base == ops.back().arity) {
      const Pending p = ops.back();
      ops.pop_back();
      Formula f = Build(p.op, vals.data() + p.base);
      vals.resize(p.base);
      if (f.depth() > limits.max_depth) return DepthError(p.pos, limits);
      vals.push_back(std::move(f));
    }
    if (ops.empty()) {
      while (pos < text.size() && IsSpace(text[pos])) ++pos;
      if (pos >= text.size()) return vals.back();
      std::size_t end = pos + 1;
      const bool is_name = IsIdentStart(text[pos]) || text[pos] == '"';
      if (IsIdentStart(text[pos])) end = pos + IdentifierLength(text, pos);
      return SyntaxError(pos, absl::StrCat("expected end of input after a complete formula, found ",
                                           DescribeToken(text.substr(pos, end - pos), is_name)));
    }
  }
}

}  // namespace ltlcg::ltl::internal
