# fdit_viz: everything that draws. It reads traces and scenes through fdit_core and never
# plans; fdit_core never links it.
add_library(fdit_viz STATIC gl_program.cpp markup_escape.cpp osmesa_surface.cpp palette.cpp)
target_include_directories(fdit_viz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fdit_viz PUBLIC fdit_core PRIVATE PkgConfig::OSMESA fdit_warnings)

add_subdirectory(slice)  # 2D slices of traces (Cairo: SVG and PNG)
add_subdirectory(arm3d)  # offscreen 3D view of robot scenes (OSMesa)
add_subdirectory(replay)   # trace -> SliceFrame at a moment; query pick rules
add_subdirectory(render)   # `fdit render` requests: options as text, trace to image files
add_subdirectory(gallery)  # `fdit gallery`: recipes, cached runs, parallel jobs, index.html
add_subdirectory(plots)      # `fdit bench --plots`: the paper's Fig. 6 from benchmark runs
add_subdirectory(inspector)  # `fdit inspect` and fdit-inspect (Dear ImGui): step through a trace
