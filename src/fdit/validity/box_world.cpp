#include "fdit/validity/box_world.h"

#include <stdexcept>
#include <utility>

namespace fdit::validity {

BoxWorld::BoxWorld(std::vector<double> lower, std::vector<double> upper,
                   const std::vector<Box>& boxes)
    : lower_(std::move(lower)), upper_(std::move(upper)) {
  const std::size_t n = lower_.size();
  if (upper_.size() != n) throw std::invalid_argument("BoxWorld: bounds of different lengths");
  box_start_.push_back(0);
  for (std::size_t index = 0; index < boxes.size(); ++index) {
    const Box& b = boxes[index];
    if (b.lower.size() != n || b.upper.size() != n) {
      throw std::invalid_argument("BoxWorld: box '" + b.label + "' has the wrong dimension");
    }
    bool empty = false;
    std::vector<Interval> own;
    for (std::size_t a = 0; a < n; ++a) {
      if (b.lower[a] > upper_[a] || b.upper[a] < lower_[a] || b.lower[a] > b.upper[a]) empty = true;
      if (b.lower[a] > lower_[a] || b.upper[a] < upper_[a]) {
        own.push_back({static_cast<std::uint32_t>(a), b.lower[a], b.upper[a]});
      }
    }
    if (empty) continue;  // a box outside the bounds blocks nothing
    intervals_.insert(intervals_.end(), own.begin(), own.end());
    box_start_.push_back(static_cast<std::uint32_t>(intervals_.size()));
    box_index_.push_back(static_cast<int>(index));
  }
}

int BoxWorld::boxContaining(const double* q) const {
  const std::size_t count = box_start_.size() - 1;
  for (std::size_t b = 0; b < count; ++b) {
    bool inside = true;
    for (std::uint32_t i = box_start_[b]; inside && i < box_start_[b + 1]; ++i) {
      const Interval& iv = intervals_[i];
      inside = q[iv.axis] >= iv.lo && q[iv.axis] <= iv.hi;
    }
    if (inside) return box_index_[b];
  }
  return -1;
}

bool BoxWorld::segmentIsFree(const double* a, const double* b) const {
  const std::size_t count = box_start_.size() - 1;
  for (std::size_t box = 0; box < count; ++box) {
    // The segment's parameter range inside the box is the intersection of its ranges inside
    // each constrained slab; the box is hit when that intersection is not empty.
    double t0 = 0.0, t1 = 1.0;
    for (std::uint32_t i = box_start_[box]; t0 <= t1 && i < box_start_[box + 1]; ++i) {
      const Interval& iv = intervals_[i];
      const double from = a[iv.axis], d = b[iv.axis] - from;
      if (d == 0.0) {
        if (from < iv.lo || from > iv.hi) t1 = -1.0;
        continue;
      }
      double enter = (iv.lo - from) / d, leave = (iv.hi - from) / d;
      if (enter > leave) std::swap(enter, leave);
      if (enter > t0) t0 = enter;
      if (leave < t1) t1 = leave;
    }
    if (t0 <= t1) return false;
  }
  return true;
}

bool BoxWorld::isValid(const double* q) const {
  for (std::size_t a = 0; a < lower_.size(); ++a) {
    if (!(q[a] >= lower_[a] && q[a] <= upper_[a])) return false;
  }
  return boxContaining(q) < 0;
}

}  // namespace fdit::validity
