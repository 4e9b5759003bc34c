# core/translate and the translation evaluations (core/eval eng2ltl / tiers), all with the
# scripted backend: no network.
file(GLOB translate_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
ltlcg_test(translate_test SOURCES ${translate_test_sources}
  DEPS ltlcg_translate ltlcg_eval ltlcg_llm ltlcg_map ltlcg_plan ltlcg_ltl
       nlohmann_json::nlohmann_json
  LABELS unit translate TIMEOUT 120)
