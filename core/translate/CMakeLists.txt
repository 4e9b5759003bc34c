# core/translate: natural language -> LTL (prompt library, object ids, the retrying pipeline).
ltlcg_library(ltlcg_translate
  SOURCES modes.cc prompt_template.cc example_variant.cc prompt_library.cc object_ids.cc
          translator.cc translator_factory.cc
  DEPS ltlcg_ltl ltlcg_codegen ltlcg_automaton ltlcg_plan ltlcg_llm
       absl::status absl::statusor absl::strings)
target_compile_definitions(ltlcg_translate PRIVATE
  LTLCG_SOURCE_PROMPT_DIR="${PROJECT_SOURCE_DIR}/prompts")
