#pragma once

#include <string>

namespace fdit::viz {

// A text's width at `size` px, estimated from DejaVu Sans's advance widths (a little over), so
// a layout does not depend on which backend measures.
double estimateTextWidth(const std::string& utf8, double size);

}  // namespace fdit::viz
