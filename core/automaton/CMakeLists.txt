# core/automaton: the planning automaton (formula progression over a map's letters, minimised)
# and standard LTL over infinite words (tableau to generalised Büchi, emptiness, equivalence).
ltlcg_library(ltlcg_automaton
  SOURCES
    bdd.cc
    progression.cc
    build_planning_dfa.cc
    readable_obligations.cc
    minimize_dfa.cc
    sink_states.cc
    accepts_over.cc
    dfa_io.cc
    ltl_to_gba.cc
    emptiness.cc
    lasso_word.cc
    equivalence.cc
  DEPS ltlcg_ltl absl::flat_hash_map absl::flat_hash_set absl::status absl::statusor
       absl::strings nlohmann_json::nlohmann_json)
