# fdit_viz: everything that draws. It reads traces and scenes through fdit_core and never
# plans; fdit_core never links it.
add_library(fdit_viz STATIC palette.cpp)
target_include_directories(fdit_viz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fdit_viz PUBLIC fdit_core PRIVATE fdit_warnings)

add_subdirectory(slice)  # 2D slices of traces (Cairo: SVG and PNG)
add_subdirectory(arm3d)  # offscreen 3D view of robot scenes (OSMesa)
