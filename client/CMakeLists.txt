# client/: the operator CLI `ltlcg` (one source file per command group) and, with the service,
# the robot client and the load generator.
#   render/  map + plan -> SVG (plain C++, used by `ltlcg render`)
#   robot/   pure pursuit + unicycle model (plain C++) and, with the service, ltlcg-robot
#   rpc/     the gRPC channel shared by the operator commands and the robot (service only)
add_subdirectory(render)
if(LTLCG_BUILD_SERVICE AND TARGET ltlcg_service_proto)
  add_subdirectory(rpc)
endif()
add_subdirectory(robot)
add_subdirectory(ltlcg)
