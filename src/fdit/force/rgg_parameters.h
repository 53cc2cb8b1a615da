#pragma once

#include <cstddef>

namespace fdit::force {

// Lebesgue measure of the unit ball in R^n: pi^(n/2) / Gamma(n/2 + 1).
double unitBallVolume(std::size_t n);

// EIT*'s neighbour count (paper Eq. 2): k(q) = ceil(rewire_factor * e * (1 + 1/n) * log q),
// q the number of valid samples; at least 1.
std::size_t nearestCount(std::size_t q, std::size_t n, double rewire_factor);

// The connection radius (paper Eq. 1):
//   r(q) = 2 * rewire_factor * ((1 + 1/n) * (measure / unitBallVolume(n)) * (log q / q))^(1/n),
// `measure` the Lebesgue measure of the informed set. For q < 2 there is no density to speak
// of and it returns infinity (every sample is a neighbour).
double connectionRadius(std::size_t q, std::size_t n, double rewire_factor, double measure);

}  // namespace fdit::force
