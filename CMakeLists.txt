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

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FditSanitizers)
include(FditDependencies)
include(FditWarnings)
include(FditLibrary)

add_subdirectory(src)   # the core: scene -> plan -> trace -> bench records
add_subdirectory(viz)   # everything that draws, from traces and records
add_subdirectory(apps)  # the executables: fdit, fdit-inspect
include(FditInstall)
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
