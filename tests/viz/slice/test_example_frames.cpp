// The hand-built example frames (used by the benchmark and for looking at) are what their
// comments say, and render with one circle per sample.

#include <gtest/gtest.h>

#include <sstream>

#include "fdit/viz/slice/cairo_output.h"
#include "fdit/viz/slice/examples/example_frames.h"
#include "fdit/viz/slice/slice_figure.h"
#include "fdit/viz/slice/svg_canvas.h"
#include "support/svg_scan.h"

namespace fdit::viz {
namespace {

std::vector<std::pair<unsigned, unsigned>> negativesPositives(const SliceFrame& f) {
  std::vector<std::pair<unsigned, unsigned>> out;
  for (const auto& s : f.query->steps) out.emplace_back(s.negatives, s.positives);
  return out;
}

TEST(ExampleFrames, CorridorQueryRefinesInThreeSteps) {
  const SliceFrame f = examples::corridorFrame();
  ASSERT_TRUE(f.query);
  using NP = std::vector<std::pair<unsigned, unsigned>>;
  EXPECT_EQ(negativesPositives(f), (NP{{4, 8}, {3, 9}, {1, 11}}));
  EXPECT_EQ(f.step, 2u);
  EXPECT_EQ(f.query->chosen_step, 2u);
  EXPECT_EQ(f.query->steps[0].ellipsoid.v, (std::vector<double>{1, 1}));  // the ball
}

TEST(ExampleFrames, DividingWallsInR8RefinesInTwoSteps) {
  examples::ExampleParams p;
  p.samples = 2000;
  const SliceFrame f = examples::dividingWallsFrame(8, p);
  using NP = std::vector<std::pair<unsigned, unsigned>>;
  EXPECT_EQ(negativesPositives(f), (NP{{3, 9}, {1, 11}}));
}

TEST(ExampleFrames, TheTreeReachesTheGoalThroughTheCorridor) {
  examples::ExampleParams p;
  p.tree = true;
  p.query = false;
  const SliceFrame f = examples::corridorFrame(p);
  ASSERT_GE(f.path.size(), 3u);
  EXPECT_EQ(f.path.front(), 0u);
  EXPECT_EQ(f.path.back(), 1u);
  EXPECT_GT(f.best_cost, 0.8 * std::sqrt(2.0));  // longer than the straight line, start to goal
  EXPECT_LT(f.best_cost, 2.0);
}

TEST(ExampleFrames, RenderWithOneCirclePerSample) {
  examples::ExampleParams p;
  p.tree = true;
  const SliceFrame f = examples::corridorFrame(p);
  FigureOptions o;
  o.layers.legend = false;
  const SliceFigure figure(f, o);
  std::ostringstream svg;
  writeSvg(svg, figure.page(), [&figure](Canvas& c) { figure.draw(c); });
  const auto doc = test::scanSvg(svg.str());
  std::size_t valid = 0;
  for (const auto& s : f.samples) valid += s.valid ? 1 : 0;
  EXPECT_EQ(test::countFilled(doc, palette::kValidSample, test::isRound), valid);
  EXPECT_EQ(test::countFilled(doc, palette::kInvalidSample, test::isRound),
            f.samples.size() - valid);
}

}  // namespace
}  // namespace fdit::viz
