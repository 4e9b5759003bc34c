# client/ unit tests (no gRPC): the pure-pursuit controller with the unicycle model, and the
# SVG renderer.
ltlcg_test(client_unit_tests SOURCES pure_pursuit_test.cc svg_render_test.cc
  DEPS ltlcg_robot_control ltlcg_render LABELS client TIMEOUT 60)
