# core/eval: the evaluations (GameTraversalBenchmark, eng2ltl, tiers). One .cc per evaluation;
# links whichever core modules exist, as evaluations sit on top of everything else.
file(GLOB eval_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(eval_sources)
  set(eval_deps nlohmann_json::nlohmann_json absl::status absl::statusor absl::strings)
  foreach(dep ltlcg_ltl ltlcg_automaton ltlcg_codegen ltlcg_map ltlcg_plan ltlcg_llm ltlcg_translate)
    if(TARGET ${dep})
      list(APPEND eval_deps ${dep})
    endif()
  endforeach()
  ltlcg_library(ltlcg_eval SOURCES ${eval_sources} DEPS ${eval_deps})
endif()
