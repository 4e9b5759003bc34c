# core/automaton unit tests: one binary for the module (one source file per area), and one for
# the `ltlcg ltl ...` CLI contract, which runs build/bin/ltlcg and so depends on the whole CLI.
file(GLOB automaton_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(REMOVE_ITEM automaton_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cc)
ltlcg_test(automaton_test SOURCES ${automaton_test_sources}
  DEPS ltlcg_automaton ltlcg_ltl nlohmann_json::nlohmann_json LABELS automaton TIMEOUT 120)
if(TARGET ltlcg)
  ltlcg_test(automaton_cli_test SOURCES cli_test.cc
    DEPS ltlcg_automaton ltlcg_ltl nlohmann_json::nlohmann_json LABELS automaton TIMEOUT 120)
  add_dependencies(automaton_cli_test ltlcg)
endif()
