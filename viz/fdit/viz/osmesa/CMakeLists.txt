# The GL drawing code (../gl) on OSMesa, Mesa's software OpenGL: no display, no GPU. Nothing
# linking this may pull in libGL/libOpenGL (with glvnd's libGL in the process every gl* call
# silently does nothing: docs/design.md, "Toolchain facts").
fdit_add_library(viz_osmesa FOLDER fdit/viz/osmesa
  SOURCES offscreen_view.cpp osmesa_surface.cpp
  PUBLIC fdit::viz_gl fdit::viz_common PkgConfig::OSMESA)
