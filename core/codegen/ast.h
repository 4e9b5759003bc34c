// Syntax tree of the sandbox's Python subset. Nodes are "fat" structs (one per expression and
// per statement, fields used by kind) because the evaluator switches on the kind anyway and
// the subset is small; every node keeps the line it starts on for error messages.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ltlcg::codegen {

struct Expr;
struct Stmt;
using ExprPtr = std::unique_ptr<Expr>;
using StmtPtr = std::unique_ptr<Stmt>;
using Block = std::vector<StmtPtr>;

enum class ExprKind : std::uint8_t {
  kName,     // name
  kInt,      // int_value
  kStr,      // text
  kFString,  // parts (alternating literal text and replacement fields)
  kBool,     // int_value 0/1
  kNone,
  kList,       // items
  kTuple,      // items
  kListComp,   // a = element, generators
  kUnary,      // unary_op a
  kBinary,     // a binary_op b
  kBoolOp,     // items joined by `and` (bool_and) or `or`
  kCompare,    // items[0] compare_ops[0] items[1] ...
  kIfExp,      // a if b else c
  kCall,       // a(items..., keywords)
  kSubscript,  // a[b]
  kSlice,      // a[b:c:d] (each of b, c, d may be null)
  kAttribute,  // a.text
  kStarred,    // *a (only as a call argument)
};

enum class UnaryOp : std::uint8_t { kNeg, kPos, kNot, kInvert };
enum class BinaryOp : std::uint8_t {
  kAdd,
  kSub,
  kMul,
  kDiv,
  kFloorDiv,
  kMod,
  kPow,
  kBitOr,
  kBitAnd,
  kBitXor,
  kLShift,
  kRShift,
};
enum class CompareOp : std::uint8_t { kEq, kNe, kLt, kLe, kGt, kGe, kIn, kNotIn, kIs, kIsNot };

struct Comprehension {
  ExprPtr target;
  ExprPtr iter;
  std::vector<ExprPtr> conditions;
};

struct FStringPart {
  std::string literal;  // used when expr is null
  ExprPtr expr;
  char conversion = 0;  // 'r', 's' or 0
};

struct Keyword {
  std::string name;
  ExprPtr value;
};

struct Expr {
  ExprKind kind;
  int line = 0;
  int height = 1;  // of the tree below (and including) this node
  std::string text;
  std::int64_t int_value = 0;
  UnaryOp unary_op = UnaryOp::kNeg;
  BinaryOp binary_op = BinaryOp::kAdd;
  bool bool_and = false;
  ExprPtr a, b, c, d;
  std::vector<ExprPtr> items;
  std::vector<CompareOp> compare_ops;
  std::vector<Keyword> keywords;
  std::vector<Comprehension> generators;
  std::vector<FStringPart> parts;
};

enum class StmtKind : std::uint8_t {
  kExpr,       // value
  kAssign,     // targets = value (a = b = value)
  kAugAssign,  // target binary_op= value
  kReturn,     // value (may be null)
  kIf,         // test: body else orelse (elif is a nested kIf in orelse)
  kFor,        // for target in value: body
  kDef,        // def name(params): body
  kPass,
  kBreak,
  kContinue,
  kImportFrom,  // from module import names (as aliases)
  kImport,      // import module
};

struct Param {
  std::string name;
  ExprPtr default_value;  // null: required
};

struct ImportName {
  std::string name;
  std::string alias;
};

struct Stmt {
  StmtKind kind;
  int line = 0;
  std::string name;  // def name, import module
  std::vector<ExprPtr> targets;
  ExprPtr target;
  ExprPtr value;
  ExprPtr test;
  BinaryOp binary_op = BinaryOp::kAdd;
  Block body;
  Block orelse;
  std::vector<Param> params;
  std::vector<ImportName> names;
  bool import_star = false;
};

struct Module {
  Block body;
};

}  // namespace ltlcg::codegen
