# Configuring this project is the test (tests/flow/CMakeLists.txt runs it): each header below
# is included by a one-line source compiled with the planners' include path, INCLUDE_PATH_FILE.
cmake_minimum_required(VERSION 3.22)
project(fdit_flow_probe CXX)
if(NOT INCLUDE_PATH_FILE)
  message(FATAL_ERROR "INCLUDE_PATH_FILE is not set")
endif()
file(READ ${INCLUDE_PATH_FILE} include_path)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)  # compile only: a header needs no link

# probe(<header> <var>): does `#include "<header>"` compile as a planner source? <var> is the
# answer, <var>_output what the compiler said.
function(probe header var)
  string(MAKE_C_IDENTIFIER ${header} name)
  set(source ${CMAKE_BINARY_DIR}/${name}.cpp)
  file(WRITE ${source} "#include \"${header}\"\nint probe_${name}() { return 0; }\n")
  try_compile(compiled ${CMAKE_BINARY_DIR}/${name} SOURCES ${source}
    CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${include_path}"
    CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
    OUTPUT_VARIABLE output)
  set(${var} ${compiled} PARENT_SCOPE)
  set(${var}_output "${output}" PARENT_SCOPE)
endfunction()

# What a planner uses: these must compile, or the refusals below would prove nothing.
set(allowed
  fdit/planners/force_informed_trees.h  # the planner itself
  fdit/trace/records/observer.h         # the records and the seam it fills them through
  fdit/trace/records/schema.h
  fdit/nn/point_index.h
  fdit/force/coulomb.h)
foreach(header ${allowed})
  probe(${header} ok)
  if(NOT ok)
    message(FATAL_ERROR "a planner source cannot include ${header}, which it needs:\n${ok_output}")
  endif()
  message(STATUS "compiles as a planner source: ${header}")
endforeach()

# Against the flow: a scene (and the robot and box worlds a scene reads), the trace files
# (reader, writer, the header made from a scene) and the drawing stages.
set(refused
  fdit/scene/scene.h
  fdit/scene/scene_file.h
  fdit/robot/robot_model.h
  fdit/trace/trace_reader.h
  fdit/trace/trace_writer.h
  fdit/trace/header.h
  fdit/viz/slice/canvas.h
  fdit/viz/common/palette.h)
foreach(header ${refused})
  probe(${header} ok)
  if(ok)
    message(FATAL_ERROR "a planner source can include ${header}: fdit_planners links its "
                        "library again (src/fdit/planners/CMakeLists.txt), against the data flow "
                        "(docs/design.md, \"Data flow\")")
  endif()
  # The compiler's words differ (gcc: "No such file", clang: "file not found"); both name it.
  string(FIND "${ok_output}" "${header}" named)
  if(named EQUAL -1 OR NOT ok_output MATCHES "(No such file|not found)")
    message(FATAL_ERROR "${header} failed to compile for another reason than not being found:\n"
                        "${ok_output}")
  endif()
  message(STATUS "refused, as it should be: ${header}")
endforeach()
