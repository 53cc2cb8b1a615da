#include "slice/figure_plan.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace fdit::viz {
namespace {

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

double norm(const std::vector<double>& v) {
  return std::sqrt(std::inner_product(v.begin(), v.end(), v.begin(), 0.0));
}

double meanExtent(const SliceFrame& f) {
  double sum = 0;
  for (std::size_t i = 0; i < f.dimension(); ++i) sum += f.upper[i] - f.lower[i];
  return sum / static_cast<double>(f.dimension());
}

Slice resolveSlice(const SliceFrame& f, const FigureOptions& o, const Ellipsoid* search,
                   const trace::RefinementStep* step) {
  const std::size_t n = f.dimension();
  Slice s;
  const auto axes =
      o.axes ? *o.axes : defaultAxes(n, search, step != nullptr ? &step->resultant : nullptr);
  s.axis_x = axes.first;
  s.axis_y = axes.second;
  s.through = o.through ? *o.through : (f.query ? f.query->centre : f.start);
  if (s.through.size() != n) {
    throw std::invalid_argument("the slice's point has " + std::to_string(s.through.size()) +
                                " coordinates, expected " + std::to_string(n));
  }
  s.slab_half_width = o.slab_half_width ? *o.slab_half_width : 0.05 * meanExtent(f);
  checkSlice(s);
  return s;
}

// The plot window: the bounds, or a square around the query that holds its ellipse and
// charges, moved inside the bounds where it fits.
PlaneBox resolveWindow(const SliceFrame& f, const FigureOptions& o, const FigurePlan& plan) {
  if (o.window) return *o.window;
  const PlaneBox bounds{plan.slice.project(f.lower), plan.slice.project(f.upper)};
  if (o.zoom == Zoom::kBounds || !f.query) return bounds;
  const Vec2 c = plan.slice.project(f.query->centre);
  double reach = 0;
  if (plan.search_section) {
    reach = (plan.search_section->centre - c).length() + plan.search_section->semi_major;
  }
  for (const trace::Charge& charge : plan.step->charges) {
    reach = std::max(reach, (plan.slice.project(plan.coordinates(charge.id)) - c).length());
  }
  if (!(reach > 0)) reach = 0.1 * meanExtent(f);
  const double half = 1.25 * reach;
  auto span = [half](double centre, double lo, double hi) {
    if (2 * half >= hi - lo) return std::make_pair(lo, hi);
    const double from = std::clamp(centre - half, lo, hi - 2 * half);
    return std::make_pair(from, from + 2 * half);
  };
  const auto [x0, x1] = span(c.x, bounds.lower.x, bounds.upper.x);
  const auto [y0, y1] = span(c.y, bounds.lower.y, bounds.upper.y);
  return {{x0, y0}, {x1, y1}};
}

bool isBall(const trace::Ellipsoid& e) {
  if (e.model != "axis") return false;
  return std::all_of(e.v.begin(), e.v.end(), [](double v) { return v == 1.0; });
}

std::vector<std::string> captionLines(const FigurePlan& plan) {
  const SliceFrame& f = *plan.frame;
  std::vector<std::string> lines;
  if (!f.title.empty()) lines.push_back(f.title);
  const std::string dot = " \u00B7 ";
  const std::string when = f.time ? " (t = " + format("%.3g", *f.time) + " s)" : "";
  if (plan.step != nullptr) {
    const trace::QueryEvent& q = *f.query;
    std::string where = "batch " + std::to_string(f.batch) + when + dot + "query " +
                        std::to_string(q.query) + " at vertex " + std::to_string(q.vertex) + dot +
                        "step " + std::to_string(f.step + 1) + " of " +
                        std::to_string(q.steps.size());
    if (isBall(plan.step->ellipsoid)) where += " (ball)";
    if (q.steps.size() > 1 && f.step == q.chosen_step) where += " (chosen)";
    lines.push_back(where);
    const std::string gap = "    ";
    lines.push_back("k = " + std::to_string(q.k) + gap +
                    "negatives = " + std::to_string(plan.step->negatives) + gap +
                    "positives = " + std::to_string(plan.step->positives) + gap +
                    "\u03A6 = " + format("%.2f", plan.step->phi));
  } else {
    const auto invalid = std::count_if(f.samples.begin(), f.samples.end(),
                                       [](const trace::Sample& s) { return !s.valid; });
    lines.push_back("batch " + std::to_string(f.batch) + when + dot +
                    std::to_string(f.samples.size()) + " samples (" + std::to_string(invalid) +
                    " invalid)" + dot + std::to_string(f.tree.size()) + " tree edges");
    lines.push_back(std::isfinite(f.best_cost) ? "best cost " + format("%.4g", f.best_cost)
                                               : "no solution yet");
  }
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
  const bool any_valid = std::any_of(f.samples.begin(), f.samples.end(),
                                     [](const trace::Sample& s) { return s.valid; });
  const bool any_invalid = std::any_of(f.samples.begin(), f.samples.end(),
                                       [](const trace::Sample& s) { return !s.valid; });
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

// Places the legend items in rows that fit `width`, centring each row; returns the row count.
int flowLegend(std::vector<LegendItem>& items, double left, double width, double top, double font) {
  const double symbol_width = 2.2 * font, symbol_gap = 0.5 * font, item_gap = 1.4 * font;
  const double row_height = 1.6 * font;
  auto item_width = [&](const LegendItem& item) {
    return symbol_width + symbol_gap + estimateTextWidth(item.label, font);
  };
  int rows = 0;
  std::size_t first = 0;
  while (first < items.size()) {
    double used = item_width(items[first]);
    std::size_t end = first + 1;
    while (end < items.size() && used + item_gap + item_width(items[end]) <= width) {
      used += item_gap + item_width(items[end]);
      ++end;
    }
    double x = left + (width - used) / 2;
    const double y = top + (rows + 0.5) * row_height;
    for (std::size_t i = first; i < end; ++i) {
      items[i].symbol_centre = {x + symbol_width / 2, y};
      items[i].label_anchor = {x + symbol_width + symbol_gap, y};
      x += item_width(items[i]) + item_gap;
    }
    ++rows;
    first = end;
  }
  return rows;
}

// The tip pulled back along the arrow so it stays `margin` inside `plot` (the head must show);
// unchanged when the tail itself is outside.
Vec2 keepInside(Vec2 tail, Vec2 tip, const Rect& plot, double margin) {
  const Rect inner{plot.x + margin, plot.y + margin, plot.width - 2 * margin,
                   plot.height - 2 * margin};
  if (!inner.contains(tail)) return tip;
  const Vec2 d = tip - tail;
  double t = 1;
  auto limit = [&t](double from, double delta, double lo, double hi) {
    if (delta > 0 && from + t * delta > hi) t = (hi - from) / delta;
    if (delta < 0 && from + t * delta < lo) t = (lo - from) / delta;
  };
  limit(tail.x, d.x, inner.x, inner.right());
  limit(tail.y, d.y, inner.y, inner.bottom());
  return tail + d * t;
}

void placeArrows(FigurePlan& plan) {
  if (plan.step == nullptr) return;
  const trace::RefinementStep& step = *plan.step;
  const Vec2 tail = plan.toPixel(plan.frame->query->centre);
  // Arrows scale with the ellipse as drawn, within limits that keep them readable.
  double typical = 0.15 * plan.plot.width;
  if (plan.search_section) {
    typical = plan.transform.pixelsPerUnit() *
              std::sqrt(plan.search_section->semi_major * plan.search_section->semi_minor);
  }
  const double font = plan.sizes.font;
  const double longest = std::clamp(0.75 * typical, 2.0 * font, 0.2 * plan.plot.width);
  const double resultant_length = std::clamp(1.1 * typical, 2.6 * font, 0.28 * plan.plot.width);
  const double margin = plan.sizes.resultant_arrow.head_width;

  // An arrow is the scaled n-D arrow projected onto the plane (a force mostly across the plane
  // draws short), in page directions (y down).
  auto projected = [&plan](const std::vector<double>& v) {
    const Vec2 in_plane = plan.slice.project(v);
    return Vec2{in_plane.x, -in_plane.y} * (1 / norm(v));
  };
  std::vector<double> magnitudes;
  for (const trace::Charge& c : step.charges) {
    magnitudes.push_back(c.force.empty() ? 0 : norm(c.force));
  }
  const double decades = plan.options.arrow_decades ? *plan.options.arrow_decades
                                                    : ArrowScale::decadesSpanned(magnitudes);
  const ArrowScale scale(plan.options.arrow_scaling, magnitudes, decades);
  plan.arrow_scale = scale.describe();
  std::vector<Vec2> arrows(step.charges.size());
  double reach = 0;
  for (std::size_t i = 0; i < step.charges.size(); ++i) {
    const double fraction = scale.fraction(magnitudes[i]);
    if (fraction > 0) arrows[i] = projected(step.charges[i].force) * fraction;
    reach = std::max(reach, arrows[i].length());
  }
  // In R^n every arrow is shortened by its projection; one common factor makes the longest
  // drawn arrow full length again and keeps their ratios (in R^2 it is 1).
  plan.charge_arrows.assign(step.charges.size(), std::nullopt);
  for (std::size_t i = 0; i < arrows.size() && reach > 0; ++i) {
    const Vec2 tip = tail + arrows[i] * (longest / reach);
    if ((tip - tail).length() < 0.5) continue;  // (almost) perpendicular to the plane
    plan.charge_arrows[i] =
        ArrowPlacement{tail, keepInside(tail, tip, plan.plot, margin), step.charges[i].sign > 0};
  }
  if (!step.resultant.empty() && norm(step.resultant) > 0) {
    const Vec2 tip = tail + projected(step.resultant) * resultant_length;
    if ((tip - tail).length() >= 0.5) {
      plan.resultant = ArrowPlacement{tail, keepInside(tail, tip, plan.plot, margin), true};
    }
  }
}

FigureSizes sizesFor(double font, const Rect& plot) {
  FigureSizes s;
  s.font = font;
  s.tick_text = 0.62 * font;
  s.axis_title_text = 0.72 * font;
  s.legend_text = 0.68 * font;
  s.caption_text = 0.72 * font;
  s.bar_title_text = 0.55 * font;
  s.bar_label_text = 0.5 * font;
  s.sample_radius = std::clamp(plot.width / 190, 1.5, 0.2 * font);
  s.charge_radius = 1.5 * s.sample_radius;
  s.tree_width = std::max(0.8, font / 32);
  s.path_width = font / 8;
  s.ellipse_width = font / 10;
  s.informed_width = font / 14;
  s.marker = 0.42 * font;
  s.charge_arrow = {palette::kAttraction, font / 16, 0.36 * font, 0.28 * font};
  s.resultant_arrow = {palette::kResultantForce, font / 7, 0.62 * font, 0.5 * font};
  return s;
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

const std::vector<double>& FigurePlan::coordinates(trace::SampleId id) const {
  return frame->samples[sample_index.at(id)].x;
}

std::string FigurePlan::axisName(std::size_t axis) const {
  if (!frame->axis_names.empty()) return frame->axis_names[axis];
  static const char* const kSubscripts[] = {"\u2080", "\u2081", "\u2082", "\u2083", "\u2084",
                                            "\u2085", "\u2086", "\u2087", "\u2088", "\u2089"};
  std::string name = "x";
  for (char digit : std::to_string(axis)) name += kSubscripts[digit - '0'];
  return name;
}

FigurePlan planFigure(const SliceFrame& frame, const FigureOptions& options) {
  validateFrame(frame);
  if (!(options.font_scale > 0)) throw std::invalid_argument("font_scale must be positive");
  FigurePlan plan;
  plan.frame = &frame;
  plan.options = options;
  for (std::size_t i = 0; i < frame.samples.size(); ++i) plan.sample_index[frame.samples[i].id] = i;

  plan.step = frame.currentStep();
  if (plan.step != nullptr) plan.search = ellipsoidOf(frame.query->centre, plan.step->ellipsoid);
  plan.slice = resolveSlice(frame, options, plan.search ? &*plan.search : nullptr, plan.step);
  plan.on_slab.resize(frame.samples.size());
  for (std::size_t i = 0; i < frame.samples.size(); ++i) {
    plan.on_slab[i] = plan.slice.onSlab(frame.samples[i].x) ? 1 : 0;
  }
  if (plan.search) plan.search_section = plan.search->section(plan.slice);
  if (const auto informed = informedSet(frame.start, frame.goal, frame.best_cost)) {
    plan.informed_section = informed->section(plan.slice);
  }
  const PlaneBox window = resolveWindow(frame, options, plan);

  // Layout, top to bottom: plot (with its tick labels and axis names), legend, caption, bars.
  const Layers& on = options.layers;
  const double w = options.page.width, h = options.page.height;
  const double font = std::min(w, h) / 36 * options.font_scale;
  const double pad = 0.6 * font;
  plan.page = {0, 0, w, h};

  // Arrow scale text is part of the legend, so arrows are placed (with a provisional plot)
  // before the legend is laid out, and again once the plot is final.
  plan.transform = PlaneToPixel(window, {pad, pad, w - 2 * pad, h - 2 * pad});
  plan.plot = plan.transform.plot();
  plan.sizes = sizesFor(font, plan.plot);
  placeArrows(plan);

  double bottom = h - pad;
  const bool bars = on.dimension_bars && frame.dimension() > 2 && plan.step != nullptr;
  if (bars) {
    const double height = 4.8 * font;
    plan.bars = {pad, bottom - height, w - 2 * pad, height};
    bottom -= height + 0.4 * font;
  }
  if (on.caption) {
    plan.caption_lines = captionLines(plan);
    const double height =
        1.35 * plan.sizes.caption_text * static_cast<double>(plan.caption_lines.size());
    plan.caption = {pad, bottom - height, w - 2 * pad, height};
    bottom -= height + 0.3 * font;
  }
  if (on.legend) {
    plan.legend_items = legendContents(plan);
    const int rows = flowLegend(plan.legend_items, pad, w - 2 * pad, 0, plan.sizes.legend_text);
    const double height = rows * 1.6 * plan.sizes.legend_text;
    plan.legend = {pad, bottom - height, w - 2 * pad, height};
    for (LegendItem& item : plan.legend_items) {
      item.symbol_centre.y += plan.legend.y;
      item.label_anchor.y += plan.legend.y;
    }
    bottom -= height + 0.3 * font;
  }

  Rect area{pad, pad, w - 2 * pad, bottom - pad};
  if (on.axes) {
    const double tick_font = plan.sizes.tick_text, title_font = plan.sizes.axis_title_text;
    double label_width = 0;
    const auto ticks = niceTicks(window.lower.y, window.upper.y, 5);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
    for (double t : ticks)
      label_width = std::max(label_width, estimateTextWidth(tickLabel(t, step), tick_font));
    const double left = 1.5 * title_font + label_width + 0.6 * font;
    const double below = 0.3 * font + 1.3 * tick_font + 1.5 * title_font;
    area = {area.x + left, area.y + 0.5 * tick_font, area.width - left - 1.2 * tick_font,
            area.height - below - 0.5 * tick_font};
  }
  if (!(area.width > 2 * font) || !(area.height > 2 * font)) {
    throw std::invalid_argument(
        "the page (" + std::to_string(w) + " x " + std::to_string(h) +
        " px) leaves no room for the plot; make it larger or the text smaller");
  }
  plan.transform = PlaneToPixel(window, area);
  plan.plot = plan.transform.plot();
  plan.sizes = sizesFor(font, plan.plot);
  plan.charge_arrows.clear();
  plan.resultant.reset();
  placeArrows(plan);
  return plan;
}

}  // namespace fdit::viz
