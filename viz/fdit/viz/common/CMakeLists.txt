# libdeflate compresses the PNG data (png_writer.cpp says why not libpng).
fdit_add_library(viz_common FOLDER fdit/viz/common
  SOURCES image_budget.cpp markup_escape.cpp palette.cpp png_writer.cpp rgb_image.cpp
  PRIVATE fdit::common PkgConfig::DEFLATE)
