#include "fdit/force/charge_set.h"

namespace fdit::force {

double invalidShare(const ChargeSet& charges) {
  if (charges.count == 0) return 0;
  std::size_t invalid = 0;
  for (std::size_t i = 0; i < charges.count; ++i) invalid += charges.signs[i] < 0 ? 1 : 0;
  return static_cast<double>(invalid) / static_cast<double>(charges.count);
}

}  // namespace fdit::force
