# Map + plan rendering to SVG and PNG; no gRPC, so `ltlcg render` works in every build.
get_property(core_libs GLOBAL PROPERTY LTLCG_CORE_LIBS)
find_package(ZLIB REQUIRED)
add_library(ltlcg_render STATIC colours.cc svg_render.cc png_render.cc)
target_include_directories(ltlcg_render PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(ltlcg_render PRIVATE ${LTLCG_WARNINGS})
target_link_libraries(ltlcg_render PUBLIC ltlcg_map ZLIB::ZLIB absl::status absl::statusor absl::strings
  absl::str_format)
