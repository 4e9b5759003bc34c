# ltlcg-mock-llm: a TEST / OFFLINE-DEMO fake OpenAI-compatible server replaying fixtures.
# The fixture logic is a library of its own so tests/unit/llm can test it without HTTP.
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(ltlcg_mock_llm_fixtures STATIC fixtures.cc)
target_include_directories(ltlcg_mock_llm_fixtures PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(ltlcg_mock_llm_fixtures PRIVATE ${LTLCG_WARNINGS})
target_link_libraries(ltlcg_mock_llm_fixtures PUBLIC ltlcg_llm absl::status absl::statusor
                      absl::strings nlohmann_json::nlohmann_json)

ltlcg_executable(ltlcg-mock-llm SOURCES main.cc
  DEPS ltlcg_mock_llm_fixtures PkgConfig::CPP_HTTPLIB Threads::Threads)
