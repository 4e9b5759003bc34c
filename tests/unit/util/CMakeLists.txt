# core/util: the header-only helpers every module shares (cancellation, status macros).
ltlcg_test(util_test
  SOURCES cancel_token_test.cc
  DEPS absl::status
  LABELS unit TIMEOUT 60)
# Header-only: the project root is the include root, as for the libraries (ltlcg_library).
target_include_directories(util_test PRIVATE ${PROJECT_SOURCE_DIR})
