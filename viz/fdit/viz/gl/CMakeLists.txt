# The GL drawing code: shaders in the GLSL 3.30 core / ES 3.00 subset, a DrawList rasteriser and
# framebuffers of its own. It links no GL library: the program that uses it does (libOSMesa
# for `fdit` and the tests through ../osmesa, libGL for the fdit-inspect window, WebGL2 under
# Emscripten), so the same code draws into every one of them (gl_api.h).
fdit_add_library(viz_gl FOLDER fdit/viz/gl
  SOURCES camera.cpp draw_list.cpp gl_program.cpp render_target.cpp scene_renderer.cpp
          unit_meshes.cpp view_size.cpp
  PUBLIC Eigen3::Eigen fdit::viz_common)
