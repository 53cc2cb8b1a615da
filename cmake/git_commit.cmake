# cmake -DSOURCE=DIR -DOUT=FILE [-DGIT=git] -P git_commit.cmake
#
# Writes FILE, `#define FDIT_GIT_COMMIT "<HEAD of DIR>"` ("" outside a git checkout or without
# git), and only when that changed, so that what includes it is rebuilt only after a commit.
# Run before every build (src/fdit/trace/CMakeLists.txt): a build made after a commit says
# that commit, not the one it was configured from.
set(commit "")
if(GIT)
  execute_process(COMMAND ${GIT} rev-parse HEAD WORKING_DIRECTORY ${SOURCE}
    OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE result ERROR_QUIET)
  if(NOT result EQUAL 0)
    set(commit "")
  endif()
endif()
set(text "#define FDIT_GIT_COMMIT \"${commit}\"\n")
set(old "")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
