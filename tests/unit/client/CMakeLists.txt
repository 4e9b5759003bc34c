# client/ unit tests (no gRPC): the pure-pursuit controller with the unicycle model, and the
# SVG and PNG renderers.
ltlcg_test(client_unit_tests SOURCES pure_pursuit_test.cc svg_render_test.cc png_render_test.cc
  DEPS ltlcg_robot_control ltlcg_render LABELS client TIMEOUT 60)
# `ltlcg loadtest`'s pure parts, and the sample workload checked against the real planner.
get_property(core_libs GLOBAL PROPERTY LTLCG_CORE_LIBS)
ltlcg_test(loadtest_unit_tests SOURCES loadtest_test.cc
  DEPS ltlcg_loadtest ${core_libs} LABELS client TIMEOUT 120)
