// What rendered SVGs hold: one circle per drawn sample, one arrow per charge, the resultant,
// and the search ellipse's parameters, read back from Cairo's output.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fdit/viz/slice/cairo_output.h"
#include "fdit/viz/slice/plane_to_pixel.h"
#include "fdit/viz/slice/slice_figure.h"
#include "fdit/viz/slice/slice_row.h"
#include "fdit/viz/slice/svg_canvas.h"
#include "support/known_frames.h"
#include "support/svg_scan.h"

namespace fdit::viz {
namespace {

using test::countFilled;
using test::isRound;
using test::SvgDocument;

bool isArrow(const test::SvgPath& p) {
  return test::isPolygon(p, 7);
}

std::string svgOf(const SliceFrame& frame, const FigureOptions& options) {
  const SliceFigure figure(frame, options);
  std::ostringstream out;
  writeSvg(out, figure.page(), [&figure](Canvas& c) { figure.draw(c); });
  return out.str();
}

// Only the plot: no legend symbols, caption or axes to count around.
FigureOptions plotOnly() {
  FigureOptions o;
  o.layers.legend = false;
  o.layers.caption = false;
  o.layers.axes = false;
  return o;
}

std::size_t validSamples(const SliceFrame& f) {
  std::size_t n = 0;
  for (const auto& s : f.samples) n += s.valid ? 1 : 0;
  return n;
}

TEST(SliceSvg, IsInPixelUnits) {
  FigureOptions options;
  options.page = {800, 600};
  const SvgDocument doc = test::scanSvg(svgOf(test::knownCorridor(), options));
  EXPECT_EQ(doc.width, "800px");
  EXPECT_EQ(doc.height, "600px");
}

TEST(SliceSvg, HasOneCirclePerSampleAndOneArrowPerCharge) {
  const SliceFrame frame = test::knownCorridor();
  const SvgDocument doc = test::scanSvg(svgOf(frame, plotOnly()));
  const std::size_t valid = validSamples(frame), invalid = frame.samples.size() - valid;
  EXPECT_EQ(countFilled(doc, palette::kValidSample, isRound), valid);
  EXPECT_EQ(countFilled(doc, palette::kInvalidSample, isRound), invalid);
  EXPECT_EQ(countFilled(doc, palette::kAttraction, isArrow), test::kValidCharges);
  EXPECT_EQ(countFilled(doc, palette::kRepulsion, isArrow), test::kInvalidCharges);
  EXPECT_EQ(countFilled(doc, palette::kResultantForce, isArrow), 1u);

  // Each switch removes exactly its marks.
  FigureOptions fewer = plotOnly();
  fewer.layers.charges = false;
  fewer.layers.invalid_samples = false;
  const SvgDocument less = test::scanSvg(svgOf(frame, fewer));
  EXPECT_EQ(countFilled(less, palette::kValidSample, isRound), valid);
  EXPECT_EQ(countFilled(less, palette::kInvalidSample, isRound), 0u);
  EXPECT_EQ(countFilled(less, palette::kAttraction, isArrow), 0u);
  EXPECT_EQ(countFilled(less, palette::kResultantForce, isArrow), 1u);
}

// Every layer on: the caption, axes and tree add no sample circles, the legend one of each kind.
TEST(SliceSvg, TheLegendAddsOneSymbolPerKind) {
  const SliceFrame frame = test::knownCorridor();
  const SvgDocument doc = test::scanSvg(svgOf(frame, FigureOptions{}));
  const std::size_t valid = validSamples(frame), invalid = frame.samples.size() - valid;
  EXPECT_EQ(countFilled(doc, palette::kValidSample, isRound), valid + 1);
  EXPECT_EQ(countFilled(doc, palette::kInvalidSample, isRound), invalid + 1);
  EXPECT_EQ(countFilled(doc, palette::kResultantForce, isArrow), 2u);
  EXPECT_EQ(countFilled(doc, palette::kAttraction, isArrow), test::kValidCharges + 1);
  EXPECT_EQ(countFilled(doc, palette::kRepulsion, isArrow), test::kInvalidCharges + 1);
}

TEST(SliceSvg, SamplesOutsideAZoomedWindowAreNotDrawn) {
  const SliceFrame frame = test::knownCorridor();
  FigureOptions options = plotOnly();
  options.window = PlaneBox{{0.0, 0.6}, {0.3, 0.9}};  // holds only sample 20 (0.15, 0.8)
  options.layers.start_goal = false;
  const SvgDocument doc = test::scanSvg(svgOf(frame, options));
  EXPECT_EQ(countFilled(doc, palette::kValidSample, isRound), 1u);
}

const test::SvgPath* strokedWith(const SvgDocument& doc, const Rgba& colour) {
  const test::SvgPath* found = nullptr;
  for (const auto& p : doc.paths) {
    if (p.stroke && !p.fill && test::sameColour(*p.stroke, colour) && isRound(p)) {
      EXPECT_EQ(found, nullptr) << "more than one such outline";
      found = &p;
    }
  }
  return found;
}

TEST(SliceSvg, TheSearchEllipseHasTheStepsSemiAxesOnThePage) {
  const SliceFrame frame = test::knownCorridor();
  const SliceFigure figure(frame, plotOnly());
  const SvgDocument doc = test::scanSvg(svgOf(frame, plotOnly()));
  const test::SvgPath* outline = strokedWith(doc, palette::kSearchEllipse);
  ASSERT_NE(outline, nullptr);
  const auto e = test::fitEllipse(outline->on_curve);
  const double scale = figure.transform().pixelsPerUnit();
  // Axis model: semi-axes radius * v = 0.13 * 1.5 along x and 0.13 / 1.5 along y.
  EXPECT_NEAR(e.semi_major, 0.195 * scale, 0.3);
  EXPECT_NEAR(e.semi_minor, 0.13 / 1.5 * scale, 0.3);
  EXPECT_NEAR(std::sin(e.angle), 0.0, 0.005);
  const Vec2 centre = figure.toPixel(frame.query->centre);
  EXPECT_NEAR(e.centre.x, centre.x, 0.2);
  EXPECT_NEAR(e.centre.y, centre.y, 0.2);
}

TEST(SliceSvg, AnOrientedSpheroidIsDrawnTurnedByItsAxis) {
  for (double angle : {0.4, -1.1}) {
    const SliceFrame frame = test::knownOrientedQuery(angle);
    const SliceFigure figure(frame, plotOnly());
    const SvgDocument doc = test::scanSvg(svgOf(frame, plotOnly()));
    const test::SvgPath* outline = strokedWith(doc, palette::kSearchEllipse);
    ASSERT_NE(outline, nullptr);
    const auto e = test::fitEllipse(outline->on_curve);
    const double scale = figure.transform().pixelsPerUnit();
    EXPECT_NEAR(e.semi_major, 0.15 * scale, 0.3);
    EXPECT_NEAR(e.semi_minor, 0.05 * scale, 0.3);
    // The page's y points down: a counter-clockwise angle in the plane is clockwise there.
    EXPECT_NEAR(e.angle, -angle, 0.005);
  }
}

TEST(SliceSvg, TheInformedSetIsDrawnWhenASolutionIsKnown) {
  SliceFrame frame = test::knownCorridor();
  const SvgDocument without = test::scanSvg(svgOf(frame, plotOnly()));
  EXPECT_EQ(strokedWith(without, palette::kInformedSet), nullptr);
  frame.best_cost = 1.4;
  const SliceFigure figure(frame, plotOnly());
  const SvgDocument with = test::scanSvg(svgOf(frame, plotOnly()));
  // Dashed: Cairo writes one path with a dash array, so it is still one outline.
  const test::SvgPath* outline = strokedWith(with, palette::kInformedSet);
  ASSERT_NE(outline, nullptr);
  const auto e = test::fitEllipse(outline->on_curve);
  EXPECT_NEAR(e.semi_major, 0.7 * figure.transform().pixelsPerUnit(), 0.3);
  EXPECT_NEAR(e.angle, -std::atan2(0.7, 0.8), 0.005);  // along start -> goal
}

// A force of one size draws at one length in every step of a query, whatever that step's
// ellipse: arrow lengths follow the query's first search area (its ball), so the panels of
// Fig. 3 and the frames of a stepper compare side by side.
TEST(SliceSvg, EveryStepOfAQueryDrawsItsForcesToOneLength) {
  SliceFrame frame = test::knownCorridor();
  trace::RefinementStep ball = frame.query->steps[0], wide = frame.query->steps[0];
  ball.step = 0;
  ball.ellipsoid.v = {1, 1};
  wide.step = 1;
  wide.ellipsoid.radius *= 1.6;  // the same charges in an ellipse 1.6 times the size
  frame.query->steps = {ball, wide};
  const auto longestArrow = [&frame](std::size_t step) {
    SliceFrame f = frame;
    f.step = step;
    double longest = 0;
    for (const test::SvgPath& p : test::scanSvg(svgOf(f, plotOnly())).paths) {
      if (!isArrow(p) || !p.fill ||
          !(test::sameColour(*p.fill, palette::kAttraction) ||
            test::sameColour(*p.fill, palette::kRepulsion))) {
        continue;
      }
      for (const Vec2& a : p.points) {
        for (const Vec2& b : p.points) longest = std::max(longest, (a - b).length());
      }
    }
    return longest;
  };
  const double at_ball = longestArrow(0);
  ASSERT_GT(at_ball, 10);
  EXPECT_NEAR(longestArrow(1), at_ball, 0.01);
}

TEST(SliceRow, SharesOneArrowScaleAndOneLegendAcrossItsPanels) {
  const SliceFrame wide_span = [] {
    SliceFrame f = test::knownCorridor();
    for (double& c : f.query->steps[0].charges[0].force) c *= 1e-4;  // 4 more decades
    return f;
  }();
  const std::vector<SliceFrame> frames = {test::knownCorridor(), wide_span};
  FigureOptions options;
  options.page = {600, 640};
  const double narrow = SliceFigure(frames[0], options).arrowDecades();
  const double wide = SliceFigure(frames[1], options).arrowDecades();
  ASSERT_LT(narrow, wide);
  const SliceRow row(frames, options);
  EXPECT_EQ(row.panel(0).arrowDecades(), wide);
  EXPECT_EQ(row.panel(1).arrowDecades(), wide);
  EXPECT_EQ(row.page().width, 1200);
  EXPECT_GT(row.page().height, 640);
  EXPECT_EQ(row.panelOrigin(1).x, 600);

  // The strip below the panels holds each symbol once, the panels none.
  std::ostringstream out;
  writeSvg(out, row.page(), [&row](Canvas& c) { row.draw(c); });
  const SvgDocument doc = test::scanSvg(out.str());
  EXPECT_EQ(std::count(doc.groups.begin(), doc.groups.end(), "legend"), 1);
  EXPECT_GE(row.legend().y, 640);
  std::size_t legend_texts = 0;
  for (const auto& t : doc.texts) legend_texts += t.text == "Resultant Force" ? 1 : 0;
  EXPECT_EQ(legend_texts, 1u);

  // With the legend layer off there is no strip at all.
  options.layers.legend = false;
  const SliceRow bare(frames, options);
  EXPECT_EQ(bare.page().height, 640);
  EXPECT_EQ(bare.legend().height, 0);
  EXPECT_THROW(SliceRow({}, options), std::invalid_argument);
}

}  // namespace
}  // namespace fdit::viz
