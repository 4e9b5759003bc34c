# One library per module; data flows map -> labels -> automaton -> product search -> waypoints.
# A module is added once it has a CMakeLists.txt, so the tree configures while it grows.
foreach(module util ltl automaton codegen map plan llm translate eval)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
