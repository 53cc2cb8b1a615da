#include "fdit/viz/slice/figure_plan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdit::viz {
namespace {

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
// charges (of the shown step or of every step), moved inside the bounds where it fits.
PlaneBox resolveWindow(const SliceFrame& f, const FigureOptions& o, const FigurePlan& plan) {
  if (o.window) return *o.window;
  const PlaneBox bounds{plan.slice.project(f.lower), plan.slice.project(f.upper)};
  if (o.zoom == Zoom::kBounds || !f.query) return bounds;
  const Vec2 c = plan.slice.project(f.query->centre);
  double reach = 0;
  auto reachOf = [&](const trace::RefinementStep& step) {
    if (drawsAsEllipsoid(step.ellipsoid)) {
      const auto section = ellipsoidOf(f.query->centre, step.ellipsoid).section(plan.slice);
      if (section) reach = std::max(reach, (section->centre - c).length() + section->semi_major);
    }
    for (const trace::Charge& charge : step.charges) {
      reach = std::max(reach, (plan.slice.project(plan.coordinates(charge.id)) - c).length());
    }
  };
  if (o.zoom == Zoom::kSteps) {
    for (const trace::RefinementStep& step : f.query->steps) reachOf(step);
  } else {
    reachOf(*plan.step);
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

std::size_t FigurePlan::sampleAt(trace::SampleId id) const {
  const auto at = sample_index.find(id);
  if (!at) throw std::out_of_range("the frame has no sample " + std::to_string(id));
  return *at;
}

trace::PointView FigurePlan::coordinates(trace::SampleId id) const {
  return frame->samples[sampleAt(id)].x;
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
  // validateFrame has checked that no id appears twice.
  for (std::size_t i = 0; i < frame.samples.size(); ++i) {
    plan.sample_index.insert(frame.samples[i].id, i);
  }

  plan.step = frame.currentStep();
  if (plan.step != nullptr && drawsAsEllipsoid(plan.step->ellipsoid)) {
    plan.search = ellipsoidOf(frame.query->centre, plan.step->ellipsoid);
  }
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
  plan.pad = pad;
  plan.page = {0, 0, w, h};

  // Arrow scale text is part of the legend, so arrows are placed (with a provisional plot)
  // before the legend is laid out, and again once the plot is final.
  plan.transform = PlaneToPixel(window, {pad, pad, w - 2 * pad, h - 2 * pad});
  plan.plot = plan.transform.plot();
  plan.sizes = sizesFor(font, plan.plot);
  placeArrows(plan);

  double bottom = h - pad;
  const bool bars = on.dimension_bars && frame.dimension() > 2 && plan.search.has_value();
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
  plan.legend_items = legendContents(plan);
  if (on.legend) {
    const int rows = flowLegend(plan.legend_items, pad, w - 2 * pad, 0, plan.sizes.legend_text);
    const double height = rows * legendRowHeight(plan.sizes.legend_text);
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
  if (options.off_slab == OffSlab::kFade) plan.faded_dots = sampleDots(plan, false);
  plan.slab_dots = sampleDots(plan, true);
  return plan;
}

}  // namespace fdit::viz
