# server/grpc: ltlcg-server. The service layer is a library (ltlcg_server_lib) so unit tests
# link the same code; each RPC group is its own source file, so a change in one RPC recompiles
# one file, and the generated proto code lives in ltlcg_service_proto (compiled once).
get_property(core_libs GLOBAL PROPERTY LTLCG_CORE_LIBS)

# Proto <-> core conversions and the point-cloud fusion step: protobuf messages only, no gRPC,
# so the fuzz build can link them (tests/fuzz/fuzz_proto_handlers.cc).
add_library(ltlcg_server_convert STATIC convert.cc point_cloud_fusion.cc)
target_include_directories(ltlcg_server_convert PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(ltlcg_server_convert PRIVATE ${LTLCG_WARNINGS})
target_link_libraries(ltlcg_server_convert PUBLIC ltlcg_proto_messages ${core_libs}
  absl::status absl::statusor absl::strings absl::time)
if(NOT LTLCG_BUILD_SERVICE)
  return()
endif()

find_package(prometheus-cpp CONFIG REQUIRED)
# /metrics is served by cpp-httplib (metrics.h says why not prometheus-cpp's pull Exposer).
pkg_check_modules(SERVER_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(ltlcg_server_lib STATIC
  cancel_watcher.cc config.cc durable_file.cc execute_monitor.cc health_service.cc
  metrics.cc rpc_call.cc server_setup.cc session_store.cc tasks.cc
  rpc_sessions.cc rpc_upload.cc rpc_translate.cc rpc_plan.cc rpc_execute.cc)
target_include_directories(ltlcg_server_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(ltlcg_server_lib PRIVATE ${LTLCG_WARNINGS})
target_link_libraries(ltlcg_server_lib PUBLIC
  ltlcg_server_convert ltlcg_service_proto ${core_libs}
  prometheus-cpp::core PkgConfig::SERVER_HTTPLIB nlohmann_json::nlohmann_json
  absl::flags absl::flags_parse absl::flags_usage absl::flags_reflection absl::status
  absl::statusor absl::strings absl::str_format absl::time absl::synchronization)

ltlcg_executable(ltlcg-server SOURCES main.cc
  DEPS ltlcg_server_lib ltlcg::grpc_reflection Threads::Threads)
