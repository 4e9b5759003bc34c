# core/map unit tests: one binary (one ctest entry), one source file per area.
file(GLOB map_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
ltlcg_test(map_test SOURCES ${map_test_sources} DEPS ltlcg_map LABELS map TIMEOUT 120)
