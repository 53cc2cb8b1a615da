fdit_add_library(trace FOLDER fdit/trace
  SOURCES binary_codec.cpp byte_source.cpp csv_export.cpp events.cpp header.cpp json_codec.cpp
          replay.cpp trace_diff.cpp trace_index.cpp trace_reader.cpp trace_writer.cpp
  PUBLIC fdit::scene
  PRIVATE fdit::common zstd::libzstd_shared PkgConfig::DEFLATE nlohmann_json::nlohmann_json
          Threads::Threads)  # the trace writer encodes on a thread of its own

# The commit this build was configured from, for trace headers; empty outside a git checkout
# (a tarball build) or without git.
set(FDIT_GIT_COMMIT "")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE FDIT_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE git_result ERROR_QUIET)
  if(NOT git_result EQUAL 0)
    set(FDIT_GIT_COMMIT "")
  endif()
endif()
set_source_files_properties(header.cpp PROPERTIES
  COMPILE_DEFINITIONS "FDIT_GIT_COMMIT=\"${FDIT_GIT_COMMIT}\"")
