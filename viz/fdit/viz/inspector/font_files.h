#pragma once

// Where the inspector's DejaVu faces are: found through fontconfig on a desktop
// (font_files_fontconfig.cpp), embedded in the page in the web build (font_files_embedded.cpp).

#include <optional>
#include <string>

namespace fdit::viz {

struct DejaVuFiles {
  std::optional<std::string> sans, bold, oblique, mono;  // nullopt: not found
};

DejaVuFiles findDejaVuFiles();

}  // namespace fdit::viz
