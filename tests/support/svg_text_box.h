#pragma once

// Where a text of an SVG that SvgCanvas wrote is inked on the page: from its anchor, its font
// size and what Cairo measures for it in DejaVu Sans, the font the PNG is drawn in. For tests
// that labels keep clear of one another and of the page's edges.

#include "fdit/viz/slice/vec2.h"
#include "support/svg_scan.h"

namespace fdit::viz::test {

// The glyphs' ink box, px. std::invalid_argument for a rotated text.
Rect textBox(const SvgText& text);

bool overlaps(const Rect& a, const Rect& b);

}  // namespace fdit::viz::test
