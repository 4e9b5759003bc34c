#include "core/codegen/parser.h"

#include <algorithm>
#include <set>

#include <optional>
#include "core/codegen/errors.h"
#include "core/codegen/lexer.h"
#include "core/util/status_macros.h"

namespace ltlcg::codegen {
namespace {

// Statements outside the subset, with the advice the model needs.
std::string UnsupportedStatementHint(std::string_view kw) {
  if (kw == "class") return "define plain functions instead";
  if (kw == "try" || kw == "raise" || kw == "assert") return "the code must not need exceptions";
  if (kw == "global" || kw == "nonlocal") return "pass values as arguments and return results";
  return "";
}

// Token text comparison; tokens are short, so a plain loop beats a memcmp call.
bool TextIs(const std::string& text, std::string_view want) {
  if (text.size() != want.size()) return false;
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (text[i] != want[i]) return false;
  }
  return true;
}

ExprPtr NewExpr(ExprKind kind, int line) {
  auto e = std::make_unique<Expr>();
  e->kind = kind;
  e->line = line;
  return e;
}

StmtPtr NewStmt(StmtKind kind, int line) {
  auto s = std::make_unique<Stmt>();
  s->kind = kind;
  s->line = line;
  return s;
}

class Parser {
 public:
  Parser(std::vector<Token> tokens, const SandboxLimits& limits, int depth)
      : tokens_(std::move(tokens)), limits_(limits), depth_(depth) {}

  absl::StatusOr<Module> ParseFile() {
    Module module;
    while (Peek().kind != TokenKind::kEnd) {
      if (Peek().kind == TokenKind::kNewline) {
        ++pos_;
        continue;
      }
      if (Peek().kind == TokenKind::kIndent) {
        return PyError("IndentationError", Peek().line, "unexpected indent");
      }
      LTLCG_RETURN_IF_ERROR(ParseStatement(module.body));
    }
    return module;
  }

  // One expression filling a whole token stream (an f-string replacement field).
  absl::StatusOr<ExprPtr> ParseWholeExpression() {
    LTLCG_ASSIGN_OR_RETURN(ExprPtr e, ParseTestList());
    if (Peek().kind != TokenKind::kEnd) return Unexpected("in f-string expression");
    return e;
  }

 private:
  // ---- token helpers ----
  const Token& Peek(std::size_t ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  bool IsOp(std::string_view op, std::size_t ahead = 0) const {
    const Token& t = Peek(ahead);
    return t.kind == TokenKind::kOp && TextIs(t.text, op);
  }
  bool IsKeyword(std::string_view kw, std::size_t ahead = 0) const {
    const Token& t = Peek(ahead);
    return t.kind == TokenKind::kName && TextIs(t.text, kw);
  }
  bool AcceptOp(std::string_view op) {
    if (!IsOp(op)) return false;
    ++pos_;
    return true;
  }
  bool AcceptKeyword(std::string_view kw) {
    if (!IsKeyword(kw)) return false;
    ++pos_;
    return true;
  }
  absl::Status ExpectOp(std::string_view op) {
    if (AcceptOp(op)) return absl::OkStatus();
    return PyError("SyntaxError", Peek().line, Cat("expected '", op, "'"), DescribeFound());
  }
  std::string DescribeFound() const {
    const Token& t = Peek();
    switch (t.kind) {
      case TokenKind::kNewline:
        return "found the end of the line";
      case TokenKind::kEnd:
        return "found the end of the code";
      case TokenKind::kIndent:
        return "found an unexpected indent";
      case TokenKind::kDedent:
        return "found the end of the block";
      case TokenKind::kString:
        return "found a string";
      default:
        return Cat("found '", t.text, "'");
    }
  }
  absl::Status Unexpected(std::string_view where = "") const {
    const Token& t = Peek();
    if (t.kind == TokenKind::kIndent) {
      return PyError("IndentationError", t.line, "unexpected indent");
    }
    std::string what = t.kind == TokenKind::kNewline || t.kind == TokenKind::kEnd
                           ? "the line ends early"
                       : t.kind == TokenKind::kString ? "unexpected string"
                                                      : Cat("unexpected '", t.text, "'");
    if (!where.empty()) Append(&what, " ", where);
    return PyError("SyntaxError", t.line, Cat("invalid syntax: ", what));
  }

  // Bounds parser recursion (and so the C++ stack) by the source's nesting.
  absl::Status Enter() {
    if (++depth_ > limits_.max_nesting) {
      return LimitError("RecursionError", Peek().line, "expression too deeply nested");
    }
    return absl::OkStatus();
  }
  void Leave() { --depth_; }

  // Computes the node's height from its children and enforces the tree-height limit.
  absl::StatusOr<ExprPtr> Finish(ExprPtr e) {
    int h = 0;
    auto see = [&h](const ExprPtr& c) {
      if (c) h = std::max(h, c->height);
    };
    see(e->a), see(e->b), see(e->c), see(e->d);
    for (const auto& c : e->items) see(c);
    for (const auto& k : e->keywords) see(k.value);
    for (const auto& g : e->generators) {
      see(g.target), see(g.iter);
      for (const auto& c : g.conditions) see(c);
    }
    for (const auto& p : e->parts) see(p.expr);
    e->height = h + 1;
    if (e->height > limits_.max_eval_depth) {
      return LimitError("RecursionError", e->line, "expression too deeply nested");
    }
    return e;
  }

  // ---- statements ----
  absl::Status ParseStatement(Block& out) {
    const Token& t = Peek();
    if (t.kind == TokenKind::kOp && t.text == "@") {
      return PyError("SyntaxError", t.line, "decorators are not supported");
    }
    if (t.kind == TokenKind::kName) {
      if (t.text == "def") return ParseDef(out);
      if (t.text == "if") return ParseIf(out);
      if (t.text == "for") return ParseFor(out);
      if (t.text == "while") {
        return PyError("SyntaxError", t.line, "'while' loops are not supported",
                       "use a for loop over a list or range()");
      }
      if (t.keyword) {
        for (std::string_view kw : {"class", "try", "with", "async", "global", "nonlocal", "del",
                                    "assert", "raise", "yield", "await", "except", "finally"}) {
          if (t.text == kw) {
            return PyError("SyntaxError", t.line,
                           Cat("'", kw, "' is not supported in this sandbox"),
                           UnsupportedStatementHint(kw));
          }
        }
      }
      if (t.text == "else" || t.text == "elif") {
        return PyError("SyntaxError", t.line,
                       Cat("'", t.text, "' without a matching 'if' (check the indentation)"));
      }
    }
    return ParseSimpleStatements(out);
  }

  absl::Status ParseSimpleStatements(Block& out) {
    while (true) {
      LTLCG_RETURN_IF_ERROR(ParseSmallStatement(out));
      if (!AcceptOp(";")) break;
      if (Peek().kind == TokenKind::kNewline) break;
    }
    if (Peek().kind == TokenKind::kNewline) {
      ++pos_;
      return absl::OkStatus();
    }
    if (Peek().kind == TokenKind::kEnd) return absl::OkStatus();
    return Unexpected();
  }

  absl::Status ParseSmallStatement(Block& out) {
    const Token& t = Peek();
    const int line = t.line;
    if (AcceptKeyword("pass")) {
      out.push_back(NewStmt(StmtKind::kPass, line));
      return absl::OkStatus();
    }
    if (AcceptKeyword("break")) {
      out.push_back(NewStmt(StmtKind::kBreak, line));
      return absl::OkStatus();
    }
    if (AcceptKeyword("continue")) {
      out.push_back(NewStmt(StmtKind::kContinue, line));
      return absl::OkStatus();
    }
    if (AcceptKeyword("return")) {
      auto s = NewStmt(StmtKind::kReturn, line);
      if (StartsExpression()) {
        LTLCG_ASSIGN_OR_RETURN(s->value, ParseTestListStar());
      }
      out.push_back(std::move(s));
      return absl::OkStatus();
    }
    if (IsKeyword("from")) return ParseFromImport(out);
    if (IsKeyword("import")) return ParseImport(out);

    LTLCG_ASSIGN_OR_RETURN(ExprPtr first, ParseTestListStar());
    if (IsOp("=")) {
      auto s = NewStmt(StmtKind::kAssign, line);
      ExprPtr value = std::move(first);
      while (AcceptOp("=")) {
        LTLCG_RETURN_IF_ERROR(CheckTarget(*value));
        s->targets.push_back(std::move(value));
        LTLCG_ASSIGN_OR_RETURN(value, ParseTestListStar());
      }
      s->value = std::move(value);
      out.push_back(std::move(s));
      return absl::OkStatus();
    }
    static const std::vector<std::pair<std::string_view, BinaryOp>> kAugmented = {
        {"+=", BinaryOp::kAdd},    {"-=", BinaryOp::kSub},       {"*=", BinaryOp::kMul},
        {"/=", BinaryOp::kDiv},    {"//=", BinaryOp::kFloorDiv}, {"%=", BinaryOp::kMod},
        {"**=", BinaryOp::kPow},   {"|=", BinaryOp::kBitOr},     {"&=", BinaryOp::kBitAnd},
        {"^=", BinaryOp::kBitXor}, {"<<=", BinaryOp::kLShift},   {">>=", BinaryOp::kRShift}};
    for (const auto& [op, bin] : kAugmented) {
      if (!IsOp(op)) continue;
      ++pos_;
      if (first->kind != ExprKind::kName && first->kind != ExprKind::kSubscript) {
        return PyError("SyntaxError", line, "illegal expression for augmented assignment");
      }
      auto s = NewStmt(StmtKind::kAugAssign, line);
      s->binary_op = bin;
      s->target = std::move(first);
      LTLCG_ASSIGN_OR_RETURN(s->value, ParseTestList());
      out.push_back(std::move(s));
      return absl::OkStatus();
    }
    if (IsOp(":")) {  // annotated assignment `x: list = []`; the annotation is ignored
      ++pos_;
      if (first->kind != ExprKind::kName) {
        return PyError("SyntaxError", line, "only single names can be annotated");
      }
      LTLCG_ASSIGN_OR_RETURN(ExprPtr annotation, ParseTest());
      if (!AcceptOp("=")) {
        out.push_back(NewStmt(StmtKind::kPass, line));
        return absl::OkStatus();
      }
      auto s = NewStmt(StmtKind::kAssign, line);
      s->targets.push_back(std::move(first));
      LTLCG_ASSIGN_OR_RETURN(s->value, ParseTestListStar());
      out.push_back(std::move(s));
      return absl::OkStatus();
    }
    if (IsOp(":=")) return PyError("SyntaxError", line, "':=' is not supported");
    auto s = NewStmt(StmtKind::kExpr, line);
    s->value = std::move(first);
    out.push_back(std::move(s));
    return absl::OkStatus();
  }

  absl::Status CheckTarget(const Expr& e) {
    switch (e.kind) {
      case ExprKind::kName:
        return absl::OkStatus();
      case ExprKind::kSubscript:
        return absl::OkStatus();
      case ExprKind::kTuple:
      case ExprKind::kList:
        for (const auto& item : e.items) LTLCG_RETURN_IF_ERROR(CheckTarget(*item));
        return absl::OkStatus();
      case ExprKind::kSlice:
        return PyError("SyntaxError", e.line, "assignment to a slice is not supported");
      case ExprKind::kAttribute:
        return PyError("SyntaxError", e.line, "assignment to attributes is not supported");
      case ExprKind::kStarred:
        return PyError("SyntaxError", e.line, "starred assignment is not supported");
      case ExprKind::kCall:
        return PyError("SyntaxError", e.line, "cannot assign to function call",
                       "maybe you meant '==' instead of '='");
      case ExprKind::kInt:
      case ExprKind::kStr:
      case ExprKind::kFString:
      case ExprKind::kBool:
      case ExprKind::kNone:
        return PyError("SyntaxError", e.line, "cannot assign to literal");
      default:
        return PyError("SyntaxError", e.line, "cannot assign to expression");
    }
  }

  absl::StatusOr<std::string> ExpectName(std::string_view what) {
    const Token& t = Peek();
    if (t.kind != TokenKind::kName || t.keyword) {
      return PyError("SyntaxError", t.line, Cat("expected ", what), DescribeFound());
    }
    ++pos_;
    return t.text;
  }

  absl::StatusOr<std::string> DottedName() {
    LTLCG_ASSIGN_OR_RETURN(std::string name, ExpectName("a module name"));
    while (AcceptOp(".")) {
      LTLCG_ASSIGN_OR_RETURN(std::string part, ExpectName("a module name"));
      Append(&name, ".", part);
    }
    return name;
  }

  absl::Status ParseFromImport(Block& out) {
    auto s = NewStmt(StmtKind::kImportFrom, Peek().line);
    ++pos_;  // from
    if (IsOp(".")) return PyError("SyntaxError", s->line, "relative imports are not supported");
    LTLCG_ASSIGN_OR_RETURN(s->name, DottedName());
    if (!AcceptKeyword("import")) {
      return PyError("SyntaxError", Peek().line, "expected 'import'", DescribeFound());
    }
    if (AcceptOp("*")) {
      s->import_star = true;
    } else {
      bool parenthesized = AcceptOp("(");
      do {
        if (parenthesized && IsOp(")")) break;
        ImportName n;
        LTLCG_ASSIGN_OR_RETURN(n.name, ExpectName("a name to import"));
        n.alias = n.name;
        if (AcceptKeyword("as")) {
          LTLCG_ASSIGN_OR_RETURN(n.alias, ExpectName("a name after 'as'"));
        }
        s->names.push_back(std::move(n));
      } while (AcceptOp(","));
      if (parenthesized) LTLCG_RETURN_IF_ERROR(ExpectOp(")"));
    }
    out.push_back(std::move(s));
    return absl::OkStatus();
  }

  absl::Status ParseImport(Block& out) {
    auto s = NewStmt(StmtKind::kImport, Peek().line);
    ++pos_;  // import
    LTLCG_ASSIGN_OR_RETURN(s->name, DottedName());
    if (AcceptKeyword("as")) LTLCG_RETURN_IF_ERROR(ExpectName("a name after 'as'").status());
    while (AcceptOp(",")) LTLCG_RETURN_IF_ERROR(DottedName().status());
    out.push_back(std::move(s));
    return absl::OkStatus();
  }

  // `:` then either statements on the same line or NEWLINE INDENT statements DEDENT.
  absl::Status ParseBlock(Block& out, std::string_view owner, int owner_line) {
    LTLCG_RETURN_IF_ERROR(ExpectOp(":"));
    if (Peek().kind != TokenKind::kNewline) return ParseSimpleStatements(out);
    ++pos_;
    if (Peek().kind != TokenKind::kIndent) {
      return PyError("IndentationError", Peek().line,
                     Cat("expected an indented block after ", owner, " on line ", owner_line));
    }
    ++pos_;
    LTLCG_RETURN_IF_ERROR(Enter());
    while (Peek().kind != TokenKind::kDedent && Peek().kind != TokenKind::kEnd) {
      if (Peek().kind == TokenKind::kNewline) {
        ++pos_;
        continue;
      }
      if (Peek().kind == TokenKind::kIndent) {
        return PyError("IndentationError", Peek().line, "unexpected indent");
      }
      LTLCG_RETURN_IF_ERROR(ParseStatement(out));
    }
    Leave();
    if (Peek().kind == TokenKind::kDedent) ++pos_;
    return absl::OkStatus();
  }

  absl::Status ParseDef(Block& out) {
    auto s = NewStmt(StmtKind::kDef, Peek().line);
    ++pos_;  // def
    LTLCG_ASSIGN_OR_RETURN(s->name, ExpectName("a function name"));
    LTLCG_RETURN_IF_ERROR(ExpectOp("("));
    std::set<std::string> seen;
    while (!IsOp(")")) {
      if (IsOp("*") || IsOp("**")) {
        return PyError("SyntaxError", Peek().line, "*args and **kwargs are not supported");
      }
      if (IsOp("/")) {
        ++pos_;
      } else {
        Param p;
        LTLCG_ASSIGN_OR_RETURN(p.name, ExpectName("a parameter name"));
        if (!seen.insert(p.name).second) {
          return PyError("SyntaxError", s->line,
                         Cat("duplicate argument '", p.name, "' in function definition"));
        }
        if (AcceptOp(":")) LTLCG_RETURN_IF_ERROR(ParseTest().status());  // annotation: ignored
        if (AcceptOp("=")) {
          LTLCG_ASSIGN_OR_RETURN(p.default_value, ParseTest());
        } else if (!s->params.empty() && s->params.back().default_value) {
          return PyError("SyntaxError", s->line, "non-default argument follows default argument");
        }
        s->params.push_back(std::move(p));
      }
      if (!AcceptOp(",")) break;
    }
    LTLCG_RETURN_IF_ERROR(ExpectOp(")"));
    if (AcceptOp("->")) LTLCG_RETURN_IF_ERROR(ParseTest().status());  // return annotation
    LTLCG_RETURN_IF_ERROR(ParseBlock(s->body, "function definition", s->line));
    out.push_back(std::move(s));
    return absl::OkStatus();
  }

  absl::Status ParseIf(Block& out) {
    auto s = NewStmt(StmtKind::kIf, Peek().line);
    std::string owner = Cat("'", Peek().text, "' statement");
    ++pos_;  // if / elif
    LTLCG_ASSIGN_OR_RETURN(s->test, ParseNamedTest());
    LTLCG_RETURN_IF_ERROR(ParseBlock(s->body, owner, s->line));
    if (IsKeyword("elif")) {
      LTLCG_RETURN_IF_ERROR(Enter());
      LTLCG_RETURN_IF_ERROR(ParseIf(s->orelse));
      Leave();
    } else if (IsKeyword("else")) {
      int line = Peek().line;
      ++pos_;
      LTLCG_RETURN_IF_ERROR(ParseBlock(s->orelse, "'else' statement", line));
    }
    out.push_back(std::move(s));
    return absl::OkStatus();
  }

  absl::Status ParseFor(Block& out) {
    auto s = NewStmt(StmtKind::kFor, Peek().line);
    ++pos_;  // for
    LTLCG_ASSIGN_OR_RETURN(s->target, ParseTargetList());
    LTLCG_RETURN_IF_ERROR(CheckTarget(*s->target));
    if (!AcceptKeyword("in")) {
      return PyError("SyntaxError", Peek().line, "expected 'in'", DescribeFound());
    }
    LTLCG_ASSIGN_OR_RETURN(s->value, ParseTestList());
    LTLCG_RETURN_IF_ERROR(ParseBlock(s->body, "'for' statement", s->line));
    if (IsKeyword("else")) {
      return PyError("SyntaxError", Peek().line, "'for ... else' is not supported");
    }
    out.push_back(std::move(s));
    return absl::OkStatus();
  }

  // ---- expressions ----
  bool StartsExpression() const {
    const Token& t = Peek();
    switch (t.kind) {
      case TokenKind::kInt:
      case TokenKind::kString:
        return true;
      case TokenKind::kName:
        return !t.keyword || t.text == "True" || t.text == "False" || t.text == "None" ||
               t.text == "not" || t.text == "lambda" || t.text == "yield" || t.text == "await";
      case TokenKind::kOp:
        return t.text == "(" || t.text == "[" || t.text == "{" || t.text == "-" || t.text == "+" ||
               t.text == "~" || t.text == "*";
      default:
        return false;
    }
  }

  // test (',' test)* [','] -> a tuple when there is a comma; `*x` allowed as an item.
  absl::StatusOr<ExprPtr> ParseTestListStar() { return ParseSequence(true, false); }
  absl::StatusOr<ExprPtr> ParseTestList() { return ParseSequence(false, false); }
  absl::StatusOr<ExprPtr> ParseTargetList() { return ParseSequence(false, true); }

  absl::StatusOr<ExprPtr> ParseSequence(bool allow_star, bool targets) {
    const int line = Peek().line;
    auto item = [&]() -> absl::StatusOr<ExprPtr> {
      if (allow_star && IsOp("*")) {
        return PyError("SyntaxError", Peek().line, "starred expressions are not supported here");
      }
      return targets ? ParseBitOr() : ParseTest();
    };
    LTLCG_ASSIGN_OR_RETURN(ExprPtr first, item());
    if (!IsOp(",")) return first;
    auto tuple = NewExpr(ExprKind::kTuple, line);
    tuple->items.push_back(std::move(first));
    while (AcceptOp(",")) {
      if (!StartsExpression()) break;
      LTLCG_ASSIGN_OR_RETURN(ExprPtr next, item());
      tuple->items.push_back(std::move(next));
    }
    return Finish(std::move(tuple));
  }

  absl::StatusOr<ExprPtr> ParseNamedTest() {
    LTLCG_ASSIGN_OR_RETURN(ExprPtr e, ParseTest());
    if (IsOp(":=")) return PyError("SyntaxError", Peek().line, "':=' is not supported");
    return e;
  }

  absl::StatusOr<ExprPtr> ParseTest() {
    if (IsKeyword("lambda")) {
      return PyError("SyntaxError", Peek().line, "lambda is not supported",
                     "define a helper function with def");
    }
    if (IsKeyword("yield") || IsKeyword("await")) {
      return PyError("SyntaxError", Peek().line,
                     Cat("'", Peek().text, "' is not supported in this sandbox"));
    }
    LTLCG_RETURN_IF_ERROR(Enter());
    LTLCG_ASSIGN_OR_RETURN(ExprPtr e, ParseOr());
    if (IsKeyword("if")) {
      const int line = Peek().line;
      ++pos_;
      auto cond = NewExpr(ExprKind::kIfExp, line);
      LTLCG_ASSIGN_OR_RETURN(cond->b, ParseOr());
      if (!AcceptKeyword("else")) {
        return PyError("SyntaxError", Peek().line, "expected 'else' after 'if' expression",
                       DescribeFound());
      }
      LTLCG_ASSIGN_OR_RETURN(cond->c, ParseTest());
      cond->a = std::move(e);
      LTLCG_ASSIGN_OR_RETURN(e, Finish(std::move(cond)));
    }
    Leave();
    return e;
  }

  absl::StatusOr<ExprPtr> ParseOr() { return ParseBoolOp(false); }

  absl::StatusOr<ExprPtr> ParseBoolOp(bool is_and) {
    LTLCG_ASSIGN_OR_RETURN(ExprPtr first, is_and ? ParseNot() : ParseBoolOp(true));
    std::string_view kw = is_and ? "and" : "or";
    if (!IsKeyword(kw)) return first;
    auto op = NewExpr(ExprKind::kBoolOp, first->line);
    op->bool_and = is_and;
    op->items.push_back(std::move(first));
    while (AcceptKeyword(kw)) {
      LTLCG_ASSIGN_OR_RETURN(ExprPtr next, is_and ? ParseNot() : ParseBoolOp(true));
      op->items.push_back(std::move(next));
    }
    return Finish(std::move(op));
  }

  absl::StatusOr<ExprPtr> ParseNot() {
    if (!IsKeyword("not")) return ParseComparison();
    const int line = Peek().line;
    ++pos_;
    LTLCG_RETURN_IF_ERROR(Enter());
    auto e = NewExpr(ExprKind::kUnary, line);
    e->unary_op = UnaryOp::kNot;
    LTLCG_ASSIGN_OR_RETURN(e->a, ParseNot());
    Leave();
    return Finish(std::move(e));
  }

  std::optional<CompareOp> AcceptCompareOp() {
    static const std::vector<std::pair<std::string_view, CompareOp>> kOps = {
        {"==", CompareOp::kEq}, {"!=", CompareOp::kNe}, {"<", CompareOp::kLt},
        {"<=", CompareOp::kLe}, {">", CompareOp::kGt},  {">=", CompareOp::kGe}};
    for (const auto& [text, op] : kOps) {
      if (AcceptOp(text)) return op;
    }
    if (AcceptKeyword("in")) return CompareOp::kIn;
    if (IsKeyword("not") && IsKeyword("in", 1)) {
      pos_ += 2;
      return CompareOp::kNotIn;
    }
    if (AcceptKeyword("is")) return AcceptKeyword("not") ? CompareOp::kIsNot : CompareOp::kIs;
    return std::nullopt;
  }

  absl::StatusOr<ExprPtr> ParseComparison() {
    LTLCG_ASSIGN_OR_RETURN(ExprPtr first, ParseBitOr());
    std::optional<CompareOp> op = AcceptCompareOp();
    if (!op) return first;
    auto cmp = NewExpr(ExprKind::kCompare, first->line);
    cmp->items.push_back(std::move(first));
    while (op) {
      cmp->compare_ops.push_back(*op);
      LTLCG_ASSIGN_OR_RETURN(ExprPtr next, ParseBitOr());
      cmp->items.push_back(std::move(next));
      op = AcceptCompareOp();
    }
    return Finish(std::move(cmp));
  }

  // Left-associative binary levels, from loosest to tightest.
  struct Level {
    std::vector<std::pair<std::string_view, BinaryOp>> ops;
  };
  static const std::vector<Level>& Levels() {
    static const auto* levels = new std::vector<Level>{
        {{{"|", BinaryOp::kBitOr}}},
        {{{"^", BinaryOp::kBitXor}}},
        {{{"&", BinaryOp::kBitAnd}}},
        {{{"<<", BinaryOp::kLShift}, {">>", BinaryOp::kRShift}}},
        {{{"+", BinaryOp::kAdd}, {"-", BinaryOp::kSub}}},
        {{{"*", BinaryOp::kMul},
          {"/", BinaryOp::kDiv},
          {"//", BinaryOp::kFloorDiv},
          {"%", BinaryOp::kMod}}},
    };
    return *levels;
  }

  absl::StatusOr<ExprPtr> ParseBitOr() { return ParseLevel(0); }

  absl::StatusOr<ExprPtr> ParseLevel(std::size_t level) {
    if (level == Levels().size()) return ParseFactor();
    LTLCG_ASSIGN_OR_RETURN(ExprPtr left, ParseLevel(level + 1));
    while (true) {
      if (Peek().kind != TokenKind::kOp) return left;
      const BinaryOp* found = nullptr;
      for (const auto& [text, op] : Levels()[level].ops) {
        if (IsOp(text)) found = &op;
      }
      if (found == nullptr) return left;
      const int line = Peek().line;
      ++pos_;
      auto e = NewExpr(ExprKind::kBinary, line);
      e->binary_op = *found;
      e->a = std::move(left);
      LTLCG_ASSIGN_OR_RETURN(e->b, ParseLevel(level + 1));
      LTLCG_ASSIGN_OR_RETURN(left, Finish(std::move(e)));
    }
  }

  absl::StatusOr<ExprPtr> ParseFactor() {
    std::optional<UnaryOp> op;
    if (IsOp("-")) op = UnaryOp::kNeg;
    if (IsOp("+")) op = UnaryOp::kPos;
    if (IsOp("~")) op = UnaryOp::kInvert;
    if (!op) return ParsePower();
    const int line = Peek().line;
    ++pos_;
    LTLCG_RETURN_IF_ERROR(Enter());
    auto e = NewExpr(ExprKind::kUnary, line);
    e->unary_op = *op;
    LTLCG_ASSIGN_OR_RETURN(e->a, ParseFactor());
    Leave();
    return Finish(std::move(e));
  }

  absl::StatusOr<ExprPtr> ParsePower() {
    LTLCG_ASSIGN_OR_RETURN(ExprPtr base, ParsePrimary());
    if (!IsOp("**")) return base;
    const int line = Peek().line;
    ++pos_;
    LTLCG_RETURN_IF_ERROR(Enter());
    auto e = NewExpr(ExprKind::kBinary, line);
    e->binary_op = BinaryOp::kPow;
    e->a = std::move(base);
    LTLCG_ASSIGN_OR_RETURN(e->b, ParseFactor());
    Leave();
    return Finish(std::move(e));
  }

  absl::StatusOr<ExprPtr> ParsePrimary() {
    LTLCG_ASSIGN_OR_RETURN(ExprPtr e, ParseAtom());
    while (true) {
      if (IsOp("(")) {
        LTLCG_ASSIGN_OR_RETURN(e, ParseCall(std::move(e)));
      } else if (IsOp("[")) {
        LTLCG_ASSIGN_OR_RETURN(e, ParseSubscript(std::move(e)));
      } else if (IsOp(".")) {
        const int line = Peek().line;
        ++pos_;
        auto attr = NewExpr(ExprKind::kAttribute, line);
        LTLCG_ASSIGN_OR_RETURN(attr->text, ExpectName("an attribute name after '.'"));
        attr->a = std::move(e);
        LTLCG_ASSIGN_OR_RETURN(e, Finish(std::move(attr)));
      } else {
        return e;
      }
    }
  }

  absl::StatusOr<ExprPtr> ParseCall(ExprPtr callee) {
    auto call = NewExpr(ExprKind::kCall, callee->line);
    ++pos_;  // (
    LTLCG_RETURN_IF_ERROR(Enter());
    call->a = std::move(callee);
    while (!IsOp(")")) {
      if (IsOp("**")) {
        return PyError("SyntaxError", Peek().line, "'**' arguments are not supported");
      }
      if (IsOp("*")) {
        auto star = NewExpr(ExprKind::kStarred, Peek().line);
        ++pos_;
        LTLCG_ASSIGN_OR_RETURN(star->a, ParseTest());
        LTLCG_ASSIGN_OR_RETURN(star, Finish(std::move(star)));
        call->items.push_back(std::move(star));
      } else if (Peek().kind == TokenKind::kName && IsOp("=", 1) && !Peek().keyword) {
        Keyword k;
        k.name = Peek().text;
        pos_ += 2;
        for (const auto& other : call->keywords) {
          if (other.name == k.name) {
            return PyError("SyntaxError", Peek().line, Cat("keyword argument repeated: ", k.name));
          }
        }
        LTLCG_ASSIGN_OR_RETURN(k.value, ParseTest());
        call->keywords.push_back(std::move(k));
      } else {
        if (!call->keywords.empty()) {
          return PyError("SyntaxError", Peek().line,
                         "positional argument follows keyword argument");
        }
        LTLCG_ASSIGN_OR_RETURN(ExprPtr arg, ParseTest());
        if (IsKeyword("for")) {  // f(x for x in xs): a generator, evaluated as a list
          if (!call->items.empty()) {
            return PyError("SyntaxError", arg->line, "generator expression must be parenthesized");
          }
          LTLCG_ASSIGN_OR_RETURN(arg, ParseComprehension(std::move(arg)));
        }
        call->items.push_back(std::move(arg));
      }
      if (!AcceptOp(",")) break;
    }
    LTLCG_RETURN_IF_ERROR(ExpectOp(")"));
    Leave();
    return Finish(std::move(call));
  }

  absl::StatusOr<ExprPtr> ParseSubscript(ExprPtr container) {
    const int line = Peek().line;
    ++pos_;  // [
    LTLCG_RETURN_IF_ERROR(Enter());
    ExprPtr lower, upper, step;
    if (!IsOp(":")) {
      LTLCG_ASSIGN_OR_RETURN(lower, ParseTest());
    }
    ExprPtr result;
    if (AcceptOp(":")) {
      if (!IsOp(":") && !IsOp("]")) {
        LTLCG_ASSIGN_OR_RETURN(upper, ParseTest());
      }
      if (AcceptOp(":") && !IsOp("]")) {
        LTLCG_ASSIGN_OR_RETURN(step, ParseTest());
      }
      result = NewExpr(ExprKind::kSlice, line);
      result->b = std::move(lower);
      result->c = std::move(upper);
      result->d = std::move(step);
    } else {
      if (IsOp(",")) {
        return PyError("SyntaxError", line, "multiple indices in [] are not supported");
      }
      result = NewExpr(ExprKind::kSubscript, line);
      result->b = std::move(lower);
    }
    LTLCG_RETURN_IF_ERROR(ExpectOp("]"));
    Leave();
    result->a = std::move(container);
    return Finish(std::move(result));
  }

  // After the element of [elt for ...] or (elt for ...): the for/if clauses.
  absl::StatusOr<ExprPtr> ParseComprehension(ExprPtr element) {
    auto comp = NewExpr(ExprKind::kListComp, element->line);
    comp->a = std::move(element);
    while (AcceptKeyword("for")) {
      Comprehension g;
      LTLCG_ASSIGN_OR_RETURN(g.target, ParseTargetList());
      LTLCG_RETURN_IF_ERROR(CheckTarget(*g.target));
      if (!AcceptKeyword("in")) {
        return PyError("SyntaxError", Peek().line, "expected 'in'", DescribeFound());
      }
      LTLCG_ASSIGN_OR_RETURN(g.iter, ParseOr());
      while (AcceptKeyword("if")) {
        LTLCG_ASSIGN_OR_RETURN(ExprPtr cond, ParseOr());
        g.conditions.push_back(std::move(cond));
      }
      comp->generators.push_back(std::move(g));
      // Each clause is one level of evaluator recursion (see CompLoop).
      if (static_cast<int>(comp->generators.size()) > limits_.max_nesting / 4) {
        return LimitError("RecursionError", comp->line,
                          "too many 'for' clauses in one comprehension");
      }
    }
    return Finish(std::move(comp));
  }

  absl::StatusOr<ExprPtr> ParseAtom() {
    const Token& t = Peek();
    const int line = t.line;
    switch (t.kind) {
      case TokenKind::kInt: {
        auto e = NewExpr(ExprKind::kInt, line);
        e->int_value = t.int_value;
        ++pos_;
        return e;
      }
      case TokenKind::kString:
        return ParseStrings();
      case TokenKind::kName: {
        if (t.text == "True" || t.text == "False") {
          auto e = NewExpr(ExprKind::kBool, line);
          e->int_value = t.text == "True";
          ++pos_;
          return e;
        }
        if (t.text == "None") {
          ++pos_;
          return NewExpr(ExprKind::kNone, line);
        }
        if (t.text == "lambda") {
          return PyError("SyntaxError", line, "lambda is not supported",
                         "define a helper function with def");
        }
        if (t.keyword) return Unexpected();
        auto e = NewExpr(ExprKind::kName, line);
        e->text = t.text;
        ++pos_;
        return e;
      }
      case TokenKind::kOp:
        if (t.text == "(" || t.text == "[") return ParseBracketed(t.text == "[");
        if (t.text == "{") {
          return PyError("SyntaxError", line, "dict and set literals are not supported",
                         "use lists, or separate variables");
        }
        return Unexpected();
      default:
        return Unexpected();
    }
  }

  absl::StatusOr<ExprPtr> ParseBracketed(bool is_list) {
    const int line = Peek().line;
    const std::string_view close = is_list ? "]" : ")";
    ++pos_;
    LTLCG_RETURN_IF_ERROR(Enter());
    auto seq = NewExpr(is_list ? ExprKind::kList : ExprKind::kTuple, line);
    bool comma = false;
    while (!IsOp(close)) {
      if (IsOp("*")) {
        return PyError("SyntaxError", Peek().line, "starred expressions are not supported here");
      }
      LTLCG_ASSIGN_OR_RETURN(ExprPtr item, ParseTest());
      if (seq->items.empty() && IsKeyword("for")) {
        LTLCG_ASSIGN_OR_RETURN(item, ParseComprehension(std::move(item)));
        LTLCG_RETURN_IF_ERROR(ExpectOp(close));
        Leave();
        return item;
      }
      seq->items.push_back(std::move(item));
      if (!AcceptOp(",")) break;
      comma = true;
    }
    LTLCG_RETURN_IF_ERROR(ExpectOp(close));
    Leave();
    if (!is_list && seq->items.size() == 1 && !comma) return std::move(seq->items[0]);
    return Finish(std::move(seq));
  }

  // Adjacent literals concatenate; any f-string among them makes the whole an f-string.
  absl::StatusOr<ExprPtr> ParseStrings() {
    const int line = Peek().line;
    std::vector<FStringPart> parts;
    bool any_f = false;
    std::size_t total = 0;
    while (Peek().kind == TokenKind::kString) {
      const Token& t = Peek();
      ++pos_;
      total += t.text.size();
      if (total > limits_.max_string_length) {
        return LimitError(
            "MemoryError", line,
            Cat("string literal longer than ", limits_.max_string_length, " characters"));
      }
      if (!t.fstring) {
        FStringPart p;
        p.literal = t.text;
        parts.push_back(std::move(p));
        continue;
      }
      any_f = true;
      LTLCG_RETURN_IF_ERROR(SplitFString(t, parts));
    }
    if (!any_f) {
      auto e = NewExpr(ExprKind::kStr, line);
      for (auto& p : parts) e->text += p.literal;
      return e;
    }
    auto e = NewExpr(ExprKind::kFString, line);
    e->parts = std::move(parts);
    return Finish(std::move(e));
  }

  absl::Status SplitFString(const Token& t, std::vector<FStringPart>& parts) {
    const std::string_view body = t.text;
    std::string literal;
    auto flush = [&]() -> absl::Status {
      if (literal.empty()) return absl::OkStatus();
      FStringPart p;
      if (t.raw) {
        p.literal = std::move(literal);
      } else {
        LTLCG_ASSIGN_OR_RETURN(p.literal, DecodeEscapes(literal, t.line));
      }
      literal.clear();
      parts.push_back(std::move(p));
      return absl::OkStatus();
    };
    std::size_t i = 0;
    while (i < body.size()) {
      char c = body[i];
      if (c == '}') {
        if (i + 1 < body.size() && body[i + 1] == '}') {
          literal += '}';
          i += 2;
          continue;
        }
        return PyError("SyntaxError", t.line, "f-string: single '}' is not allowed");
      }
      if (c != '{') {
        literal += c;
        ++i;
        continue;
      }
      if (i + 1 < body.size() && body[i + 1] == '{') {
        literal += '{';
        i += 2;
        continue;
      }
      // A replacement field: find where its expression ends (outside brackets and quotes).
      std::size_t j = i + 1;
      int nesting = 0;
      char quote = 0;
      for (; j < body.size(); ++j) {
        char d = body[j];
        if (quote) {
          if (d == quote) quote = 0;
          continue;
        }
        if (d == '\'' || d == '"') {
          quote = d;
        } else if (d == '(' || d == '[' || d == '{') {
          ++nesting;
        } else if (d == ')' || d == ']' || (d == '}' && nesting > 0)) {
          --nesting;
        } else if (nesting == 0 && (d == '}' || d == ':' ||
                                    (d == '!' && j + 1 < body.size() && body[j + 1] != '='))) {
          break;
        }
      }
      if (j >= body.size()) return PyError("SyntaxError", t.line, "f-string: expecting '}'");
      std::string_view source = body.substr(i + 1, j - i - 1);
      if (source.find_first_not_of(" \t\n") == std::string_view::npos) {
        return PyError("SyntaxError", t.line, "f-string: empty expression not allowed");
      }
      FStringPart field;
      if (body[j] == '!') {
        char conv = j + 1 < body.size() ? body[j + 1] : 0;
        if (conv != 'r' && conv != 's' && conv != 'a') {
          return PyError("SyntaxError", t.line,
                         "f-string: invalid conversion character: expected 's', 'r', or 'a'");
        }
        field.conversion = conv == 's' ? 's' : 'r';
        j += 2;
      }
      if (j < body.size() && body[j] == ':') {
        std::size_t end = body.find('}', j);
        if (end == std::string_view::npos) {
          return PyError("SyntaxError", t.line, "f-string: expecting '}'");
        }
        if (end != j + 1) {
          return PyError("SyntaxError", t.line,
                         "format specifications in f-strings are not supported");
        }
        j = end;
      }
      if (j >= body.size() || body[j] != '}') {
        return PyError("SyntaxError", t.line, "f-string: expecting '}'");
      }
      LTLCG_RETURN_IF_ERROR(flush());
      LTLCG_ASSIGN_OR_RETURN(std::vector<Token> tokens,
                             Tokenize(source, limits_, t.line, /*expression_only=*/true));
      Parser sub(std::move(tokens), limits_, depth_ + 1);
      LTLCG_ASSIGN_OR_RETURN(field.expr, sub.ParseWholeExpression());
      parts.push_back(std::move(field));
      i = j + 1;
    }
    return flush();
  }

  std::vector<Token> tokens_;
  const SandboxLimits& limits_;
  int depth_;
  std::size_t pos_ = 0;
};

}  // namespace

absl::StatusOr<Module> ParseModule(std::string_view code, const SandboxLimits& limits) {
  LTLCG_ASSIGN_OR_RETURN(std::vector<Token> tokens, Tokenize(code, limits));
  return Parser(std::move(tokens), limits, 0).ParseFile();
}

}  // namespace ltlcg::codegen
