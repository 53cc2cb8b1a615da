#include "fdit/process/self_executable.h"

#include <filesystem>
#include <stdexcept>

namespace fdit::process {

std::string selfExecutable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || self.empty()) {
    throw std::runtime_error("cannot find this program's own file (/proc/self/exe): " +
                             ec.message());
  }
  return self.string();
}

}  // namespace fdit::process
