#include "fdit/viz/slice/arrow_scale.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdit::viz {

ArrowScale::ArrowScale(ArrowScaling scaling, const std::vector<double>& magnitudes, double decades)
    : scaling_(scaling), decades_(decades) {
  if (!(decades > 0)) throw std::invalid_argument("the arrow scale needs decades > 0");
  for (double m : magnitudes) {
    if (!(m >= 0) || !std::isfinite(m)) {
      throw std::invalid_argument("force magnitudes must be finite and >= 0");
    }
    largest_ = std::max(largest_, m);
  }
}

double ArrowScale::decadesSpanned(const std::vector<double>& magnitudes) {
  double smallest = 0, largest = 0;
  for (double m : magnitudes) {
    if (!(m > 0) || !std::isfinite(m)) continue;
    smallest = smallest == 0 ? m : std::min(smallest, m);
    largest = std::max(largest, m);
  }
  if (largest == 0) return 1;
  return std::max(1.0, std::ceil(std::log10(largest / smallest) - 1e-9));
}

double ArrowScale::fraction(double magnitude) const {
  if (!(magnitude > 0) || largest_ == 0) return 0;
  const double ratio = std::min(magnitude / largest_, 1.0);
  if (scaling_ == ArrowScaling::kNormalised) return ratio;
  const double t = std::clamp(1 + std::log10(ratio) / decades_, 0.0, 1.0);
  return kLogFloor + (1 - kLogFloor) * t;
}

std::string ArrowScale::describe() const {
  if (scaling_ == ArrowScaling::kNormalised) return "linear in |F|";
  const double rounded = std::round(decades_);
  std::string span = std::to_string(decades_);
  if (std::abs(decades_ - rounded) < 1e-9) span = std::to_string(static_cast<int>(rounded));
  return "log\u2081\u2080 |F|, " + span + (span == "1" ? " decade" : " decades");
}

}  // namespace fdit::viz
