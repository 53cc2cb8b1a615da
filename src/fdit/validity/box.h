#pragma once

#include <string>
#include <vector>

namespace fdit::validity {

// An axis-aligned box obstacle. Boxes are closed: a state on a face is in collision.
struct Box {
  std::vector<double> lower;
  std::vector<double> upper;
  std::string label;  // which generator or file entry made it, for figures and messages
};

}  // namespace fdit::validity
