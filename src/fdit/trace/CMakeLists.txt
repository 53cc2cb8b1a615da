# Trace files: the two encodings, reading (with an index), writing, diff, replay checks and
# CSV export. The only stage that sees both records and scenes: a header embeds its scene.
add_subdirectory(records)
fdit_add_library(trace FOLDER fdit/trace
  SOURCES binary_codec.cpp byte_source.cpp csv_export.cpp header.cpp json_codec.cpp replay.cpp
          sample_slots.cpp index_file.cpp index_temp_files.cpp replay_checkpoints.cpp run_frame.cpp
          trace_diff.cpp trace_index.cpp trace_reader.cpp trace_verdict.cpp
          trace_writer.cpp
  PUBLIC fdit::trace_records fdit::scene
  PRIVATE fdit::common zstd::libzstd_shared PkgConfig::DEFLATE nlohmann_json::nlohmann_json
          Threads::Threads)  # the trace writer encodes on a thread of its own

# The commit the build is made from, for trace headers and benchmark rows: a header written
# before every build (cmake/git_commit.cmake; rewritten only when HEAD moved, so header.cpp
# recompiles only then); empty outside a git checkout (a tarball build) or without git.
find_package(Git QUIET)
set(commit_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(fdit_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${commit_dir}/fdit_git_commit.h
          -DGIT=$<$<BOOL:${GIT_FOUND}>:${GIT_EXECUTABLE}> -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${commit_dir}/fdit_git_commit.h
  VERBATIM)
add_dependencies(fdit_trace fdit_git_commit)
target_include_directories(fdit_trace PRIVATE ${commit_dir})
