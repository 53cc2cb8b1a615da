#pragma once

#include <stdexcept>

namespace fdit {

// A mistake on the command line (unknown planner, unknown parameter, bad option value). The CLI
// prints the message and exits with code 2, as for InputError.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fdit
