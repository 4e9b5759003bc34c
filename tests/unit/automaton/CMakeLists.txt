# core/automaton unit tests: one binary (one ctest entry), one source file per area. The CLI
# contract test runs build/bin/ltlcg, so the binary depends on it.
file(GLOB automaton_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
ltlcg_test(automaton_test SOURCES ${automaton_test_sources}
  DEPS ltlcg_automaton ltlcg_ltl nlohmann_json::nlohmann_json LABELS automaton TIMEOUT 120)
if(TARGET ltlcg)
  add_dependencies(automaton_test ltlcg)
endif()
