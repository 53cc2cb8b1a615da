// What a slice figure says in words: its caption lines and legend entries, and where the
// legend's entries go.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "fdit/viz/slice/figure_plan.h"
#include "fdit/viz/slice/legend_flow.h"

namespace fdit::viz {
namespace {

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

}  // namespace

double estimateTextWidth(const std::string& utf8, double size) {
  // Advance widths of DejaVu Sans in em, by kind of character, rounded up a little; anything
  // outside ASCII (Greek, subscripts, symbols) counts as a wide letter.
  double ems = 0;
  for (char ch : utf8) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c & 0xC0) == 0x80) continue;  // continues a UTF-8 sequence
    if (c >= 0x80) {
      ems += 0.66;
    } else if (c == ' ') {
      ems += 0.32;
    } else if (std::isdigit(c)) {
      ems += 0.64;
    } else if (std::isupper(c)) {
      ems += 0.72;
    } else if (std::strchr("ijlt.,:;'|!()[]f", c) != nullptr) {
      ems += 0.36;
    } else if (std::strchr("mw", c) != nullptr) {
      ems += 0.94;
    } else {
      ems += 0.62;
    }
  }
  return ems * size;
}

std::vector<std::string> captionLines(const FigurePlan& plan) {
  const SliceFrame& f = *plan.frame;
  std::vector<std::string> lines = momentCaption(f);
  if (f.dimension() > 2) {
    const auto on = std::count(plan.on_slab.begin(), plan.on_slab.end(), 1);
    lines.push_back("slice " + plan.axisName(plan.slice.axis_x) + "\u2013" +
                    plan.axisName(plan.slice.axis_y) + " through the " +
                    (plan.options.through ? "point given"
                     : f.query            ? "query vertex"
                                          : "start") +
                    ", slab \u00B1" + format("%.3g", plan.slice.slab_half_width) + ": " +
                    std::to_string(on) + " of " + std::to_string(f.samples.size()) +
                    " samples on it");
  }
  return lines;
}

std::vector<LegendItem> legendContents(const FigurePlan& plan) {
  using Symbol = LegendItem::Symbol;
  const SliceFrame& f = *plan.frame;
  const Layers& on = plan.options.layers;
  const bool any_valid =
      std::any_of(f.samples.begin(), f.samples.end(), [](const FrameSample& s) { return s.valid; });
  const bool any_invalid = std::any_of(f.samples.begin(), f.samples.end(),
                                       [](const FrameSample& s) { return !s.valid; });
  const bool any_charge_arrow =
      std::any_of(plan.charge_arrows.begin(), plan.charge_arrows.end(),
                  [](const std::optional<ArrowPlacement>& a) { return a.has_value(); });
  std::vector<LegendItem> items;
  auto add = [&items](bool shown, Symbol symbol, std::string label) {
    if (shown) items.push_back({symbol, std::move(label), {}, {}});
  };
  // The paper's Fig. 3 strip first, in its words.
  add(on.valid_samples && any_valid, Symbol::kValid, "Valid Samples (Positive)");
  add(on.invalid_samples && any_invalid, Symbol::kInvalid, "Invalid Samples (Negative)");
  add(on.resultant && plan.resultant.has_value(), Symbol::kResultant, "Resultant Force");
  add(on.charges && any_charge_arrow, Symbol::kCharges, "Charge Forces (" + plan.arrow_scale + ")");
  add(on.search_ellipse && plan.search_section.has_value(), Symbol::kSearchEllipse,
      "Search Ellipse");
  add(on.informed_set && plan.informed_section.has_value(), Symbol::kInformedSet, "Informed Set");
  add(on.tree && !f.tree.empty(), Symbol::kTree, "Forward Tree");
  add(on.path && f.path.size() >= 2, Symbol::kPath, "Solution Path");
  // A zoomed window may leave start or goal out; the legend lists what the plot shows.
  const PlaneBox& w = plan.transform.window();
  auto inWindow = [&](const std::vector<double>& q) {
    const Vec2 p = plan.slice.project(q);
    return p.x >= w.lower.x && p.x <= w.upper.x && p.y >= w.lower.y && p.y <= w.upper.y;
  };
  add(on.start_goal && inWindow(f.start), Symbol::kStart, "Start");
  add(on.start_goal && inWindow(f.goal), Symbol::kGoal, "Goal");
  return items;
}

std::vector<LegendSlot> flowLegendSlots(const std::vector<std::string>& labels, double left,
                                        double width, double top, double font, int& rows) {
  const double symbol_width = legendSymbolWidth(font), symbol_gap = 0.5 * font,
               item_gap = 1.4 * font;
  const double row_height = legendRowHeight(font);
  auto item_width = [&](const std::string& label) {
    return symbol_width + symbol_gap + estimateTextWidth(label, font);
  };
  std::vector<LegendSlot> slots(labels.size());
  rows = 0;
  std::size_t first = 0;
  while (first < labels.size()) {
    double used = item_width(labels[first]);
    std::size_t end = first + 1;
    while (end < labels.size() && used + item_gap + item_width(labels[end]) <= width) {
      used += item_gap + item_width(labels[end]);
      ++end;
    }
    double x = left + (width - used) / 2;
    const double y = top + (rows + 0.5) * row_height;
    for (std::size_t i = first; i < end; ++i) {
      slots[i].symbol_centre = {x + symbol_width / 2, y};
      slots[i].label_anchor = {x + symbol_width + symbol_gap, y};
      x += item_width(labels[i]) + item_gap;
    }
    ++rows;
    first = end;
  }
  return slots;
}

// Places the legend items in rows that fit `width`, centring each row; returns the row count.
int flowLegend(std::vector<LegendItem>& items, double left, double width, double top, double font) {
  std::vector<std::string> labels;
  for (const LegendItem& item : items) labels.push_back(item.label);
  int rows = 0;
  const std::vector<LegendSlot> slots = flowLegendSlots(labels, left, width, top, font, rows);
  for (std::size_t i = 0; i < items.size(); ++i) {
    items[i].symbol_centre = slots[i].symbol_centre;
    items[i].label_anchor = slots[i].label_anchor;
  }
  return rows;
}

// The tip pulled back along the arrow so it stays `margin` inside `plot` (the head must show);
// unchanged when the tail itself is outside.

}  // namespace fdit::viz
