# The drawing stages, one library each. They read traces, scenes and benchmark records through
# the core libraries and never plan; nothing in src/ links them.
if(FDIT_WEB)
  # The web inspector: the figure, the 3D view's GL drawing code (on WebGL2) and the
  # inspector's UI, nothing that draws to files through Cairo or OSMesa
  # (cmake/FditWebDependencies.cmake has ImGui).
  add_subdirectory(fdit/viz/common)
  add_subdirectory(fdit/viz/gl)
  add_subdirectory(fdit/viz/slice)
  add_subdirectory(fdit/viz/replay)
  add_subdirectory(fdit/viz/arm3d)
  add_subdirectory(fdit/viz/render)
  add_subdirectory(fdit/viz/inspector)
  return()
endif()
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # pulls in stb, which it needs
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)

add_subdirectory(fdit/viz/common)     # palette, RGB images and PNG encoding, markup escaping
add_subdirectory(fdit/viz/gl)         # GL drawing code: shaders, DrawList rasteriser (no GL linked)
add_subdirectory(fdit/viz/osmesa)     # that code on OSMesa, offscreen (no libGL)
add_subdirectory(fdit/viz/slice)      # 2D slice figures on a Canvas: Cairo PNG, SVG
add_subdirectory(fdit/viz/replay)     # trace -> SliceFrame at a moment; query pick rules
add_subdirectory(fdit/viz/arm3d)      # offscreen 3D view of robot scenes (OSMesa)
add_subdirectory(fdit/viz/render)     # `fdit render` requests: trace to PNG/SVG/HTML files
add_subdirectory(fdit/viz/render3d)   # `fdit render3d --query`: query steps in 3D (OSMesa)
add_subdirectory(fdit/viz/plots)      # the paper's Fig. 6 from benchmark records
add_subdirectory(fdit/viz/gallery)    # recipes, cached runs, parallel jobs, index.html
add_subdirectory(fdit/viz/inspector)  # step through a trace in Dear ImGui
