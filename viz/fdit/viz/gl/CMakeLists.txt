# OSMesa is Mesa's software OpenGL; nothing here may pull in libGL/libOpenGL (with glvnd's libGL
# in the process every gl* call silently does nothing: docs/design.md, "Toolchain facts").
fdit_add_library(viz_gl FOLDER fdit/viz/gl SOURCES gl_program.cpp osmesa_surface.cpp
  PUBLIC fdit::viz_common
  PRIVATE PkgConfig::OSMESA)
