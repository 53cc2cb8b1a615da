# `cmake --install` puts the core libraries, their headers and a CMake package in the prefix, so
# that any OMPL program can use FDIT* (and write traces):
#   find_package(fdit REQUIRED)
#   target_link_libraries(app PRIVATE fdit::planners fdit::trace)
# examples/ompl-user is such a program; tests/install builds it against an installed copy.
include(CMakePackageConfigHelpers)

# The helper targets the libraries link: OMPL's include path and library, and the warning
# flags (link-only, so they never reach a user's compile line).
install(TARGETS fdit_ompl fdit_warnings EXPORT fditTargets)

set(FDIT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fdit)
install(EXPORT fditTargets NAMESPACE fdit:: DESTINATION ${FDIT_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/fditConfig.cmake.in
  ${PROJECT_BINARY_DIR}/fditConfig.cmake INSTALL_DESTINATION ${FDIT_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fditConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fditConfig.cmake ${PROJECT_BINARY_DIR}/fditConfigVersion.cmake
  DESTINATION ${FDIT_CMAKE_DIR})
