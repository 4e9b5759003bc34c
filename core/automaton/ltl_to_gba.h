// Translation of LTL (over infinite words) to a transition-based generalised Büchi automaton,
// by the tableau construction of Gerth, Peled, Vardi and Wolper with Couvreur-style
// transition acceptance.
//
// The formula is put in negation normal form (ltl::ToNnf). A state is a set of NNF formulas
// that must all hold from now on (the initial state is {NNF(f)}). Its outgoing edges are the
// terms of its one-step expansion: every formula is unfolded (f U g = g | (f & X(f U g)),
// f R g = g & (f | X(f R g)), F, G and W likewise) until only literals and X-obligations are
// left; a term is a consistent set of literals (the edge label), the set of X-obligations (the
// target state) and the eventualities (F g, f U g) it postponed. Acceptance set i holds the
// edges that do not postpone eventuality i; a run is accepting iff it visits every set
// infinitely often, i.e. no eventuality is postponed forever.
//
// Complexity: at most 2^|closure| states, each with up to 2^|closure| edges; in practice far
// fewer. BuchiLimits turns blow-ups into RESOURCE_EXHAUSTED. Thread-safe (no shared state).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/ltl/formula.h"
#include "core/util/cancel.h"

namespace ltlcg::automaton {

struct BuchiLimits {
  // Tree size of the input formula.
  std::uint32_t max_formula_size = 4096;
  std::int32_t max_states = 100000;
  std::int64_t max_edges = 2000000;
};

struct Gba {
  struct Edge {
    std::int32_t dst = 0;
    // Label: a conjunction of literals over `propositions` (indices), sorted; both empty = true.
    std::vector<std::int32_t> positive, negative;
    // Indices into `eventualities` postponed by this edge (sorted).
    std::vector<std::int32_t> postponed;
  };

  std::vector<std::string> propositions;
  // The F / U subformulas of the NNF; acceptance set i = edges that do not postpone entry i.
  std::vector<ltl::Formula> eventualities;
  // states[q]: the NNF formulas state q must satisfy (sorted by ltl::operator<).
  std::vector<std::vector<ltl::Formula>> states;
  std::vector<std::vector<Edge>> edges;  // edges[q]: out-edges of q
  std::int32_t initial = 0;

  std::int32_t num_states() const { return static_cast<std::int32_t>(states.size()); }
  std::int32_t num_acceptance_sets() const {
    return static_cast<std::int32_t>(eventualities.size());
  }
};

absl::StatusOr<Gba> TranslateToGba(const ltl::Formula& formula, const BuchiLimits& limits = {},
                                   const CancelToken* cancel = nullptr);

}  // namespace ltlcg::automaton
