#pragma once

#include <cstddef>
#include <cstdint>

namespace fdit::force {

// A set of charges as the planner holds them after a neighbour query: positions row-major
// (count * dimension doubles) and one sign each, +1 a valid sample (attracts), -1 an invalid
// one (repels). A view: the caller owns the buffers.
struct ChargeSet {
  std::size_t dimension = 0;
  std::size_t count = 0;
  const double* positions = nullptr;
  const std::int8_t* signs = nullptr;
};

// Phi, the invalid share of a charge set: #(sign < 0) / count, 0 for an empty set.
double invalidShare(const ChargeSet& charges);

}  // namespace fdit::force
