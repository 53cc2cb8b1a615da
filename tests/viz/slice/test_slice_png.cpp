// What rendered PNGs show: colours where the frame says a wall, a sample, the start, the path
// and the resultant arrow's tip are, read back from the written file. Positions come from the
// figure's transform. Set FDIT_TEST_OUTPUT_DIR to keep the images.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <utility>
#include <vector>

#include "fdit/viz/slice/cairo_output.h"
#include "fdit/viz/slice/plane_to_pixel.h"
#include "fdit/viz/slice/slice_figure.h"
#include "support/known_frames.h"
#include "support/png_pixels.h"
#include "support/read_file.h"

namespace fdit::viz {
namespace {

using test::describe;
using test::PngPixels;

std::string outputPath(const std::string& name) {
  const char* dir = std::getenv("FDIT_TEST_OUTPUT_DIR");
  const std::filesystem::path base = dir != nullptr ? dir : ::testing::TempDir();
  return (base / ("fdit-viz-" + name)).string();
}

const Rgba kWhite{1, 1, 1};

::testing::AssertionResult shows(const PngPixels& image, Vec2 where, const Rgba& colour) {
  const Rgba seen = image.at(where);
  if (test::near(seen, colour)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "at (" << where.x << ", " << where.y << "): " << describe(seen) << ", expected "
         << describe(colour);
}

class KnownCorridorPng : public ::testing::Test {
 protected:
  const SliceFrame frame = test::knownCorridor();

  // Renders with `options` at `dpi`, returns the pixels and the figure's transform.
  PngPixels render(const FigureOptions& options, const std::string& name, double dpi = 96) {
    const std::string path = outputPath(name);
    writeSlicePng(frame, options, path, dpi);
    return PngPixels(path);
  }
};

// writePngFile turns Cairo's surface into the PNG's scanlines in place (cairo_output.cpp): its
// bytes are those of the RGB copy rasterise makes, written by writePng, at any width (odd
// ones leave rows that do not end on a pixel word) and DPI.
TEST_F(KnownCorridorPng, AFileWrittenInPlaceIsTheRasterisedImagesPng) {
  const FigureOptions options;
  const SliceFigure figure(frame, options);
  for (const auto& [page, dpi] : std::vector<std::pair<PageSize, double>>{
           {figure.page(), 96}, {{301, 257}, 96}, {{199, 77}, 150}, {{16, 16}, 10}}) {
    const auto draw = [&figure](Canvas& c) { figure.draw(c); };
    const std::string path = outputPath("in-place.png");
    writePngFile(path, page, dpi, draw);
    std::ostringstream expected;
    writePng(expected, rasterise(page, dpi, draw));
    EXPECT_EQ(fdit::slurp(path), expected.str())
        << page.width << "x" << page.height << " at " << dpi;
  }
}

TEST_F(KnownCorridorPng, ShowsWallsSamplesStartGoalPathAndResultantWhereTheFrameSays) {
  const FigureOptions options;
  const SliceFigure figure(frame, options);
  const PngPixels image = render(options, "known-corridor.png");
  ASSERT_EQ(image.width(), 1200);
  ASSERT_EQ(image.height(), 1200);

  EXPECT_TRUE(shows(image, figure.toPixel({0.5, 0.2}), palette::kObstacle));   // lower wall
  EXPECT_TRUE(shows(image, figure.toPixel({0.5, 0.75}), palette::kObstacle));  // upper wall
  EXPECT_TRUE(shows(image, figure.toPixel({0.8, 0.12}), kWhite));              // free space
  EXPECT_TRUE(shows(image, figure.toPixel({0.15, 0.8}), palette::kValidSample));
  EXPECT_TRUE(shows(image, figure.toPixel({0.8, 0.3}), palette::kValidSample));
  EXPECT_TRUE(shows(image, figure.toPixel({0.5, 0.9}), palette::kInvalidSample));    // on the wall
  EXPECT_TRUE(shows(image, figure.toPixel({0.36, 0.43}), palette::kInvalidSample));  // a charge
  EXPECT_TRUE(shows(image, figure.toPixel(frame.start), palette::kStart));
  EXPECT_TRUE(shows(image, figure.toPixel(frame.goal), palette::kGoal));
  EXPECT_TRUE(shows(image, figure.toPixel({0.7, 0.675}), palette::kPath));  // mid-segment 23 -> 1

  const auto resultant = figure.resultantArrow();
  ASSERT_TRUE(resultant);
  // Just behind the tip, on the arrow's axis, inside its head.
  const Vec2 along = resultant->tip - resultant->tail;
  const Vec2 inside_head = resultant->tip - along * (6.0 / along.length());
  EXPECT_TRUE(shows(image, inside_head, palette::kResultantForce));
  // The resultant points where the frame's own numbers say.
  const auto& r = frame.currentStep()->resultant;
  EXPECT_NEAR(std::atan2(-along.y, along.x), std::atan2(r[1], r[0]), 1e-9);
}

TEST_F(KnownCorridorPng, AHigherDpiScalesPixelsNotLayoutAndIsRecorded) {
  const FigureOptions options;
  const SliceFigure figure(frame, options);
  const std::string path = outputPath("known-corridor-192dpi.png");
  writeSlicePng(frame, options, path, 192);
  const PngPixels image(path);
  EXPECT_EQ(image.width(), 2400);
  EXPECT_EQ(image.height(), 2400);
  EXPECT_EQ(test::pngPixelsPerMetre(path), 7559u);  // 192 / 0.0254
  // The default 96 dpi, written here rather than read from another test's file: ctest runs
  // each test in a process of its own, in any order.
  const std::string at96 = outputPath("known-corridor-96dpi.png");
  writeSlicePng(frame, options, at96);
  EXPECT_EQ(test::pngPixelsPerMetre(at96), 3780u);
  auto doubled = [&figure](std::vector<double> q) { return figure.toPixel(q) * 2.0; };
  EXPECT_TRUE(shows(image, doubled({0.5, 0.2}), palette::kObstacle));
  EXPECT_TRUE(shows(image, doubled({0.15, 0.8}), palette::kValidSample));
  EXPECT_TRUE(shows(image, doubled({0.5, 0.9}), palette::kInvalidSample));
  EXPECT_TRUE(shows(image, doubled(frame.start), palette::kStart));
}

TEST_F(KnownCorridorPng, LayersSwitchOffOneByOne) {
  FigureOptions options;
  options.layers.obstacles = false;
  options.layers.valid_samples = false;
  options.layers.start_goal = false;
  options.layers.path = false;
  options.layers.resultant = false;
  options.layers.tree = false;  // its edges run along the path and end at the samples
  const SliceFigure figure(frame, options);
  const PngPixels image = render(options, "known-corridor-layers.png");
  EXPECT_TRUE(shows(image, figure.toPixel({0.5, 0.2}), kWhite));   // no wall
  EXPECT_TRUE(shows(image, figure.toPixel({0.15, 0.8}), kWhite));  // no valid sample
  EXPECT_TRUE(shows(image, figure.toPixel({0.5, 0.9}), palette::kInvalidSample));  // still there
  EXPECT_TRUE(shows(image, figure.toPixel({0.7, 0.675}), kWhite));                 // no path
  EXPECT_FALSE(test::near(image.at(figure.toPixel(frame.goal)), palette::kGoal));
  const Vec2 tip = figure.resultantArrow()->tip;
  EXPECT_FALSE(test::near(image.at(tip), palette::kResultantForce));

  // The tree alone: its thin black edge 23 -> 1 where the path was.
  options.layers.tree = true;  // (its legend entry changes the layout: a new figure)
  const PngPixels tree = render(options, "known-corridor-tree-only.png");
  const Rgba edge = tree.at(SliceFigure(frame, options).toPixel({0.7, 0.675}));
  EXPECT_LT(std::max({edge.r, edge.g, edge.b}), 0.5) << describe(edge);
}

TEST(SlabPng, FadesOrHidesSamplesOffTheSlab) {
  const SliceFrame frame = test::knownSlab();
  FigureOptions options = test::knownSlabOptions();
  const SliceFigure figure(frame, options);
  const std::string faded = outputPath("slab-faded.png");
  writeSlicePng(frame, options, faded);
  const PngPixels f(faded);
  EXPECT_TRUE(shows(f, figure.toPixel({0.3, 0.3, 0.52}), palette::kValidSample));
  EXPECT_TRUE(shows(f, figure.toPixel({0.7, 0.7, 0.9}), mix(palette::kValidSample, kWhite, 0.75)));
  EXPECT_TRUE(
      shows(f, figure.toPixel({0.7, 0.3, 0.1}), mix(palette::kInvalidSample, kWhite, 0.75)));

  options.off_slab = OffSlab::kHide;
  const std::string hidden = outputPath("slab-hidden.png");
  writeSlicePng(frame, options, hidden);
  const PngPixels h(hidden);
  EXPECT_TRUE(shows(h, figure.toPixel({0.3, 0.3, 0.52}), palette::kValidSample));
  EXPECT_TRUE(shows(h, figure.toPixel({0.7, 0.7, 0.9}), kWhite));
  EXPECT_TRUE(shows(h, figure.toPixel({0.7, 0.3, 0.1}), kWhite));
}

TEST(SlicePng, ZoomToTheQueryKeepsItsEllipseAndChargesInTheWindow) {
  const SliceFrame frame = test::knownCorridor();
  FigureOptions options;
  options.zoom = Zoom::kQuery;
  const SliceFigure figure(frame, options);
  const PlaneBox& w = figure.transform().window();
  for (const auto& c : frame.currentStep()->charges) {
    for (const auto& s : frame.samples) {
      if (s.id != c.id) continue;
      EXPECT_GE(s.x[0], w.lower.x);
      EXPECT_LE(s.x[0], w.upper.x);
      EXPECT_GE(s.x[1], w.lower.y);
      EXPECT_LE(s.x[1], w.upper.y);
    }
  }
  EXPECT_LT(w.upper.x - w.lower.x, 0.6);  // it is a zoom
  const std::string path = outputPath("known-corridor-zoom.png");
  writeSlicePng(frame, options, path);
  const PngPixels image(path);
  EXPECT_TRUE(shows(image, figure.toPixel({0.36, 0.43}), palette::kInvalidSample));
  EXPECT_TRUE(shows(image, figure.toPixel({0.5, 0.5}), palette::kValidSample));
}

}  // namespace
}  // namespace fdit::viz
