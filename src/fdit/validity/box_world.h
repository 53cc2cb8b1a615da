#pragma once

#include <cstdint>
#include <vector>

#include "fdit/validity/box.h"
#include "fdit/validity/state_checker.h"

namespace fdit::validity {

// Validity in an R^n box world. Each box keeps only the axes along which it is narrower than
// the bounds, so a dividing-walls or random-rectangles box in R^16 costs two comparisons.
class BoxWorld final : public StateChecker {
 public:
  BoxWorld(std::vector<double> lower, std::vector<double> upper, const std::vector<Box>& boxes);

  std::size_t dimension() const override { return lower_.size(); }
  bool isValid(const double* q) const override;
  // True when no point of the closed segment a-b lies in a box (slab test; bounds not checked).
  bool segmentIsFree(const double* a, const double* b) const;
  // Index (into the boxes given) of the first box containing q, or -1; bounds are not checked.
  int boxContaining(const double* q) const;

 private:
  struct Interval {
    std::uint32_t axis;
    double lo, hi;
  };
  std::vector<double> lower_, upper_;
  std::vector<Interval> intervals_;       // every box's constrained axes, box after box
  std::vector<std::uint32_t> box_start_;  // box b's intervals are [box_start_[b], box_start_[b+1])
  std::vector<int> box_index_;            // the given index of each kept box
};

}  // namespace fdit::validity
