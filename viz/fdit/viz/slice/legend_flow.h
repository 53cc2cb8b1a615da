#pragma once

// Where a legend's entries go: a symbol and its label each, in centred rows that fit a width.
// The 2D slice figure and the 3D view lay their legends out with it, so both read alike.

#include <string>
#include <vector>

#include "fdit/viz/slice/vec2.h"

namespace fdit::viz {

struct LegendSlot {
  Vec2 symbol_centre;  // px
  Vec2 label_anchor;   // left end of the label's middle line
};

inline double legendRowHeight(double font) {
  return 1.6 * font;
}
// The width a legend symbol is given, px, at `font`.
inline double legendSymbolWidth(double font) {
  return 2.2 * font;
}

// One slot per label, rows from `top` within [left, left + width]; `rows` is set to how many.
std::vector<LegendSlot> flowLegendSlots(const std::vector<std::string>& labels, double left,
                                        double width, double top, double font, int& rows);

}  // namespace fdit::viz
