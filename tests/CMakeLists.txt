# tests/: unit/<module> (GoogleTest), integration/ (processes on loopback), fuzz/ (libFuzzer),
# bench/ (Google Benchmark). A folder is added once it has a CMakeLists.txt.
find_package(GTest REQUIRED)

# ltlcg_test(NAME SOURCES ... DEPS ... [LABELS ...]): one GoogleTest binary = one ctest entry.
function(ltlcg_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${LTLCG_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LTLCG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LTLCG_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    LTLCG_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
endfunction()

if(LTLCG_BUILD_TESTS)
  foreach(module util ltl automaton codegen map plan llm translate eval server client)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${module}/CMakeLists.txt)
      add_subdirectory(unit/${module})
    endif()
  endforeach()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt)
    add_subdirectory(integration)
  endif()
endif()
if(LTLCG_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(LTLCG_BUILD_FUZZERS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
