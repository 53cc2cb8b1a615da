#pragma once

#include <cstddef>
#include <cstdint>

namespace fdit::force {

// Lebesgue measure of the unit ball in R^n: pi^(n/2) / Gamma(n/2 + 1).
double unitBallVolume(std::size_t n);

// The constant k_rgg in k(q): the paper's e * (1 + 1/n), or OMPL's, which stores e + e/n in an
// integer and so uses floor(e + e/n): 3 in R^3-R^9, 2 from R^10 on (OMPL's EIT* and the
// authors' FDIT* both do).
enum class NearestCountConstant : std::uint8_t { kPaper, kOmplInteger };

// EIT*'s neighbour count (paper Eq. 2): k(q) = ceil(rewire_factor * k_rgg * log q), q the
// number of valid samples; at least 1.
std::size_t nearestCount(std::size_t q, std::size_t n, double rewire_factor,
                         NearestCountConstant constant = NearestCountConstant::kPaper);

// The connection radius (paper Eq. 1):
//   r(q) = 2 * rewire_factor * ((1 + 1/n) * (measure / unitBallVolume(n)) * (log q / q))^(1/n),
// `measure` the Lebesgue measure of the informed set. For q < 2 there is no density to speak
// of and it returns infinity (every sample is a neighbour).
double connectionRadius(std::size_t q, std::size_t n, double rewire_factor, double measure);

}  // namespace fdit::force
