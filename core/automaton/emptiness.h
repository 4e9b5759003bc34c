// Emptiness check of a generalised Büchi automaton (ltl_to_gba.h) with a counterexample.
//
// Tarjan's SCC algorithm (iterative, so deep automata do not exhaust the C stack) over the
// states reachable from the initial state; an SCC is accepting iff it has an internal edge and,
// for every acceptance set, an internal edge in that set. The language is non-empty iff some
// SCC is accepting. The counterexample is a lasso: a shortest path (BFS) from the initial state
// into the SCC, then a cycle inside the SCC that greedily walks (BFS) to an edge of each
// acceptance set not covered yet and back to where it entered.
//
// Complexity: O((S + E) * K) for S states, E edges and K acceptance sets.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "core/automaton/ltl_to_gba.h"
#include "core/util/cancel.h"

namespace ltlcg::automaton {

struct AcceptingLasso {
  // Edges as (source state, index into gba.edges[source]); prefix ends where cycle begins.
  std::vector<std::pair<std::int32_t, std::int32_t>> prefix, cycle;
};

// nullopt iff the automaton accepts no infinite word.
absl::StatusOr<std::optional<AcceptingLasso>> FindAcceptingLasso(
    const Gba& gba, const CancelToken* cancel = nullptr);

}  // namespace ltlcg::automaton
