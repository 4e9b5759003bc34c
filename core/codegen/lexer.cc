#include "core/codegen/lexer.h"

#include <array>
#include <limits>

#include "core/codegen/errors.h"

namespace ltlcg::codegen {
namespace {

bool IsNameStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsNameChar(char c) { return IsNameStart(c) || IsDigit(c); }

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

void AppendUtf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

constexpr std::array<std::string_view, 35> kKeywords = {
    "False", "None",     "True",  "and",    "as",   "assert", "async",  "await",    "break",
    "class", "continue", "def",   "del",    "elif", "else",   "except", "finally",  "for",
    "from",  "global",   "if",    "import", "in",   "is",     "lambda", "nonlocal", "not",
    "or",    "pass",     "raise", "return", "try",  "while",  "with",   "yield"};

// Longest match first within each length class.
constexpr std::array<std::string_view, 4> kOps3 = {"**=", "//=", ">>=", "<<="};
constexpr std::array<std::string_view, 19> kOps2 = {
    "->", "**", "//", "==", "!=", "<=", ">=", "+=", "-=", "*=",
    "/=", "%=", "&=", "|=", "^=", ":=", "<<", ">>", "@="};
constexpr std::string_view kOps1 = "+-*/%&|^~<>()[]{},:.;=@";

class Lexer {
 public:
  Lexer(std::string_view src, const SandboxLimits& limits, int first_line, bool expr_only)
      : src_(src), limits_(limits), line_(first_line), expr_only_(expr_only) {}

  absl::StatusOr<std::vector<Token>> Run() {
    indents_.push_back(0);
    bool at_line_start = !expr_only_;
    while (pos_ < src_.size()) {
      if (at_line_start && brackets_.empty()) {
        at_line_start = false;
        auto blank = Indentation();
        if (!blank.ok()) return blank.status();
        if (*blank) {
          at_line_start = true;
          continue;
        }
      }
      char c = src_[pos_];
      if (c == ' ' || c == '\t' || c == '\f' || c == '\r') {
        ++pos_;
      } else if (c == '\n') {
        ++pos_;
        if (brackets_.empty() && !expr_only_) {
          if (auto s = Push(TokenKind::kNewline, "\n"); !s.ok()) return s;
          at_line_start = true;
        }
        ++line_;
      } else if (c == '#') {
        while (pos_ < src_.size() && src_[pos_] != '\n') ++pos_;
      } else if (c == '\\') {
        std::size_t next = pos_ + 1;
        if (next < src_.size() && src_[next] == '\r') ++next;
        if (next >= src_.size() || src_[next] != '\n') {
          return PyError("SyntaxError", line_,
                         "unexpected character after line continuation character");
        }
        pos_ = next + 1;
        ++line_;
      } else if (IsNameStart(c)) {
        if (auto s = NameOrPrefixedString(); !s.ok()) return s;
      } else if (IsDigit(c) || (c == '.' && pos_ + 1 < src_.size() && IsDigit(src_[pos_ + 1]))) {
        if (auto s = Number(); !s.ok()) return s;
      } else if (c == '"' || c == '\'') {
        if (auto s = String(false, false); !s.ok()) return s;
      } else {
        if (auto s = Operator(); !s.ok()) return s;
      }
    }
    if (!brackets_.empty()) {
      return PyError("SyntaxError", brackets_.back().second,
                     Cat("'", std::string(1, brackets_.back().first), "' was never closed"));
    }
    if (!expr_only_) {
      if (!tokens_.empty() && tokens_.back().kind != TokenKind::kNewline) {
        if (auto s = Push(TokenKind::kNewline, "\n"); !s.ok()) return s;
      }
      while (indents_.size() > 1) {
        indents_.pop_back();
        if (auto s = Push(TokenKind::kDedent, ""); !s.ok()) return s;
      }
    }
    if (auto s = Push(TokenKind::kEnd, ""); !s.ok()) return s;
    return std::move(tokens_);
  }

 private:
  absl::Status Push(TokenKind kind, std::string text) {
    if (tokens_.size() >= limits_.max_tokens) {
      return LimitError("MemoryError", line_,
                        Cat("the code has more than ", limits_.max_tokens, " tokens"));
    }
    Token t;
    t.kind = kind;
    t.line = line_;
    t.text = std::move(text);
    tokens_.push_back(std::move(t));
    return absl::OkStatus();
  }

  // Measures the indentation of a new line and emits INDENT/DEDENT. Returns true for a line
  // that holds nothing but whitespace or a comment (consumed, including its newline).
  absl::StatusOr<bool> Indentation() {
    int column = 0;
    while (pos_ < src_.size()) {
      char c = src_[pos_];
      if (c == ' ') {
        ++column;
      } else if (c == '\t') {
        column = (column / 8 + 1) * 8;
      } else if (c == '\f') {
        column = 0;
      } else {
        break;
      }
      ++pos_;
    }
    if (pos_ < src_.size() && src_[pos_] == '\r') ++pos_;
    if (pos_ >= src_.size()) return true;
    if (src_[pos_] == '#' || src_[pos_] == '\n') {
      while (pos_ < src_.size() && src_[pos_] != '\n') ++pos_;
      if (pos_ < src_.size()) {
        ++pos_;
        ++line_;
      }
      return true;
    }
    if (column > indents_.back()) {
      if (static_cast<int>(indents_.size()) > limits_.max_nesting) {
        return LimitError("RecursionError", line_, "too many nested blocks");
      }
      indents_.push_back(column);
      if (auto s = Push(TokenKind::kIndent, ""); !s.ok()) return s;
    } else {
      while (column < indents_.back()) {
        indents_.pop_back();
        if (auto s = Push(TokenKind::kDedent, ""); !s.ok()) return s;
      }
      if (column != indents_.back()) {
        return PyError("IndentationError", line_,
                       "unindent does not match any outer indentation level");
      }
    }
    return false;
  }

  absl::Status NameOrPrefixedString() {
    std::size_t start = pos_;
    while (pos_ < src_.size() && IsNameChar(src_[pos_])) ++pos_;
    std::string_view word = src_.substr(start, pos_ - start);
    if (pos_ < src_.size() && (src_[pos_] == '"' || src_[pos_] == '\'') && word.size() <= 2) {
      bool f = false, r = false, b = false, u = false, other = false;
      for (char ch : word) {
        switch (ch | 0x20) {
          case 'f':
            f = true;
            break;
          case 'r':
            r = true;
            break;
          case 'b':
            b = true;
            break;
          case 'u':
            u = true;
            break;
          default:
            other = true;
        }
      }
      if (!other && !(u && word.size() > 1) && !(f && b)) {
        if (b) return PyError("SyntaxError", line_, "bytes literals are not supported");
        return String(f, r);
      }
    }
    if (auto s = Push(TokenKind::kName, std::string(word)); !s.ok()) return s;
    tokens_.back().keyword = IsPythonKeyword(word);
    return absl::OkStatus();
  }

  absl::Status Number() {
    std::size_t start = pos_;
    int base = 10;
    if (src_[pos_] == '0' && pos_ + 1 < src_.size()) {
      char p = src_[pos_ + 1] | 0x20;
      if (p == 'x') base = 16;
      if (p == 'o') base = 8;
      if (p == 'b') base = 2;
      if (base != 10) pos_ += 2;
    }
    std::uint64_t value = 0;
    bool overflow = false;
    std::size_t digits = 0;
    while (pos_ < src_.size()) {
      char c = src_[pos_];
      if (c == '_') {
        ++pos_;
        continue;
      }
      int d = HexValue(c);
      if (d < 0 || d >= base) break;
      if (value >
          (static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) - d) / base) {
        overflow = true;
      }
      value = value * base + d;
      ++digits;
      ++pos_;
    }
    if (pos_ < src_.size() && (src_[pos_] == '.' || (base == 10 && (src_[pos_] | 0x20) == 'e') ||
                               (src_[pos_] | 0x20) == 'j')) {
      return PyError("SyntaxError", line_,
                     "float literals are not supported (LTL formulas need only integers)");
    }
    if (digits == 0 || (pos_ < src_.size() && IsNameChar(src_[pos_]))) {
      return PyError("SyntaxError", line_, "invalid number literal");
    }
    if (base == 10 && digits > 1 && src_[start] == '0' && value != 0) {
      return PyError("SyntaxError", line_,
                     "leading zeros in decimal integer literals are not permitted");
    }
    if (overflow) return PyError("OverflowError", line_, "integer literal too large");
    if (auto s = Push(TokenKind::kInt, std::string(src_.substr(start, pos_ - start))); !s.ok()) {
      return s;
    }
    tokens_.back().int_value = static_cast<std::int64_t>(value);
    return absl::OkStatus();
  }

  absl::Status String(bool fstring, bool raw) {
    const int start_line = line_;
    const char quote = src_[pos_];
    const bool triple =
        pos_ + 2 < src_.size() && src_[pos_ + 1] == quote && src_[pos_ + 2] == quote;
    pos_ += triple ? 3 : 1;
    const std::size_t body_start = pos_;
    std::size_t body_end = std::string_view::npos;
    while (pos_ < src_.size()) {
      char c = src_[pos_];
      if (c == '\\' && pos_ + 1 < src_.size()) {
        if (src_[pos_ + 1] == '\n') ++line_;
        pos_ += 2;
        continue;
      }
      if (c == '\n') {
        if (!triple) break;
        ++line_;
      }
      if (c == quote) {
        if (!triple) {
          body_end = pos_;
          ++pos_;
          break;
        }
        if (pos_ + 2 < src_.size() && src_[pos_ + 1] == quote && src_[pos_ + 2] == quote) {
          body_end = pos_;
          pos_ += 3;
          break;
        }
      }
      ++pos_;
    }
    if (body_end == std::string_view::npos) {
      return PyError(
          "SyntaxError", start_line,
          triple ? "unterminated triple-quoted string literal" : "unterminated string literal");
    }
    std::string_view body = src_.substr(body_start, body_end - body_start);
    if (body.size() > limits_.max_string_length) {
      return LimitError(
          "MemoryError", start_line,
          Cat("string literal longer than ", limits_.max_string_length, " characters"));
    }
    std::string text;
    if (fstring || raw) {
      text = std::string(body);
    } else {
      auto decoded = DecodeEscapes(body, start_line);
      if (!decoded.ok()) return decoded.status();
      text = *std::move(decoded);
    }
    const int saved = line_;
    line_ = start_line;
    absl::Status s = Push(TokenKind::kString, std::move(text));
    line_ = saved;
    if (!s.ok()) return s;
    tokens_.back().fstring = fstring;
    tokens_.back().raw = raw;
    return absl::OkStatus();
  }

  absl::Status Operator() {
    std::string_view rest = src_.substr(pos_);
    std::string_view op;
    // Only these characters can continue an operator, so most operators skip the tables.
    if (rest.size() > 1 && std::string_view("=*/<>").find(rest[1]) != std::string_view::npos) {
      for (std::string_view o : kOps3) {
        if (rest.starts_with(o)) op = o;
      }
      if (op.empty()) {
        for (std::string_view o : kOps2) {
          if (rest.starts_with(o)) op = o;
        }
      }
    }
    if (op.empty() && kOps1.find(rest[0]) != std::string_view::npos) op = rest.substr(0, 1);
    if (op.empty()) return BadCharacter();
    char c = op[0];
    if (op.size() == 1 && (c == '(' || c == '[' || c == '{')) {
      if (static_cast<int>(brackets_.size()) >= limits_.max_nesting) {
        return LimitError("RecursionError", line_, "too many nested parentheses");
      }
      brackets_.emplace_back(c, line_);
    } else if (op.size() == 1 && (c == ')' || c == ']' || c == '}')) {
      if (brackets_.empty()) {
        return PyError("SyntaxError", line_, Cat("unmatched '", op, "'"));
      }
      char open = brackets_.back().first;
      char expected = open == '(' ? ')' : open == '[' ? ']' : '}';
      if (c != expected) {
        return PyError("SyntaxError", line_,
                       Cat("closing parenthesis '", op, "' does not match opening parenthesis '",
                           std::string(1, open), "'"));
      }
      brackets_.pop_back();
    }
    pos_ += op.size();
    return Push(TokenKind::kOp, std::string(op));
  }

  absl::Status BadCharacter() {
    unsigned char c = static_cast<unsigned char>(src_[pos_]);
    std::string_view rest = src_.substr(pos_);
    for (std::string_view smart : {"\u201c", "\u201d", "\u2018", "\u2019"}) {
      if (rest.starts_with(smart)) {
        return PyError("SyntaxError", line_, "invalid character in code (a curly quote)",
                       "use straight quotes ' or \"");
      }
    }
    if (c == '!') return PyError("SyntaxError", line_, "invalid syntax '!'", "use 'not' or !=");
    if (c == '$' || c == '?' || c == '`') {
      return PyError("SyntaxError", line_, Cat("invalid character '", std::string(1, c), "'"));
    }
    return PyError("SyntaxError", line_, "invalid character in code");
  }

  std::string_view src_;
  const SandboxLimits& limits_;
  int line_;
  bool expr_only_;
  std::size_t pos_ = 0;
  std::vector<int> indents_;
  std::vector<std::pair<char, int>> brackets_;
  std::vector<Token> tokens_;
};

}  // namespace

absl::StatusOr<std::vector<Token>> Tokenize(std::string_view source, const SandboxLimits& limits,
                                            int first_line, bool expression_only) {
  return Lexer(source, limits, first_line, expression_only).Run();
}

bool IsPythonKeyword(std::string_view name) {
  if (name.size() < 2 || name.size() > 8) return false;
  for (std::string_view k : kKeywords) {
    if (k == name) return true;
  }
  return false;
}

absl::StatusOr<std::string> DecodeEscapes(std::string_view body, int line) {
  std::string out;
  out.reserve(body.size());
  for (std::size_t i = 0; i < body.size(); ++i) {
    char c = body[i];
    if (c != '\\' || i + 1 >= body.size()) {
      out += c;
      continue;
    }
    char e = body[++i];
    switch (e) {
      case '\n':
        break;
      case '\\':
        out += '\\';
        break;
      case '\'':
        out += '\'';
        break;
      case '"':
        out += '"';
        break;
      case 'a':
        out += '\a';
        break;
      case 'b':
        out += '\b';
        break;
      case 'f':
        out += '\f';
        break;
      case 'n':
        out += '\n';
        break;
      case 'r':
        out += '\r';
        break;
      case 't':
        out += '\t';
        break;
      case 'v':
        out += '\v';
        break;
      case 'x':
      case 'u':
      case 'U': {
        std::size_t len = e == 'x' ? 2 : e == 'u' ? 4 : 8;
        std::uint32_t cp = 0;
        for (std::size_t k = 0; k < len; ++k) {
          int d = i + 1 + k < body.size() ? HexValue(body[i + 1 + k]) : -1;
          if (d < 0) {
            return PyError("SyntaxError", line, Cat("truncated \\", std::string(1, e), " escape"));
          }
          cp = cp * 16 + static_cast<std::uint32_t>(d);
        }
        if (cp > 0x10FFFF) return PyError("SyntaxError", line, "illegal Unicode character");
        i += len;
        AppendUtf8(out, cp);
        break;
      }
      default:
        if (e >= '0' && e <= '7') {
          int v = e - '0';
          for (int k = 0; k < 2 && i + 1 < body.size() && body[i + 1] >= '0' && body[i + 1] <= '7';
               ++k) {
            v = v * 8 + (body[++i] - '0');
          }
          AppendUtf8(out, static_cast<std::uint32_t>(v));
        } else {
          out += '\\';
          out += e;
        }
    }
  }
  return out;
}

}  // namespace ltlcg::codegen
