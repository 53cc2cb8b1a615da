include(GoogleTest)

set(FDIT_TEST_TMPDIR ${PROJECT_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${FDIT_TEST_TMPDIR})

# fdit_add_test(<name> SOURCES <files...> [LIBS <targets...>]): one GoogleTest executable whose
# cases ctest discovers. Tests run from the source tree so they can read scenes/ and fixtures.
function(fdit_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main fdit_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FDIT_BINARY="$<TARGET_FILE:fdit>"
    FDIT_BUILD_DRAWS=$<BOOL:${FDIT_VIZ}>)
  # Scratch files go to the build tree, so two checkouts testing at once never share a file.
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "TMPDIR=${FDIT_TEST_TMPDIR}")
endfunction()

# One folder a stage, as in src/ and viz/; each suite links only the libraries it tests.
add_subdirectory(common)
add_subdirectory(process)
add_subdirectory(plan_protocol)
add_subdirectory(nn)
add_subdirectory(force)
add_subdirectory(validity)
add_subdirectory(robot)
add_subdirectory(scene)
add_subdirectory(trace)
add_subdirectory(planners)
add_subdirectory(bench)
if(FDIT_VIZ)
  add_subdirectory(viz)
endif()
add_subdirectory(flow)  # what the build refuses: includes against the data flow
add_subdirectory(apps)  # the executables, run as a user runs them
add_subdirectory(install)  # the installed package, used by an outside OMPL program
