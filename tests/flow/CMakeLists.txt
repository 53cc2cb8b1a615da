# The data flow as the build enforces it. probe/ is a small CMake project, run by ctest, that
# compiles one-line sources with exactly the include path of a planner source (fdit_planners'
# own folder and every library it links, public or private), in the manner of fmt's
# compile-error tests: the headers a planner uses must compile, and a header of a scene, of the
# trace files or of a drawing stage must fail with "not found". Linking fdit::trace, fdit::scene
# or a drawing library into fdit_planners again makes one of them compile, and this test fail.
set(flow ${CMAKE_CURRENT_BINARY_DIR})
file(GENERATE OUTPUT ${flow}/planners_include_path.txt
  CONTENT "$<TARGET_PROPERTY:fdit_planners,INCLUDE_DIRECTORIES>")
add_test(NAME Flow.APlannerSourceCannotIncludeASceneTraceFileOrDrawingHeader
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/probe -B ${flow}/probe
          -G ${CMAKE_GENERATOR} -DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
          -DINCLUDE_PATH_FILE=${flow}/planners_include_path.txt)
set_tests_properties(Flow.APlannerSourceCannotIncludeASceneTraceFileOrDrawingHeader
  PROPERTIES TIMEOUT 300)
