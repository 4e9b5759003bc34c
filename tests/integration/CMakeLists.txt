# Integration tests: every test_<name>.cc here is a GoogleTest binary that starts the project's
# executables (from LTLCG_BIN_DIR) on loopback ports and talks to them for real.
file(GLOB integration_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cc)
get_property(core_libs GLOBAL PROPERTY LTLCG_CORE_LIBS)
set(integration_extra_libs "")
if(TARGET ltlcg_service_proto)
  list(APPEND integration_extra_libs ltlcg_service_proto)
endif()
foreach(src ${integration_sources})
  get_filename_component(name ${src} NAME_WE)
  ltlcg_test(integration_${name} SOURCES ${src} support/process.cc
    DEPS ${core_libs} ${integration_extra_libs} LABELS integration)
  foreach(exe ltlcg ltlcg-mock-llm ltlcg-server ltlcg-robot)
    if(TARGET ${exe})
      add_dependencies(integration_${name} ${exe})
    endif()
  endforeach()
endforeach()
