#pragma once

// Internal to the slice figure: everything about a figure decided before anything is drawn
// (the slice, the window, the layout, where each arrow goes), so the drawing code only paints
// and the tests can ask where things are.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fdit/trace/sample_slots.h"
#include "fdit/viz/slice/canvas.h"
#include "fdit/viz/slice/figure_options.h"
#include "fdit/viz/slice/legend_flow.h"
#include "fdit/viz/slice/plane_to_pixel.h"
#include "fdit/viz/slice/slice_frame.h"
#include "fdit/viz/slice/slice_geometry.h"
#include "fdit/viz/slice/text_width.h"

namespace fdit::viz {

// Line widths, mark and text sizes, px, all derived from the page and the plot.
struct FigureSizes {
  double font = 12;  // the base text size; every text is a fixed fraction of it:
  double tick_text = 7, axis_title_text = 9, legend_text = 8, caption_text = 9;
  double bar_title_text = 7, bar_label_text = 6;
  double sample_radius = 3;
  double charge_radius = 4.5;
  double tree_width = 1;
  double path_width = 3;
  double ellipse_width = 2.5;
  double informed_width = 2;
  double marker = 10;  // start and goal, half-size
  ArrowStyle charge_arrow;
  ArrowStyle resultant_arrow;
};

struct ArrowPlacement {
  Vec2 tail, tip;
  bool attracts = true;  // charge sign +1 (for the resultant: unused)
};

struct LegendItem {
  enum class Symbol {
    kValid,
    kInvalid,
    kResultant,
    kCharges,
    kSearchEllipse,
    kInformedSet,
    kTree,
    kPath,
    kStart,
    kGoal
  };
  Symbol symbol;
  std::string label;
  Vec2 symbol_centre;  // px
  Vec2 label_anchor;   // left end of the label's middle line
};

struct FigurePlan {
  const SliceFrame* frame = nullptr;  // the frame must outlive the plan
  FigureOptions options;
  Slice slice;
  PlaneToPixel transform;
  FigureSizes sizes;

  Rect page, plot, legend, caption, bars;  // a switched-off block has zero height
  double pad = 0;                          // the page's margin, px

  trace::SampleSlots sample_index;  // id -> frame->samples (a flat table: no node per sample)
  std::vector<char> on_slab;        // per frame->samples
  // Where sample `id` is in frame->samples; std::out_of_range for an id the frame lacks.
  std::size_t sampleAt(trace::SampleId id) const;

  const trace::RefinementStep* step = nullptr;  // the query's shown step, if any
  std::optional<Ellipsoid> search;              // that step's ellipsoid
  std::optional<PlaneEllipse> search_section;
  std::optional<PlaneEllipse> informed_section;
  std::vector<std::optional<ArrowPlacement>> charge_arrows;  // per step->charges
  std::optional<ArrowPlacement> resultant;
  std::string arrow_scale;   // ArrowScale::describe()
  double arrow_decades = 0;  // the log scale's range in use (given, or what the charges span)

  // What the legend lists, placed in the figure's legend block (unplaced with the legend off:
  // a row of figures draws one legend for all from these).
  std::vector<LegendItem> legend_items;
  std::vector<std::string> caption_lines;
  // The sample dots off the slab (empty unless faded ones are drawn) and on it, in drawing
  // order. Planned once: a live view draws the same figure every frame, and a run's end has
  // tens of thousands of samples to place.
  std::vector<Dot> faded_dots, slab_dots;

  trace::PointView coordinates(trace::SampleId id) const;
  Vec2 toPixel(trace::PointView q) const { return transform(slice.project(q)); }
  Vec2 toPixel(const std::vector<double>& q) const { return toPixel(trace::PointView(q)); }
  // The frame's name for an axis, or "x" and the index as subscript digits.
  std::string axisName(std::size_t axis) const;
  bool hasBars() const { return bars.height > 0; }
};

// Validates the frame and options (std::invalid_argument) and decides the figure.
FigurePlan planFigure(const SliceFrame& frame, const FigureOptions& options);

// Parts of planFigure. figure_text.cpp: the caption's lines, the legend's entries for what the
// plot shows, and their places in rows of `width` from (left, top) (returns the row count).
std::vector<std::string> captionLines(const FigurePlan& plan);
std::vector<LegendItem> legendContents(const FigurePlan& plan);
int flowLegend(std::vector<LegendItem>& items, double left, double width, double top, double font);
// plot_layers.cpp: the dots of the samples off the slab (`on_slab` false) or on it, without
// the shown step's charges, each where it lands if it shows in the plot.
std::vector<Dot> sampleDots(const FigurePlan& plan, bool on_slab);
// arrow_placement.cpp: the step's charge and resultant arrows (and the scale's description).
void placeArrows(FigurePlan& plan);

}  // namespace fdit::viz
