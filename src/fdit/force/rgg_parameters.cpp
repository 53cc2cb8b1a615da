#include "fdit/force/rgg_parameters.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace fdit::force {
namespace {

constexpr double kPi = 3.14159265358979323846;

void requireDimension(std::size_t n, const char* who) {
  if (n == 0) throw std::invalid_argument(std::string(who) + ": dimension must be >= 1");
}

void requirePositive(double value, const char* what) {
  if (!(std::isfinite(value) && value > 0)) {
    throw std::invalid_argument(std::string("force: ") + what + " must be finite and > 0");
  }
}

}  // namespace

double unitBallVolume(std::size_t n) {
  requireDimension(n, "force::unitBallVolume");
  const double half = 0.5 * static_cast<double>(n);
  // In logs: pi^(n/2) and Gamma(n/2 + 1) overflow separately long before their ratio does.
  return std::exp(half * std::log(kPi) - std::lgamma(half + 1));
}

std::size_t nearestCount(std::size_t q, std::size_t n, double rewire_factor,
                         NearestCountConstant constant) {
  requireDimension(n, "force::nearestCount");
  requirePositive(rewire_factor, "rewire_factor");
  if (q < 2) return 1;
  const double e = std::exp(1.0), dn = static_cast<double>(n);
  const double log_q = std::log(static_cast<double>(q));
  const double k = constant == NearestCountConstant::kPaper
                       ? std::ceil(rewire_factor * e * (1 + 1.0 / dn) * log_q)
                       : std::ceil(rewire_factor * std::floor(e + e / dn) * log_q);
  return k < 1 ? 1 : static_cast<std::size_t>(k);
}

double connectionRadius(std::size_t q, std::size_t n, double rewire_factor, double measure) {
  requireDimension(n, "force::connectionRadius");
  requirePositive(rewire_factor, "rewire_factor");
  requirePositive(measure, "the informed set's measure");
  if (q < 2) return std::numeric_limits<double>::infinity();
  const double dn = static_cast<double>(n);
  const double dq = static_cast<double>(q);
  return 2 * rewire_factor *
         std::pow((1 + 1 / dn) * (measure / unitBallVolume(n)) * (std::log(dq) / dq), 1 / dn);
}

}  // namespace fdit::force
