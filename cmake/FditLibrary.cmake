# fdit_add_library(<name> FOLDER <include path> SOURCES <files...> [PUBLIC <targets...>]
#                  [PRIVATE <targets...>])
#
# One static library per stage of the data flow, named fdit_<name> with the alias fdit::<name>.
# Its headers are included by their path under the stage's include prefix (FOLDER, e.g.
# fdit/trace or fdit/viz/slice). Each library gets an include root of its own in the build tree
# that holds only a link to its own folder, so a header is reachable only by the targets that
# link its library: an include against the data flow (a planner including a drawing header, a
# renderer reaching into the planner) fails to compile instead of quietly working.
include(GNUInstallDirs)

function(fdit_add_library name)
  cmake_parse_arguments(L "" "FOLDER" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(NOT L_FOLDER OR NOT L_SOURCES)
    message(FATAL_ERROR "fdit_add_library(${name}): FOLDER and SOURCES are required")
  endif()
  add_library(fdit_${name} STATIC ${L_SOURCES})
  add_library(fdit::${name} ALIAS fdit_${name})
  set(root ${PROJECT_BINARY_DIR}/include/${name})
  get_filename_component(parent ${root}/${L_FOLDER} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${L_FOLDER} SYMBOLIC)
  target_include_directories(fdit_${name} PUBLIC $<BUILD_INTERFACE:${root}>
                                                 $<INSTALL_INTERFACE:include>)
  target_link_libraries(fdit_${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE} fdit_warnings)
  set_target_properties(fdit_${name} PROPERTIES EXPORT_NAME ${name})
  # The core libraries (src/CMakeLists.txt sets FDIT_INSTALL) are installed with their headers
  # and exported as the CMake package `fdit` (cmake/FditInstall.cmake); the drawing ones are not.
  if(FDIT_INSTALL)
    install(TARGETS fdit_${name} EXPORT fditTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${L_FOLDER}
            FILES_MATCHING PATTERN "*.h")
  endif()
endfunction()
