#pragma once

#include <string>
#include <string_view>

namespace fdit::viz {

// Appends text escaped for XML and HTML (& < > "). With `keep_space_runs` a space after a space
// becomes a no-break space, since SVG and HTML collapse runs of spaces.
void appendEscaped(std::string& out, std::string_view text, bool keep_space_runs = false);

inline std::string escaped(std::string_view text) {
  std::string out;
  appendEscaped(out, text);
  return out;
}

}  // namespace fdit::viz
