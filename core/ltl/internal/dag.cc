#include "core/ltl/internal/dag.h"

#include <algorithm>

#include "absl/container/flat_hash_set.h"

namespace ltlcg::ltl::internal {

Dag CollectDag(const Formula& root) {
  Dag dag;
  absl::flat_hash_set<std::uint64_t> seen;
  std::vector<const Formula*> stack{&root};
  while (!stack.empty()) {
    const Formula* f = stack.back();
    stack.pop_back();
    if (!seen.insert(f->id()).second) continue;
    dag.nodes.push_back(*f);
    for (const Formula& c : f->children()) stack.push_back(&c);
  }
  std::stable_sort(dag.nodes.begin(), dag.nodes.end(),
                   [](const Formula& a, const Formula& b) { return a.depth() < b.depth(); });
  dag.index.reserve(dag.nodes.size());
  for (std::size_t i = 0; i < dag.nodes.size(); ++i) dag.index.emplace(dag.nodes[i].id(), i);
  return dag;
}

}  // namespace ltlcg::ltl::internal
