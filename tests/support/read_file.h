#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace fdit {

// A whole file's bytes ("" when it cannot be read): what tests compare or scan.
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace fdit
