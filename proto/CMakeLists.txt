# proto/: the service contract. protoc + grpc_cpp_plugin generate the C++ code ONCE into one
# library, ltlcg_service_proto, that the server, the gRPC clients and the integration tests
# share. It also holds grpc.health.v1 (from Debian's grpc-proto package) so the health service
# is served from generated code and therefore visible to server reflection, and google.rpc.Status
# for the error details of FAILED_PRECONDITION.
#
# Debian's gRPC ships no CMake config: gRPC comes from pkg-config (PkgConfig::GRPCPP, GLOBAL so
# server/ and client/ can link it too).
pkg_check_modules(GRPCPP REQUIRED IMPORTED_TARGET GLOBAL grpc++)
pkg_check_modules(PROTOBUF_PC REQUIRED IMPORTED_TARGET GLOBAL protobuf)
find_program(LTLCG_PROTOC protoc REQUIRED)
find_program(LTLCG_GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)
find_library(GRPCPP_REFLECTION_LIBRARY NAMES grpc++_reflection REQUIRED)
if(NOT TARGET ltlcg::grpc_reflection)
  add_library(ltlcg::grpc_reflection UNKNOWN IMPORTED GLOBAL)
  set_target_properties(ltlcg::grpc_reflection PROPERTIES
    IMPORTED_LOCATION ${GRPCPP_REFLECTION_LIBRARY})
endif()
find_path(LTLCG_GRPC_PROTO_DIR grpc/health/v1/health.proto
  PATHS /usr/share/grpc-proto /usr/share/grpc /usr/include REQUIRED)
find_path(LTLCG_PROTOBUF_INCLUDE google/protobuf/timestamp.proto PATHS /usr/include REQUIRED)

set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${gen_dir})

# ltlcg_generate(OUT_VAR ROOT PROTO_REL): .pb and .grpc.pb sources of ROOT/PROTO_REL.
function(ltlcg_generate out_var root proto_rel)
  string(REGEX REPLACE "\\.proto$" "" stem ${proto_rel})
  set(outputs ${gen_dir}/${stem}.pb.cc ${gen_dir}/${stem}.pb.h
              ${gen_dir}/${stem}.grpc.pb.cc ${gen_dir}/${stem}.grpc.pb.h)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${LTLCG_PROTOC}
      -I${CMAKE_CURRENT_SOURCE_DIR} -I${LTLCG_GRPC_PROTO_DIR} -I${LTLCG_PROTOBUF_INCLUDE}
      --cpp_out=${gen_dir} --grpc_out=${gen_dir}
      --plugin=protoc-gen-grpc=${LTLCG_GRPC_CPP_PLUGIN}
      ${root}/${proto_rel}
    DEPENDS ${root}/${proto_rel}
    COMMENT "protoc ${proto_rel}"
    VERBATIM)
  set(${out_var} ${${out_var}} ${outputs} PARENT_SCOPE)
endfunction()

set(proto_sources "")
ltlcg_generate(proto_sources ${CMAKE_CURRENT_SOURCE_DIR} ltlcodegen/v1/planner.proto)
ltlcg_generate(proto_sources ${CMAKE_CURRENT_SOURCE_DIR} google/rpc/status.proto)
ltlcg_generate(proto_sources ${LTLCG_GRPC_PROTO_DIR} grpc/health/v1/health.proto)

# Generated code: no -Werror (it is not ours), SYSTEM include so users stay warning-clean.
add_library(ltlcg_service_proto STATIC ${proto_sources})
target_include_directories(ltlcg_service_proto SYSTEM PUBLIC ${gen_dir})
target_link_libraries(ltlcg_service_proto PUBLIC PkgConfig::GRPCPP PkgConfig::PROTOBUF_PC)
