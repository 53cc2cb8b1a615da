#pragma once

// Internal to the slice figure: the painters, each of one part of a planned figure.

#include "fdit/viz/slice/canvas.h"
#include "fdit/viz/slice/figure_plan.h"

namespace fdit::viz {

// The plot: free space, obstacles, samples, tree, path, ellipses, arrows, markers (clipped).
void drawPlot(Canvas& canvas, const FigurePlan& plan);
// Frame, ticks, tick labels and axis names around the plot.
void drawAxes(Canvas& canvas, const FigurePlan& plan);
// The legend's `items` (the plan's own, or placed elsewhere), with the plan's marks and sizes.
void drawLegend(Canvas& canvas, const FigurePlan& plan, const std::vector<LegendItem>& items);
void drawCaption(Canvas& canvas, const FigurePlan& plan);
// For n > 2: the ellipsoid's extent and the resultant's components, one bar per axis.
void drawDimensionBars(Canvas& canvas, const FigurePlan& plan);
// Start and goal coordinates, wall thicknesses and gap widths, over the plot.
void drawMeasures(Canvas& canvas, const FigurePlan& plan);

// Marks shared by the plot and the legend, so a legend symbol is the mark it explains.
void drawSampleDot(Canvas& canvas, Vec2 at, bool valid, bool faded, const FigureSizes& sizes);
// The fill of a sample's dot (drawSampleDot's), faded for one off the slab.
Rgba sampleDotColour(bool valid, bool faded);
void drawChargeDot(Canvas& canvas, Vec2 at, bool valid, const FigureSizes& sizes);
void drawStartMarker(Canvas& canvas, Vec2 at, const FigureSizes& sizes);
void drawGoalMarker(Canvas& canvas, Vec2 at, const FigureSizes& sizes);
ArrowStyle chargeArrowStyle(bool attracts, const FigureSizes& sizes);

// How much an off-slab mark is faded towards white.
constexpr double kFade = 0.75;

}  // namespace fdit::viz
