# The installed package as an outside OMPL program uses it (examples/ompl-user).
add_test(NAME Install.AnOmplProgramBuildsAgainstTheInstalledPackageAndTraces
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
          -DWORK=${FDIT_TEST_TMPDIR}/install -DFDIT=$<TARGET_FILE:fdit>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_build_example.cmake)
set_tests_properties(Install.AnOmplProgramBuildsAgainstTheInstalledPackageAndTraces
  PROPERTIES TIMEOUT 600)
