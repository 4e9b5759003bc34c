# proto/: the service contract. protoc + grpc_cpp_plugin generate the C++ code ONCE into one
# library, ltlcg_service_proto, that the server, the gRPC clients and the integration tests
# share. It also holds grpc.health.v1 (from Debian's grpc-proto package) so the health service
# is served from generated code and therefore visible to server reflection, and google.rpc.Status
# for the error details of FAILED_PRECONDITION.
#
# The messages alone (protobuf, no gRPC) are ltlcg_proto_messages: the fuzz build
# (LTLCG_BUILD_SERVICE=OFF) links only them, to fuzz the request decoders in server/grpc/convert.cc.
#
# Debian's gRPC ships no CMake config: gRPC comes from pkg-config (PkgConfig::GRPCPP, GLOBAL so
# server/ and client/ can link it too).
pkg_check_modules(PROTOBUF_PC REQUIRED IMPORTED_TARGET GLOBAL protobuf)
find_program(LTLCG_PROTOC protoc REQUIRED)
if(LTLCG_BUILD_SERVICE)
  pkg_check_modules(GRPCPP REQUIRED IMPORTED_TARGET GLOBAL grpc++)
  find_program(LTLCG_GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)
  find_library(GRPCPP_REFLECTION_LIBRARY NAMES grpc++_reflection REQUIRED)
  if(NOT TARGET ltlcg::grpc_reflection)
    add_library(ltlcg::grpc_reflection UNKNOWN IMPORTED GLOBAL)
    set_target_properties(ltlcg::grpc_reflection PROPERTIES
      IMPORTED_LOCATION ${GRPCPP_REFLECTION_LIBRARY})
  endif()
endif()
find_path(LTLCG_GRPC_PROTO_DIR grpc/health/v1/health.proto
  PATHS /usr/share/grpc-proto /usr/share/grpc /usr/include REQUIRED)
find_path(LTLCG_PROTOBUF_INCLUDE google/protobuf/timestamp.proto PATHS /usr/include REQUIRED)

set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${gen_dir})

# ltlcg_generate(ROOT PROTO_REL): appends the .pb sources of ROOT/PROTO_REL to message_sources
# and, with the service, its .grpc.pb sources to service_sources.
function(ltlcg_generate root proto_rel)
  string(REGEX REPLACE "\\.proto$" "" stem ${proto_rel})
  set(messages ${gen_dir}/${stem}.pb.cc ${gen_dir}/${stem}.pb.h)
  set(outputs ${messages})
  set(args --cpp_out=${gen_dir})
  if(LTLCG_BUILD_SERVICE)
    set(services ${gen_dir}/${stem}.grpc.pb.cc ${gen_dir}/${stem}.grpc.pb.h)
    list(APPEND outputs ${services})
    list(APPEND args --grpc_out=${gen_dir} --plugin=protoc-gen-grpc=${LTLCG_GRPC_CPP_PLUGIN})
    set(service_sources ${service_sources} ${services} PARENT_SCOPE)
  endif()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${LTLCG_PROTOC}
      -I${CMAKE_CURRENT_SOURCE_DIR} -I${LTLCG_GRPC_PROTO_DIR} -I${LTLCG_PROTOBUF_INCLUDE}
      ${args} ${root}/${proto_rel}
    DEPENDS ${root}/${proto_rel}
    COMMENT "protoc ${proto_rel}"
    VERBATIM)
  set(message_sources ${message_sources} ${messages} PARENT_SCOPE)
endfunction()

set(message_sources "")
set(service_sources "")
ltlcg_generate(${CMAKE_CURRENT_SOURCE_DIR} ltlcodegen/v1/planner.proto)
ltlcg_generate(${CMAKE_CURRENT_SOURCE_DIR} google/rpc/status.proto)
ltlcg_generate(${LTLCG_GRPC_PROTO_DIR} grpc/health/v1/health.proto)

# Generated code: no -Werror (it is not ours), SYSTEM include so users stay warning-clean.
add_library(ltlcg_proto_messages STATIC ${message_sources})
target_include_directories(ltlcg_proto_messages SYSTEM PUBLIC ${gen_dir})
target_link_libraries(ltlcg_proto_messages PUBLIC PkgConfig::PROTOBUF_PC)
if(LTLCG_BUILD_SERVICE)
  add_library(ltlcg_service_proto STATIC ${service_sources})
  target_link_libraries(ltlcg_service_proto PUBLIC ltlcg_proto_messages PkgConfig::GRPCPP)
endif()
