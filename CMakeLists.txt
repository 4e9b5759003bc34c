cmake_minimum_required(VERSION 3.25)
project(ltlcodegen VERSION 0.1.0 LANGUAGES CXX)

# LTLCodeGen: natural language -> LTL (via sandboxed code generation) -> optimal product-graph
# planning on semantic occupancy maps, served over gRPC.
#
# Layout: core/ holds plain C++ libraries (no gRPC), server/ adapts them to the proto,
# client/ holds the CLIs. Every executable lands in build/bin/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(LTLCG_BUILD_TESTS "Build unit and integration tests" ON)
option(LTLCG_BUILD_BENCHMARKS "Build Google Benchmark suites" ON)
option(LTLCG_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(LTLCG_BUILD_SERVICE "Build the gRPC server and the gRPC clients" ON)
set(LTLCG_SANITIZE "" CACHE STRING "Sanitizers for the whole build: address,undefined | thread")

# Warnings apply to project code only (imported targets are SYSTEM includes).
set(LTLCG_WARNINGS -Wall -Wextra -Werror)
# g++ 12 at -O3 (CMAKE_BUILD_TYPE=Release) reports -Wrestrict inside libstdc++'s char_traits
# for plain `"p" + std::to_string(i)` (GCC bug 105329, fixed in 13): a warning about the
# toolchain that would stop every Release build under -Werror.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND LTLCG_WARNINGS -Wno-restrict)
endif()
if(LTLCG_SANITIZE)
  add_compile_options(-fsanitize=${LTLCG_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${LTLCG_SANITIZE})
  # g++ 12 warns (-Wtsan) that TSan does not instrument std::atomic_thread_fence, which
  # libstdc++'s headers use; the warning is about the toolchain, not our code, and -Werror
  # would otherwise stop the ThreadSanitizer build.
  if(LTLCG_SANITIZE MATCHES "thread" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND LTLCG_WARNINGS -Wno-tsan)
  endif()
endif()

# Fuzz builds instrument every library for coverage, not just the fuzz entry points, or
# libFuzzer would run blind inside core/.
if(LTLCG_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(absl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(CURL REQUIRED)
find_package(octomap REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
add_library(octomap::octomap INTERFACE IMPORTED)
target_include_directories(octomap::octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(octomap::octomap INTERFACE ${OCTOMAP_LIBRARIES})

# ltlcg_library(NAME SOURCES... DEPS ...): one core library per module, -Werror clean.
function(ltlcg_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${LTLCG_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  set_property(GLOBAL APPEND PROPERTY LTLCG_CORE_LIBS ${name})
endfunction()

function(ltlcg_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${LTLCG_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
endfunction()

add_subdirectory(core)
# The fuzz build needs the proto messages (not gRPC) for the request decoders.
if((LTLCG_BUILD_SERVICE OR LTLCG_BUILD_FUZZERS) AND EXISTS ${PROJECT_SOURCE_DIR}/proto/CMakeLists.txt)
  add_subdirectory(proto)
endif()
add_subdirectory(server)  # always: the mock LLM is needed without the service too
add_subdirectory(client)

if(LTLCG_BUILD_TESTS OR LTLCG_BUILD_BENCHMARKS OR LTLCG_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests)
endif()
