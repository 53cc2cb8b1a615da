#pragma once

#include <cstddef>

namespace fdit::validity {

// The validity seam: everything that plans asks this whether a state is free. Box worlds and
// the robot scene (FCL) sit behind it; planners, motion checks and tests need nothing else.
class StateChecker {
 public:
  virtual ~StateChecker() = default;
  virtual std::size_t dimension() const = 0;
  // `q` holds dimension() coordinates. States outside the bounds are invalid.
  virtual bool isValid(const double* q) const = 0;
};

}  // namespace fdit::validity
