# Sources of this folder, added to fdit_viz: the offscreen 3D view of robot scenes. OSMesa is
# Mesa's software OpenGL; nothing here may pull in libGL/libOpenGL (TOOLCHAIN.md).
target_sources(fdit_viz PRIVATE
  arm_figure.cpp
  camera.cpp
  draw_list.cpp
  offscreen_view.cpp
  rgb_image.cpp
  trace_configurations.cpp
  unit_meshes.cpp
)
target_link_libraries(fdit_viz PRIVATE PkgConfig::OSMESA)
