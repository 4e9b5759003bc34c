// Interning: the table is sharded by structural hash so that concurrent translations and plans
// in the server rarely contend. A node removes itself from its shard when its last handle dies;
// the node itself is deleted outside the lock, because deleting it releases its children, whose
// own deleters take shard locks.
#include "core/ltl/formula.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <limits>
#include <mutex>

#include "absl/container/flat_hash_map.h"
#include "absl/container/flat_hash_set.h"
#include "absl/container/inlined_vector.h"

namespace ltlcg::ltl {

struct Node {
  Op op;
  std::string name;
  std::vector<Formula> children;
  std::uint64_t hash = 0;
  std::uint64_t id = 0;
  std::uint32_t tree_size = 1;
  std::uint32_t depth = 1;
  std::weak_ptr<const Node> self;
  mutable const Node* next_pending = nullptr;  // deferred-deletion list, see ReleaseNode
};

namespace {

constexpr std::uint64_t Mix(std::uint64_t x) {
  // splitmix64 finaliser: cheap and well distributed, and stable across processes.
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t HashString(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

struct Shard {
  std::mutex mu;
  // Hash collisions are rare, so a bucket holds its single node inline (no allocation).
  absl::flat_hash_map<std::uint64_t, absl::InlinedVector<const Node*, 1>> buckets;
};

constexpr std::size_t kShards = 16;
std::array<Shard, kShards>& Shards() {
  static auto* shards = new std::array<Shard, kShards>();  // never destroyed: see file comment
  return *shards;
}
std::atomic<std::uint64_t> next_id{1};
std::atomic<std::size_t> live_nodes{0};

bool SameKey(const Node& n, Op op, std::string_view name, const std::vector<Formula>& children) {
  return n.op == op && n.name == name && n.children == children;
}

// Deleting a node drops its children's handles, which may delete them in turn. Done
// naively that recursion is as deep as the formula; instead, a release that happens while
// this thread is already deleting a node is queued (an intrusive list through
// Node::next_pending) and the outermost release drains the queue, so destroying a formula
// of any depth uses constant stack. Both thread-locals are trivially destructible, so
// formulas released during static destruction are safe too.
thread_local bool releasing = false;
thread_local const Node* pending_deletes = nullptr;

void ReleaseNode(const Node* node) {
  Shard& shard = Shards()[node->hash % kShards];
  {
    std::lock_guard<std::mutex> lock(shard.mu);
    auto it = shard.buckets.find(node->hash);
    if (it != shard.buckets.end()) {
      auto& v = it->second;
      v.erase(std::remove(v.begin(), v.end(), node), v.end());
      if (v.empty()) shard.buckets.erase(it);
    }
  }
  live_nodes.fetch_sub(1, std::memory_order_relaxed);
  if (releasing) {
    node->next_pending = pending_deletes;
    pending_deletes = node;
    return;
  }
  releasing = true;
  delete node;
  while (pending_deletes != nullptr) {
    const Node* next = pending_deletes;
    pending_deletes = next->next_pending;
    delete next;
  }
  releasing = false;
}

std::uint32_t SaturatingAdd(std::uint32_t a, std::uint32_t b) {
  std::uint64_t s = static_cast<std::uint64_t>(a) + b;
  return s > std::numeric_limits<std::uint32_t>::max() ? std::numeric_limits<std::uint32_t>::max()
                                                       : static_cast<std::uint32_t>(s);
}

}  // namespace

std::string_view OpName(Op op) {
  switch (op) {
    case Op::kTrue:
      return "true";
    case Op::kFalse:
      return "false";
    case Op::kAp:
      return "ap";
    case Op::kNot:
      return "!";
    case Op::kNext:
      return "X";
    case Op::kFinally:
      return "F";
    case Op::kGlobally:
      return "G";
    case Op::kAnd:
      return "&";
    case Op::kOr:
      return "|";
    case Op::kImplies:
      return "->";
    case Op::kEquiv:
      return "<->";
    case Op::kUntil:
      return "U";
    case Op::kRelease:
      return "R";
    case Op::kWeakUntil:
      return "W";
  }
  return "?";
}

bool IsUnary(Op op) {
  return op == Op::kNot || op == Op::kNext || op == Op::kFinally || op == Op::kGlobally;
}
bool IsBinary(Op op) {
  return op == Op::kImplies || op == Op::kEquiv || op == Op::kUntil || op == Op::kRelease ||
         op == Op::kWeakUntil;
}
bool IsNary(Op op) { return op == Op::kAnd || op == Op::kOr; }
bool IsTemporal(Op op) {
  return op == Op::kNext || op == Op::kFinally || op == Op::kGlobally || op == Op::kUntil ||
         op == Op::kRelease || op == Op::kWeakUntil;
}

Formula Formula::Intern(Op op, std::string_view name, std::vector<Formula> children) {
  std::uint64_t h = Mix(static_cast<std::uint64_t>(op) + 1);
  if (op == Op::kAp) h = Mix(h ^ HashString(name));
  for (const Formula& c : children) h = Mix(h ^ (c.hash() + 0x632be59bd9b4e019ULL));

  Shard& shard = Shards()[h % kShards];
  std::lock_guard<std::mutex> lock(shard.mu);
  auto& bucket = shard.buckets[h];
  for (const Node* n : bucket) {
    if (!SameKey(*n, op, name, children)) continue;
    // A node whose count just reached zero is still listed until its deleter runs; it can
    // not be revived, so a fresh node takes its place.
    if (auto alive = n->self.lock()) return Formula(std::move(alive));
  }
  auto* node = new Node();
  node->op = op;
  node->name = std::string(name);
  node->children = std::move(children);
  node->hash = h;
  node->id = next_id.fetch_add(1, std::memory_order_relaxed);
  for (const Formula& c : node->children) {
    node->tree_size = SaturatingAdd(node->tree_size, c.tree_size());
    node->depth = std::max(node->depth, c.depth() + 1);
  }
  std::shared_ptr<const Node> ptr(node, ReleaseNode);
  node->self = ptr;
  bucket.push_back(node);
  live_nodes.fetch_add(1, std::memory_order_relaxed);
  return Formula(std::move(ptr));
}

Formula::Formula() : Formula(True()) {}

Formula Formula::True() {
  static const Formula* t = new Formula(Intern(Op::kTrue, "", {}));
  return *t;
}
Formula Formula::False() {
  static const Formula* f = new Formula(Intern(Op::kFalse, "", {}));
  return *f;
}
Formula Formula::Constant(bool value) { return value ? True() : False(); }
Formula Formula::Ap(std::string_view name) { return Intern(Op::kAp, name, {}); }

Formula Formula::Not(Formula f) {
  if (f.is_true()) return False();
  if (f.is_false()) return True();
  if (f.op() == Op::kNot) return f.child(0);
  return Intern(Op::kNot, "", {std::move(f)});
}

Formula Formula::Next(Formula f) {
  if (f.is_constant()) return f;
  return Intern(Op::kNext, "", {std::move(f)});
}
Formula Formula::Finally(Formula f) {
  if (f.is_constant()) return f;
  return Intern(Op::kFinally, "", {std::move(f)});
}
Formula Formula::Globally(Formula f) {
  if (f.is_constant()) return f;
  return Intern(Op::kGlobally, "", {std::move(f)});
}

namespace {
// Shared body of And/Or: `unit` is the neutral constant, `zero` the absorbing one.
std::vector<Formula> FlattenOperands(Op op, std::vector<Formula> operands, bool* absorbed) {
  std::vector<Formula> flat;
  flat.reserve(operands.size());
  // Duplicates are found by a linear scan while the operand list is short (the common
  // case, and no allocation), by a hash set once it is long.
  constexpr std::size_t kLinearScan = 16;
  absl::flat_hash_set<std::uint64_t> seen;
  const Op zero = op == Op::kAnd ? Op::kFalse : Op::kTrue;
  const Op unit = op == Op::kAnd ? Op::kTrue : Op::kFalse;
  auto add = [&](const Formula& f) {
    if (f.op() == zero) *absorbed = true;
    if (f.op() == unit) return;
    if (flat.size() < kLinearScan) {
      if (std::find(flat.begin(), flat.end(), f) == flat.end()) flat.push_back(f);
      return;
    }
    if (seen.empty()) {
      for (const Formula& g : flat) seen.insert(g.id());
    }
    if (seen.insert(f.id()).second) flat.push_back(f);
  };
  for (Formula& f : operands) {
    if (f.op() == op) {
      for (const Formula& c : f.children()) add(c);
    } else {
      add(f);
    }
  }
  return flat;
}
}  // namespace

Formula Formula::And(std::vector<Formula> operands) {
  bool absorbed = false;
  auto flat = FlattenOperands(Op::kAnd, std::move(operands), &absorbed);
  if (absorbed) return False();
  if (flat.empty()) return True();
  if (flat.size() == 1) return flat[0];
  return Intern(Op::kAnd, "", std::move(flat));
}

Formula Formula::Or(std::vector<Formula> operands) {
  bool absorbed = false;
  auto flat = FlattenOperands(Op::kOr, std::move(operands), &absorbed);
  if (absorbed) return True();
  if (flat.empty()) return False();
  if (flat.size() == 1) return flat[0];
  return Intern(Op::kOr, "", std::move(flat));
}

Formula Formula::Implies(Formula a, Formula b) {
  if (a.is_true()) return b;
  if (a.is_false() || b.is_true()) return True();
  if (b.is_false()) return Not(a);
  if (a == b) return True();
  return Intern(Op::kImplies, "", {std::move(a), std::move(b)});
}

Formula Formula::Equiv(Formula a, Formula b) {
  if (a == b) return True();
  if (a.is_true()) return b;
  if (b.is_true()) return a;
  if (a.is_false()) return Not(b);
  if (b.is_false()) return Not(a);
  return Intern(Op::kEquiv, "", {std::move(a), std::move(b)});
}

Formula Formula::Until(Formula a, Formula b) {
  if (b.is_constant() || a.is_false()) return b;
  if (a == b) return b;
  return Intern(Op::kUntil, "", {std::move(a), std::move(b)});
}

Formula Formula::Release(Formula a, Formula b) {
  if (b.is_constant() || a.is_true()) return b;
  if (a == b) return b;
  return Intern(Op::kRelease, "", {std::move(a), std::move(b)});
}

Formula Formula::WeakUntil(Formula a, Formula b) {
  if (b.is_true() || a.is_false()) return b;
  if (a == b) return b;
  return Intern(Op::kWeakUntil, "", {std::move(a), std::move(b)});
}

Formula Formula::Make(Op op, std::vector<Formula> operands) {
  switch (op) {
    case Op::kTrue:
      return True();
    case Op::kFalse:
      return False();
    case Op::kAp:
      return True();  // APs are built with Ap(name); Make has no name
    case Op::kNot:
      return Not(operands.at(0));
    case Op::kNext:
      return Next(operands.at(0));
    case Op::kFinally:
      return Finally(operands.at(0));
    case Op::kGlobally:
      return Globally(operands.at(0));
    case Op::kAnd:
      return And(std::move(operands));
    case Op::kOr:
      return Or(std::move(operands));
    case Op::kImplies:
      return Implies(operands.at(0), operands.at(1));
    case Op::kEquiv:
      return Equiv(operands.at(0), operands.at(1));
    case Op::kUntil:
      return Until(operands.at(0), operands.at(1));
    case Op::kRelease:
      return Release(operands.at(0), operands.at(1));
    case Op::kWeakUntil:
      return WeakUntil(operands.at(0), operands.at(1));
  }
  return True();
}

Op Formula::op() const { return node_->op; }
const std::string& Formula::ap_name() const { return node_->name; }
std::span<const Formula> Formula::children() const { return node_->children; }
std::uint32_t Formula::tree_size() const { return node_->tree_size; }
std::uint32_t Formula::depth() const { return node_->depth; }
std::uint64_t Formula::hash() const { return node_->hash; }
std::uint64_t Formula::id() const { return node_->id; }

std::vector<std::string> Formula::Propositions() const {
  std::vector<std::string> out;
  absl::flat_hash_set<std::uint64_t> visited;
  absl::flat_hash_set<std::string> names;
  // Iterative pre-order walk: formulas may be deep, and shared subformulas are visited once.
  std::vector<const Formula*> stack{this};
  while (!stack.empty()) {
    const Formula* f = stack.back();
    stack.pop_back();
    if (!visited.insert(f->id()).second) continue;
    if (f->is_ap() && names.insert(f->ap_name()).second) out.push_back(f->ap_name());
    auto kids = f->children();
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back(&*it);
  }
  return out;
}

bool operator<(const Formula& a, const Formula& b) {
  // Lexicographic on (op, name, children); descends only into the first differing child,
  // so a loop instead of recursion.
  const Formula* x = &a;
  const Formula* y = &b;
  for (;;) {
    if (*x == *y) return false;
    if (x->op() != y->op()) return x->op() < y->op();
    if (x->is_ap()) return x->ap_name() < y->ap_name();
    auto cx = x->children(), cy = y->children();
    std::size_t i = 0;
    while (i < cx.size() && i < cy.size() && cx[i] == cy[i]) ++i;
    if (i == cx.size() || i == cy.size()) return cx.size() < cy.size();
    x = &cx[i];
    y = &cy[i];
  }
}

std::size_t LiveFormulaNodes() { return live_nodes.load(std::memory_order_relaxed); }

}  // namespace ltlcg::ltl
