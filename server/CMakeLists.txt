# server/: the mock LLM (always: integration tests and the offline demo need it even without
# the service) and, with LTLCG_BUILD_SERVICE, the gRPC service (the fuzz build only needs its
# request decoders, ltlcg_server_convert).
add_subdirectory(mock_llm)
if((LTLCG_BUILD_SERVICE OR LTLCG_BUILD_FUZZERS) AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/grpc/CMakeLists.txt)
  add_subdirectory(grpc)
endif()
