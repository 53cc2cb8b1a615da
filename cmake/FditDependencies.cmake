# Every dependency is a Debian bookworm package; the names below are the ones that work there
# (docs/design.md, "Toolchain facts").
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(ompl REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(zstd REQUIRED)
find_package(fcl REQUIRED)
find_package(urdfdom REQUIRED)
# urdfdom's XML reader (libtinyxml-dev, which liburdfdom-dev depends on): the robot stage reads
# a URDF's joints with it before urdfdom does (src/fdit/robot/urdf_joint_tree.h).
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
# PNG compression (viz) and the CRC-32 of binary trace frames (src/fdit/trace).
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
if(FDIT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
# Only the drawing stages (viz/CMakeLists.txt adds Dear ImGui and fontconfig).
if(FDIT_VIZ)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()

# OMPL ships no imported target; wrap it once so its headers are SYSTEM (they warn under -Wpedantic).
add_library(fdit_ompl INTERFACE)
target_include_directories(fdit_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
# OMPL_LIBRARIES also names boost and ODE development libraries that libompl-dev does not
# install; libompl.so records its own dependencies, so linking it alone is enough.
# Newer OMPL releases (a user's own build, e.g. 2.x through CMAKE_PREFIX_PATH) export a target.
if(TARGET ompl::ompl)
  target_link_libraries(fdit_ompl INTERFACE ompl::ompl)
else()
  find_library(FDIT_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH REQUIRED)
  target_link_libraries(fdit_ompl INTERFACE ${FDIT_OMPL_LIBRARY})
endif()
message(STATUS "fdit: OMPL ${OMPL_VERSION}")
if(OMPL_VERSION VERSION_GREATER_EQUAL 1.7.0)
  set(FDIT_HAVE_OMPL_EIT ON)
  message(STATUS "fdit: OMPL has EITstar; registering it as planner 'ompl-eit'")
else()
  set(FDIT_HAVE_OMPL_EIT OFF)
  message(STATUS "fdit: OMPL ${OMPL_VERSION} has no EITstar (it arrived in 1.7.0); planner 'ompl-eit' left out")
endif()
