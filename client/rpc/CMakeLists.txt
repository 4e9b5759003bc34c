# The client side of the gRPC connection: channel (TLS, bearer token) and status conversion.
add_library(ltlcg_rpc_client STATIC channel.cc)
target_include_directories(ltlcg_rpc_client PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(ltlcg_rpc_client PRIVATE ${LTLCG_WARNINGS})
target_link_libraries(ltlcg_rpc_client PUBLIC ltlcg_service_proto absl::status absl::statusor
  absl::strings)
