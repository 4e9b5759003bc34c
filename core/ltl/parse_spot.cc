// Spot-style infix parser (grammar in parser.h): a shunting-yard (operator-precedence)
// parser with explicit operator and operand stacks, so nesting costs heap, bounded by
// ParseLimits::max_depth, never C stack. Runs of & or | at one level are collected and built
// with a single n-ary constructor call instead of a chain of binary ones.
// Complexity: O(n) for n bytes of input, plus interning.
#include <cstdint>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/ltl/internal/lexing.h"

namespace ltlcg::ltl::internal {
namespace {

enum class Tok : std::uint8_t { kEnd, kName, kConst, kUnary, kUnaryRun, kBinary, kLParen, kRParen };

struct Token {
  Tok kind = Tok::kEnd;
  Op op = Op::kTrue;
  std::size_t pos = 0, end = 0;
  std::string_view name;  // kName: into the input or into the lexer's buffer
};

class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}

  absl::Status Next(Token* t) {
    while (pos_ < text_.size() && IsSpace(text_[pos_])) ++pos_;
    t->pos = pos_;
    if (pos_ >= text_.size()) {
      t->kind = Tok::kEnd;
      t->end = pos_;
      return absl::OkStatus();
    }
    const char c = text_[pos_];
    auto symbol = [&](Tok kind, Op op, std::size_t len) {
      t->kind = kind;
      t->op = op;
      pos_ += len;
      t->end = pos_;
      return absl::OkStatus();
    };
    auto at = [&](std::size_t i) { return pos_ + i < text_.size() ? text_[pos_ + i] : '\0'; };
    switch (c) {
      case '(':
        return symbol(Tok::kLParen, Op::kTrue, 1);
      case ')':
        return symbol(Tok::kRParen, Op::kTrue, 1);
      case '!':
      case '~':
        return symbol(Tok::kUnary, Op::kNot, 1);
      case '&':
        return symbol(Tok::kBinary, Op::kAnd, at(1) == '&' ? 2 : 1);
      case '|':
        return symbol(Tok::kBinary, Op::kOr, at(1) == '|' ? 2 : 1);
      case '-':
        if (at(1) == '>') return symbol(Tok::kBinary, Op::kImplies, 2);
        break;
      case '=':
        if (at(1) == '>') return symbol(Tok::kBinary, Op::kImplies, 2);
        break;
      case '<':
        if (at(1) == '-' && at(2) == '>') return symbol(Tok::kBinary, Op::kEquiv, 3);
        if (at(1) == '=' && at(2) == '>') return symbol(Tok::kBinary, Op::kEquiv, 3);
        if (at(1) == '>') return symbol(Tok::kUnary, Op::kFinally, 2);
        break;
      case '[':
        if (at(1) == ']') return symbol(Tok::kUnary, Op::kGlobally, 2);
        break;
      case '"': {
        std::size_t end = 0;
        if (auto s = LexQuoted(text_, pos_, &end, &buffer_); !s.ok()) return s;
        t->kind = Tok::kName;
        t->name = buffer_;
        pos_ = end;
        t->end = end;
        return absl::OkStatus();
      }
      default:
        break;
    }
    if (c >= '0' && c <= '9') {
      std::size_t end = pos_ + 1;
      while (end < text_.size() && IsIdentChar(text_[end])) ++end;
      if (end == pos_ + 1) return symbol(Tok::kConst, c == '1' ? Op::kTrue : Op::kFalse, 1);
      return SyntaxError(pos_, absl::StrCat("unexpected '", Sv(text_.substr(pos_, end - pos_)),
                                            "' (the only numbers are the constants 0 and 1)"));
    }
    if (IsIdentStart(c)) {
      const std::size_t len = IdentifierLength(text_, pos_);
      const std::string_view word = text_.substr(pos_, len);
      if (word == "true") return symbol(Tok::kConst, Op::kTrue, len);
      if (word == "false") return symbol(Tok::kConst, Op::kFalse, len);
      if (len == 1) {
        switch (c) {
          case 'X':
            return symbol(Tok::kUnary, Op::kNext, 1);
          case 'F':
            return symbol(Tok::kUnary, Op::kFinally, 1);
          case 'G':
            return symbol(Tok::kUnary, Op::kGlobally, 1);
          case 'U':
            return symbol(Tok::kBinary, Op::kUntil, 1);
          case 'R':
            return symbol(Tok::kBinary, Op::kRelease, 1);
          case 'W':
            return symbol(Tok::kBinary, Op::kWeakUntil, 1);
          default:
            break;
        }
      }
      if (word.find_first_not_of("FGX") == std::string_view::npos) {
        return symbol(Tok::kUnaryRun, Op::kTrue, len);
      }
      t->kind = Tok::kName;
      t->name = word;
      pos_ += len;
      t->end = pos_;
      return absl::OkStatus();
    }
    return SyntaxError(pos_, absl::StrCat("unexpected ", DescribeToken(text_.substr(pos_, 1),
                                                                       /*is_name=*/false)));
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::string buffer_;
};

enum class Kind : std::uint8_t { kParen, kUnary, kBinary, kNary };

struct Pending {
  Op op;
  Kind kind;
  std::uint8_t prec;  // parentheses 0, -> <-> 1, | 2, & 3, U R W 4, unary 5
  std::uint32_t nargs;
  std::size_t pos;
};

std::uint8_t Precedence(Op op) {
  switch (op) {
    case Op::kImplies:
    case Op::kEquiv:
      return 1;
    case Op::kOr:
      return 2;
    case Op::kAnd:
      return 3;
    default:
      return 4;  // U R W
  }
}

Op UnaryLetter(char c) { return c == 'X' ? Op::kNext : c == 'F' ? Op::kFinally : Op::kGlobally; }

class SpotParser {
 public:
  SpotParser(std::string_view text, const ParseLimits& limits)
      : text_(text), limits_(limits), lexer_(text) {
    ops_.reserve(16);
    vals_.reserve(16);
  }

  absl::StatusOr<Formula> Parse() {
    Token t, prev;
    bool expect_operand = true;
    std::size_t nodes = 0;
    for (;;) {
      if (auto s = lexer_.Next(&t); !s.ok()) return s;
      if (expect_operand) {
        switch (t.kind) {
          case Tok::kName:
            vals_.push_back(Formula::Ap(t.name));
            break;
          case Tok::kConst:
            vals_.push_back(Formula::Constant(t.op == Op::kTrue));
            break;
          case Tok::kUnary:
            ops_.push_back({t.op, Kind::kUnary, 5, 1, t.pos});
            break;
          case Tok::kUnaryRun:
            for (std::size_t i = t.pos; i < t.end; ++i) {
              ops_.push_back({UnaryLetter(text_[i]), Kind::kUnary, 5, 1, i});
            }
            break;
          case Tok::kLParen:
            ops_.push_back({Op::kTrue, Kind::kParen, 0, 0, t.pos});
            break;
          default:
            return ExpectedFormula(t, prev);
        }
        if (t.kind == Tok::kName || t.kind == Tok::kConst) expect_operand = false;
        nodes += t.kind == Tok::kUnaryRun ? t.end - t.pos : t.kind == Tok::kLParen ? 0 : 1;
      } else {
        switch (t.kind) {
          case Tok::kBinary: {
            const std::uint8_t prec = Precedence(t.op);
            while (!ops_.empty() && ops_.back().prec > prec) {
              if (auto s = Reduce(); !s.ok()) return s;
            }
            if ((t.op == Op::kAnd || t.op == Op::kOr) && !ops_.empty() && ops_.back().op == t.op &&
                ops_.back().kind == Kind::kNary) {
              ++ops_.back().nargs;
            } else {
              const Kind kind = t.op == Op::kAnd || t.op == Op::kOr ? Kind::kNary : Kind::kBinary;
              ops_.push_back({t.op, kind, prec, 2, t.pos});
            }
            expect_operand = true;
            ++nodes;
            break;
          }
          case Tok::kRParen:
            if (auto s = ReduceToParen(); !s.ok()) return s;
            if (ops_.empty()) {
              return SyntaxError(t.pos, "found ')' without a matching '('");
            }
            ops_.pop_back();
            break;
          case Tok::kEnd:
            if (auto s = ReduceToParen(); !s.ok()) return s;
            if (!ops_.empty()) {
              return SyntaxError(t.pos, absl::StrCat("expected ')' to close '(' at column ",
                                                     ops_.back().pos + 1, ", found end of input"));
            }
            return vals_.back();
          default: {
            std::string expected = "expected a binary operator or end of input";
            for (auto it = ops_.rbegin(); it != ops_.rend(); ++it) {
              if (it->kind == Kind::kParen) {
                expected = absl::StrCat("expected a binary operator or ')' to close '(' at column ",
                                        it->pos + 1);
                break;
              }
            }
            return SyntaxError(t.pos, absl::StrCat(expected, ", found ", Describe(t)));
          }
        }
      }
      // Each tree level contributes at most its own pending operator and one parenthesis,
      // so the stack of printed formulas within max_depth stays within 2 * max_depth.
      if (ops_.size() > 2 * limits_.max_depth) return DepthError(t.pos, limits_);
      if (nodes > limits_.max_nodes) return NodesError(t.pos, limits_);
      prev = t;
    }
  }

 private:
  std::string Describe(const Token& t) const {
    return DescribeToken(text_.substr(t.pos, t.end - t.pos), t.kind == Tok::kName);
  }

  absl::Status ExpectedFormula(const Token& t, const Token& prev) const {
    std::string msg = "expected a formula";
    if (prev.end > prev.pos) {
      absl::StrAppend(&msg, " after ", Describe(prev), " at column ", prev.pos + 1);
    }
    absl::StrAppend(&msg, ", found ", Describe(t));
    return SyntaxError(t.pos, msg);
  }

  absl::Status ReduceToParen() {
    while (!ops_.empty() && ops_.back().kind != Kind::kParen) {
      if (auto s = Reduce(); !s.ok()) return s;
    }
    return absl::OkStatus();
  }

  // Pops the top operator and its operands and pushes the built formula.
  absl::Status Reduce() {
    const Pending p = ops_.back();
    ops_.pop_back();
    switch (p.kind) {
      case Kind::kUnary: {
        Formula& a = vals_.back();
        a = p.op == Op::kNot       ? Formula::Not(std::move(a))
            : p.op == Op::kNext    ? Formula::Next(std::move(a))
            : p.op == Op::kFinally ? Formula::Finally(std::move(a))
                                   : Formula::Globally(std::move(a));
        break;
      }
      case Kind::kBinary: {
        Formula b = std::move(vals_.back());
        vals_.pop_back();
        Formula& a = vals_.back();
        switch (p.op) {
          case Op::kImplies:
            a = Formula::Implies(std::move(a), std::move(b));
            break;
          case Op::kEquiv:
            a = Formula::Equiv(std::move(a), std::move(b));
            break;
          case Op::kUntil:
            a = Formula::Until(std::move(a), std::move(b));
            break;
          case Op::kRelease:
            a = Formula::Release(std::move(a), std::move(b));
            break;
          default:
            a = Formula::WeakUntil(std::move(a), std::move(b));
            break;
        }
        break;
      }
      case Kind::kNary: {
        const auto first = vals_.end() - p.nargs;
        std::vector<Formula> operands(std::make_move_iterator(first),
                                      std::make_move_iterator(vals_.end()));
        vals_.erase(first, vals_.end());
        vals_.push_back(p.op == Op::kAnd ? Formula::And(std::move(operands))
                                         : Formula::Or(std::move(operands)));
        break;
      }
      case Kind::kParen:
        break;  // never reduced: ReduceToParen stops at parentheses
    }
    if (vals_.back().depth() > limits_.max_depth) return DepthError(p.pos, limits_);
    return absl::OkStatus();
  }

  std::string_view text_;
  const ParseLimits& limits_;
  Lexer lexer_;
  std::vector<Pending> ops_;
  std::vector<Formula> vals_;
};

}  // namespace

absl::StatusOr<Formula> ParseSpot(std::string_view text, const ParseOptions& options) {
  return SpotParser(text, options.limits).Parse();
}

}  // namespace ltlcg::ltl::internal
