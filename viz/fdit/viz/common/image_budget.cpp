#include "fdit/viz/common/image_budget.h"

#include <cmath>
#include <stdexcept>

#include "fdit/common/limits.h"

namespace fdit::viz {

void checkImageBudget(double width, double height, std::uint64_t bytes_per_pixel, int max_side) {
  const std::string size = std::to_string(static_cast<long long>(std::llround(width))) + " x " +
                           std::to_string(static_cast<long long>(std::llround(height))) + " px";
  if (!(width <= max_side && height <= max_side)) {
    throw std::invalid_argument("the image would be " + size + ", and it is drawn at most " +
                                std::to_string(max_side) + " px each way");
  }
  const double bytes =
      std::round(width) * std::round(height) * static_cast<double>(bytes_per_pixel);
  if (bytes > static_cast<double>(limitValue(Limit::kImageBytes))) {
    throw std::invalid_argument("the image would be " + size + ", " +
                                formatBytes(static_cast<std::uint64_t>(bytes)) +
                                " in memory, above " + describeLimit(Limit::kImageBytes));
  }
}

}  // namespace fdit::viz
