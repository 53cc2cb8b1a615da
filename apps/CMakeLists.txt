# The executables, on top of every library: nothing below links them.
if(FDIT_WEB)
  add_subdirectory(fdit-inspect-web)  # the inspector as a web page (Emscripten, WebGL2)
  return()
endif()
add_subdirectory(cli)             # CLI glue every command shares (number checks)
if(FDIT_VIZ)
  add_subdirectory(inspect_cli)   # the inspector's options, for fdit-draw and fdit-inspect
endif()
add_subdirectory(fdit)            # `fdit` and `fdit-draw`: one subcommand a file
if(FDIT_VIZ)
  add_subdirectory(fdit-inspect)  # the inspector in a window (GLFW + libGL)
endif()
