# libFuzzer targets: every fuzz_<name>.cc here becomes build/bin/fuzz_<name>, linked against
# all core libraries. Seed corpora live in tests/fuzz/corpus/<name>/. Needs clang:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DLTLCG_BUILD_FUZZERS=ON
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cc)
get_property(core_libs GLOBAL PROPERTY LTLCG_CORE_LIBS)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${LTLCG_WARNINGS} -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${core_libs})
endforeach()
