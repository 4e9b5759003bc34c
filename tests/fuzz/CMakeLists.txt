# libFuzzer targets: every fuzz_<name>.cc here becomes build/bin/fuzz_<name>, linked against
# all core libraries; fuzz_proto_* also against the server's request decoders
# (ltlcg_server_convert: the generated proto messages and convert.cc, no gRPC). Seed corpora
# live in tests/fuzz/corpus/<name>/. Needs clang:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DLTLCG_BUILD_FUZZERS=ON
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cc)
get_property(core_libs GLOBAL PROPERTY LTLCG_CORE_LIBS)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^fuzz_proto_" AND NOT TARGET ltlcg_server_convert)
    list(REMOVE_ITEM fuzz_sources ${src})
    continue()
  endif()
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${LTLCG_WARNINGS} -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${core_libs})
  if(name MATCHES "^fuzz_proto_")
    target_link_libraries(${name} PRIVATE ltlcg_server_convert)
  endif()
endforeach()

# Each fuzzer also runs as a brief ctest smoke run over its seed corpus; new inputs go to a
# scratch corpus in the build tree so the source tree stays clean.
set(LTLCG_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzzer runs under ctest")
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" corpus ${name})
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch/${corpus})
  file(MAKE_DIRECTORY ${scratch})
  set(seeds "")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
  endif()
  add_test(NAME ${name} COMMAND ${name} -max_total_time=${LTLCG_FUZZ_SECONDS} -rss_limit_mb=2048
           -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${scratch} ${seeds})
  # UBSan only prints and goes on unless told to halt: a finding must fail the run.
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 LABELS fuzz
    ENVIRONMENT "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endforeach()
