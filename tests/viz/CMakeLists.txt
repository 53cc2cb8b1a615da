# The drawing stages: what a figure shows (pixels, SVG elements), not bytes of a golden file.
add_subdirectory(slice)
add_subdirectory(replay)
add_subdirectory(render)
add_subdirectory(plots)
add_subdirectory(arm3d)
add_subdirectory(gallery)
add_subdirectory(inspector)
