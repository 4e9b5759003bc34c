# Google Benchmark suites: every bench_<name>.cc here becomes build/bin/bench_<name>, linked
# against all core libraries. Shared data is read from ../shared (LTLCG_SHARED_DIR).
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
# bench_grpc runs the service in-process: only with the service built.
if(NOT TARGET ltlcg_server_lib)
  list(FILTER bench_sources EXCLUDE REGEX "bench_grpc\\.cc$")
endif()
get_property(core_libs GLOBAL PROPERTY LTLCG_CORE_LIBS)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${LTLCG_WARNINGS})
  target_compile_definitions(${name} PRIVATE LTLCG_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  target_link_libraries(${name} PRIVATE ${core_libs} benchmark::benchmark benchmark::benchmark_main)
endforeach()
if(TARGET bench_grpc)
  target_link_libraries(bench_grpc PRIVATE ltlcg_server_lib ltlcg_loadtest ltlcg_rpc_client)
endif()
