// Distinct subformulas of a formula, children before parents, found without recursion.
// Used by the bottom-up algorithms (lasso evaluation, NNF, simplification).
#pragma once

#include <cstdint>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "core/ltl/formula.h"

namespace ltlcg::ltl::internal {

struct Dag {
  std::vector<Formula> nodes;                             // children before parents
  absl::flat_hash_map<std::uint64_t, std::size_t> index;  // Formula::id() -> position in nodes
  std::size_t IndexOf(const Formula& f) const { return index.at(f.id()); }
};

// O(|DAG| log |DAG|): collect the distinct nodes, then order them by depth (a child is
// always strictly shallower than its parent).
Dag CollectDag(const Formula& root);

}  // namespace ltlcg::ltl::internal
