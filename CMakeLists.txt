cmake_minimum_required(VERSION 3.22)
project(fdit VERSION 0.1.0 DESCRIPTION "Trace, replay and draw the FDIT* motion planner" LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FDIT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FDIT_BUILD_BENCH "Build the benchmark programs" ON)
option(FDIT_WERROR "Treat the project's own warnings as errors" OFF)
option(FDIT_FUZZ "Build the libFuzzer targets in fuzz/ (clang; everything with ASan + UBSan)" OFF)
option(FDIT_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# The inspector as a web page (scripts/web.sh configures it with Emscripten): the core stages
# that read traces and the inspector only: no planner, nothing that starts a process, no Cairo,
# OSMesa or fontconfig.
option(FDIT_WEB "Build only the web inspector (Emscripten, scripts/web.sh)" OFF)
if(FDIT_WEB)
  set(FDIT_BUILD_TESTS OFF)
  set(FDIT_BUILD_BENCH OFF)
endif()
# OFF: the core alone — planners, trace files, scenes, bench and the fdit commands that draw
# nothing (plan, scene, trace, bench without --plots), with none of Cairo, OSMesa, Dear ImGui,
# fontconfig or GLFW.
option(FDIT_VIZ "Build the drawing stages and fdit-draw (render, render3d, inspect, gallery)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FditSanitizers)
if(FDIT_WEB)
  include(FditWebDependencies)
else()
  include(FditDependencies)
endif()
include(FditWarnings)
include(FditLibrary)

add_subdirectory(src)   # the core: scene -> plan -> trace -> bench records
if(FDIT_VIZ OR FDIT_WEB)
  add_subdirectory(viz)  # everything that draws, from traces and records
endif()
add_subdirectory(apps)  # the executables: fdit, fdit-draw, fdit-inspect (the web page: fdit-inspect-web)
if(NOT FDIT_WEB)
  include(FditInstall)
endif()
if(FDIT_BUILD_TESTS OR FDIT_BUILD_BENCH)
  add_subdirectory(tests/support)  # fixtures the tests and the benchmarks share
endif()
if(FDIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FDIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FDIT_FUZZ OR FDIT_BUILD_TESTS)
  add_subdirectory(fuzz)  # libFuzzer targets, or (plain build) their corpus replayed as tests
endif()
