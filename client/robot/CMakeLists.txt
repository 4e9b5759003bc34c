# The robot side: the controller and the simulated robot are plain C++ (unit-tested without
# gRPC); ltlcg-robot wires them to PlannerService.Execute.
add_library(ltlcg_robot_control STATIC pure_pursuit.cc unicycle.cc)
target_include_directories(ltlcg_robot_control PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(ltlcg_robot_control PRIVATE ${LTLCG_WARNINGS})
if(TARGET ltlcg_rpc_client)
  ltlcg_executable(ltlcg-robot SOURCES main.cc
    DEPS ltlcg_robot_control ltlcg_rpc_client ltlcg_cli Threads::Threads)
endif()
