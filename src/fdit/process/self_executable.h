#pragma once

#include <string>

namespace fdit::process {

// The file of the running program (/proc/self/exe): what a program starts to run more of
// itself, so that its children are this very build. Throws std::runtime_error when the system
// does not say.
std::string selfExecutable();

}  // namespace fdit::process
