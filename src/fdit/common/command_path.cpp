#include "fdit/common/command_path.h"

namespace fdit {

namespace fs = std::filesystem;

std::string commandPath(const fs::path& base, const std::string& file) {
  std::error_code ec;
  const fs::path joined = base / file;
  const fs::path p = fs::weakly_canonical(joined, ec);
  if (ec) return joined.lexically_normal().string();
  const fs::path here = fs::current_path(ec);
  if (ec) return p.string();
  const fs::path rel = p.lexically_relative(here);
  return !rel.empty() && *rel.begin() != ".." ? rel.string() : p.string();
}

bool isRegularFile(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

}  // namespace fdit
