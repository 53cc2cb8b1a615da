#include "fdit/viz/gallery/read_file.h"

#include <fstream>
#include <sstream>

#include "fdit/common/input_error.h"

namespace fdit::viz::gallery {

std::string readFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path}, "cannot read " + what);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace fdit::viz::gallery
