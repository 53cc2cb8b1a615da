#pragma once

#include <string>

namespace fdit::viz::gallery {

// The file's bytes; InputError "cannot read <what>" at the file when it cannot be read.
std::string readFile(const std::string& path, const std::string& what);

}  // namespace fdit::viz::gallery
