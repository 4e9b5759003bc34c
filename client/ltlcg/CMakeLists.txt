# `ltlcg`: each command group is one cmd_*.cc that registers itself (command_registry.h),
# so adding a command never touches main.cc or this file.
file(GLOB LTLCG_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
get_property(core_libs GLOBAL PROPERTY LTLCG_CORE_LIBS)
# The operator commands over gRPC need the service proto; without the service they are left out.
if(TARGET ltlcg_rpc_client)
  list(APPEND LTLCG_CLI_EXTRA_LIBS ltlcg_rpc_client)
else()
  list(FILTER LTLCG_COMMAND_SOURCES EXCLUDE REGEX "cmd_(service|loadtest)\\.cc$")
endif()
list(APPEND LTLCG_CLI_EXTRA_LIBS ltlcg_render ltlcg_loadtest)
# The pure parts of `ltlcg loadtest` (mix, percentiles, loopback check, sample maps): no gRPC,
# shared with the unit tests and bench_grpc.
add_library(ltlcg_loadtest STATIC loadtest.cc)
target_include_directories(ltlcg_loadtest PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(ltlcg_loadtest PRIVATE ${LTLCG_WARNINGS})
target_link_libraries(ltlcg_loadtest PUBLIC absl::status absl::statusor absl::strings
  nlohmann_json::nlohmann_json)
add_library(ltlcg_cli STATIC args.cc command_registry.cc)
target_include_directories(ltlcg_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(ltlcg_cli PRIVATE ${LTLCG_WARNINGS})
target_link_libraries(ltlcg_cli PUBLIC absl::status absl::statusor absl::strings)
ltlcg_executable(ltlcg SOURCES main.cc ${LTLCG_COMMAND_SOURCES}
  DEPS ltlcg_cli ${core_libs} ${LTLCG_CLI_EXTRA_LIBS})
