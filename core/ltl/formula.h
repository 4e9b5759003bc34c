// Immutable, hash-consed LTL formulas.
//
// A Formula is a cheap handle (one shared pointer) to an interned node: two formulas are
// structurally equal iff their handles are equal, so equality, hashing and use as a map key
// are O(1). Nodes are reference counted and leave the intern table when the last handle goes,
// so a long-running server does not accumulate every formula it has ever seen.
//
// The constructors apply only rewrites that never change meaning and that every LTL tool
// applies on construction (Spot does the same): n-ary & and | are flattened, duplicate
// operands dropped (first occurrence kept, so user order survives), and true/false absorbed.
// Everything else (negation normal form, further simplification) lives in simplify.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ltlcg::ltl {

enum class Op : std::uint8_t {
  kTrue,
  kFalse,
  kAp,         // atomic proposition
  kNot,        // ! f
  kNext,       // X f
  kFinally,    // F f
  kGlobally,   // G f
  kAnd,        // f1 & f2 & ... (n-ary, n >= 2)
  kOr,         // f1 | f2 | ... (n-ary, n >= 2)
  kImplies,    // f -> g
  kEquiv,      // f <-> g
  kUntil,      // f U g   (strong until)
  kRelease,    // f R g   (dual of U)
  kWeakUntil,  // f W g   (= (f U g) | G f)
};

// Printable operator name, e.g. "U", "&", "ap".
std::string_view OpName(Op op);
bool IsUnary(Op op);   // ! X F G
bool IsBinary(Op op);  // -> <-> U R W
bool IsNary(Op op);    // & |
bool IsTemporal(Op op);

struct Node;

class Formula {
 public:
  // Default: `false` is not a good default; a default Formula is `true` (the empty task).
  Formula();

  static Formula True();
  static Formula False();
  static Formula Constant(bool value);
  static Formula Ap(std::string_view name);
  static Formula Not(Formula f);
  static Formula Next(Formula f);
  static Formula Finally(Formula f);
  static Formula Globally(Formula f);
  static Formula And(std::vector<Formula> operands);
  static Formula Or(std::vector<Formula> operands);
  static Formula And(Formula a, Formula b) { return And(std::vector<Formula>{a, b}); }
  static Formula Or(Formula a, Formula b) { return Or(std::vector<Formula>{a, b}); }
  static Formula Implies(Formula a, Formula b);
  static Formula Equiv(Formula a, Formula b);
  static Formula Until(Formula a, Formula b);
  static Formula Release(Formula a, Formula b);
  static Formula WeakUntil(Formula a, Formula b);
  // Builds op over operands with the arity checked by the caller (parsers use this).
  static Formula Make(Op op, std::vector<Formula> operands);

  Op op() const;
  bool is_true() const { return op() == Op::kTrue; }
  bool is_false() const { return op() == Op::kFalse; }
  bool is_constant() const { return is_true() || is_false(); }
  bool is_ap() const { return op() == Op::kAp; }
  // Proposition name; empty unless is_ap().
  const std::string& ap_name() const;
  std::span<const Formula> children() const;
  std::size_t num_children() const { return children().size(); }
  const Formula& child(std::size_t i) const { return children()[i]; }

  // Number of nodes of the formula as a tree (shared subformulas counted each time),
  // saturating at UINT32_MAX. Precomputed: O(1).
  std::uint32_t tree_size() const;
  // Height of the tree (an AP or constant has depth 1). Precomputed: O(1).
  std::uint32_t depth() const;
  // Structural hash, stable across runs and processes (does not depend on addresses).
  std::uint64_t hash() const;
  // Unique id of the interned node while it lives; useful for dense tables.
  std::uint64_t id() const;

  // Distinct propositions in first-occurrence order (left to right).
  std::vector<std::string> Propositions() const;

  // Spot-style infix, minimal parentheses, re-parsable by ParseFormula (printer.h).
  std::string ToString() const;

  friend bool operator==(const Formula& a, const Formula& b) { return a.node_ == b.node_; }
  friend bool operator!=(const Formula& a, const Formula& b) { return a.node_ != b.node_; }
  // Deterministic total order (structural, independent of addresses and history).
  friend bool operator<(const Formula& a, const Formula& b);

  template <typename H>
  friend H AbslHashValue(H h, const Formula& f) {
    return H::combine(std::move(h), f.hash());
  }

 private:
  explicit Formula(std::shared_ptr<const Node> node) : node_(std::move(node)) {}
  static Formula Intern(Op op, std::string_view name, std::vector<Formula> children);
  std::shared_ptr<const Node> node_;
};

struct FormulaHash {
  std::size_t operator()(const Formula& f) const { return static_cast<std::size_t>(f.hash()); }
};

// Number of live interned nodes (for tests and metrics).
std::size_t LiveFormulaNodes();

}  // namespace ltlcg::ltl
