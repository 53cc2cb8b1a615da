#pragma once

#include <cstddef>
#include <vector>

namespace fdit::trace {

// A sample's point, a view of an array of coordinates that holds many samples' points one after
// another (a replay state's, a frame's), so that a set of 70,000 points is one allocation, not
// one a point. Valid while that array lives and is not regrown.
class PointView {
 public:
  PointView() = default;
  PointView(const double* data, std::size_t size) : data_(data), size_(size) {}
  // Implicit, so a function of a point takes a vector (a centre, a bound) and a view alike.
  PointView(const std::vector<double>& v)  // NOLINT(google-explicit-constructor)
      : data_(v.data()), size_(v.size()) {}

  const double* data() const { return data_; }
  const double* begin() const { return data_; }
  const double* end() const { return data_ + size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  double operator[](std::size_t i) const { return data_[i]; }
  std::vector<double> vector() const { return {begin(), end()}; }

 private:
  const double* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace fdit::trace
