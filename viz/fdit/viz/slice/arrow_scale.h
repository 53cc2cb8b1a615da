#pragma once

#include <string>
#include <vector>

namespace fdit::viz {

// How a charge's force contribution becomes an arrow length. Contributions fall off as
// 1 / r^(n-1), so in a charge set they span orders of magnitude: a linear (normalised) scale
// hides all but the nearest few, a log scale shows every one.
enum class ArrowScaling { kNormalised, kLogarithmic };

class ArrowScale {
 public:
  // Fitted to the largest of `magnitudes`; `decades` is the range the log scale spans.
  ArrowScale(ArrowScaling scaling, const std::vector<double>& magnitudes, double decades = 3);
  // The whole decades from the smallest non-zero magnitude to the largest, at least 1.
  static double decadesSpanned(const std::vector<double>& magnitudes);

  // Length as a fraction of the longest arrow, in [0, 1]: m / max when normalised; on the log
  // scale 1 at the max falling linearly in log10 m to kLogFloor at `decades` below (and
  // below that), so every non-zero contribution stays visible. 0 for m == 0.
  double fraction(double magnitude) const;
  // What the scale is, for the legend ("log10 |F|, 3 decades" or "linear in |F|").
  std::string describe() const;

  static constexpr double kLogFloor = 0.2;

 private:
  ArrowScaling scaling_;
  double largest_ = 0;
  double decades_ = 3;
};

}  // namespace fdit::viz
