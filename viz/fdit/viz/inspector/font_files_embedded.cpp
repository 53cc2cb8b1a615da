// The web page's DejaVu faces: apps/fdit-inspect-web embeds them into the page's file system
// at these paths (Emscripten's --embed-file), so the page needs no font from the network.

#include <filesystem>

#include "fdit/viz/inspector/font_files.h"

namespace fdit::viz {
namespace {

std::optional<std::string> present(const char* path) {
  std::error_code error;
  if (std::filesystem::is_regular_file(path, error)) return std::string(path);
  return std::nullopt;
}

}  // namespace

DejaVuFiles findDejaVuFiles() {
  DejaVuFiles files;
  files.sans = present("/fonts/DejaVuSans.ttf");
  files.bold = present("/fonts/DejaVuSans-Bold.ttf");
  files.oblique = present("/fonts/DejaVuSans-Oblique.ttf");
  files.mono = present("/fonts/DejaVuSansMono.ttf");
  return files;
}

}  // namespace fdit::viz
