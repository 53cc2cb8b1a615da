# The window, when GLFW is there (Debian: libglfw3-dev): ImGui's prebuilt GLFW and OpenGL 3
# backends, from libimgui.a. libGL is linked here and nowhere else.
find_package(glfw3 QUIET)
find_package(OpenGL QUIET COMPONENTS OpenGL)
if(glfw3_FOUND AND TARGET OpenGL::GL)
  add_executable(fdit-inspect main.cpp)
  target_link_libraries(fdit-inspect PRIVATE fdit::inspect_cli fdit::viz_inspector fdit::common glfw
                                             OpenGL::GL CLI11::CLI11 fdit_warnings)
  set_target_properties(fdit-inspect PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  message(STATUS "fdit: GLFW found; building the windowed inspector fdit-inspect")
else()
  message(STATUS "fdit: GLFW or OpenGL not found (libglfw3-dev); fdit-inspect left out, "
                 "fdit inspect --screenshot still works")
endif()
