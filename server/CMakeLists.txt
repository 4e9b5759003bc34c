# server/: the mock LLM (always: integration tests and the offline demo need it even without
# the service) and, with LTLCG_BUILD_SERVICE, the gRPC service.
add_subdirectory(mock_llm)
if(LTLCG_BUILD_SERVICE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/grpc/CMakeLists.txt)
  add_subdirectory(grpc)
endif()
