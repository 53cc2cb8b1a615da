# The executables, on top of every library: nothing below links them.
if(FDIT_WEB)
  add_subdirectory(fdit-inspect-web)  # the inspector as a web page (Emscripten, WebGL2)
  return()
endif()
add_subdirectory(cli)           # CLI glue the two programs share
add_subdirectory(fdit)          # `fdit`: one subcommand a file
add_subdirectory(fdit-inspect)  # the inspector in a window (GLFW + libGL)
