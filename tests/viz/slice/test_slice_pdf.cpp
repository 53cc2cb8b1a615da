// What PDF figures hold: one page of 72 pt per 96 px, no creation date (the same figure gives
// the same bytes), and, read back with poppler's pdftoppm at 96 dpi, the colours the PNG test
// finds where the frame says a wall, a sample, the start and the resultant are. Set
// FDIT_TEST_OUTPUT_DIR to keep the files.

#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

#include "fdit/viz/slice/slice_figure.h"
#include "fdit/viz/slice/slice_row.h"
#include "support/known_frames.h"
#include "support/known_trace.h"
#include "support/png_pixels.h"
#include "support/read_file.h"
#include "support/run_command.h"

namespace fdit::viz {
namespace {

using test::PngPixels;

// The page's MediaBox [0 0 w h], in points.
std::pair<double, double> mediaBox(const std::string& pdf) {
  std::smatch m;
  if (!std::regex_search(pdf, m, std::regex(R"(/MediaBox \[ *0 +0 +([0-9.]+) +([0-9.]+) *\])"))) {
    return {0, 0};
  }
  return {std::stod(m[1]), std::stod(m[2])};
}

bool havePdftoppm() {
  return runCommand("pdftoppm -v").exit_code == 0;
}

// The first page at 96 dpi, as a PNG beside the PDF.
PngPixels rasterised(const std::string& pdf) {
  const std::string stem = pdf.substr(0, pdf.size() - 4);
  const auto r = runCommand("pdftoppm -png -r 96 -singlefile '" + pdf + "' '" + stem + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return PngPixels(stem + ".png");
}

TEST(SlicePdf, OnePageOfTheFiguresSizeWithoutADateSoTheSameFigureGivesTheSameBytes) {
  const SliceFrame frame = test::knownCorridor();
  FigureOptions options;
  options.page = {800, 640};
  const std::string a = test::outputPath("a.pdf"), b = test::outputPath("b.pdf");
  writeSlicePdf(frame, options, a);
  writeSlicePdf(frame, options, b);
  const std::string pdf = slurp(a);
  ASSERT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_EQ(pdf, slurp(b));
  EXPECT_EQ(pdf.find("/CreationDate"), std::string::npos);
  const auto [w, h] = mediaBox(pdf);
  EXPECT_DOUBLE_EQ(w, 600);  // 800 px at 72 / 96
  EXPECT_DOUBLE_EQ(h, 480);
  EXPECT_NE(pdf.find("/Count 1"), std::string::npos);  // one page
}

TEST(SlicePdf, ShowsWhatThePngShowsWhereTheFrameSays) {
  if (!havePdftoppm()) {
    if (std::getenv("CI")) FAIL() << "CI must have pdftoppm (scripts/deps.sh --tests)";
    GTEST_SKIP() << "no pdftoppm (Debian: poppler-utils) to read the PDF back";
  }
  const SliceFrame frame = test::knownCorridor();
  const FigureOptions options;
  const SliceFigure figure(frame, options);
  const std::string path = test::outputPath("known-corridor.pdf");
  writeSlicePdf(frame, options, path);
  const PngPixels image = rasterised(path);
  ASSERT_EQ(image.width(), 1200);
  ASSERT_EQ(image.height(), 1200);
  auto expectColour = [&](Vec2 at, const Rgba& want, const char* what) {
    const Rgba seen = image.at(at);
    EXPECT_TRUE(test::near(seen, want, 8.0 / 255))
        << what << " at (" << at.x << ", " << at.y << "): " << test::describe(seen) << ", expected "
        << test::describe(want);
  };
  expectColour(figure.toPixel({0.5, 0.2}), palette::kObstacle, "lower wall");
  expectColour(figure.toPixel({0.8, 0.12}), {1, 1, 1}, "free space");
  expectColour(figure.toPixel({0.15, 0.8}), palette::kValidSample, "a valid sample");
  expectColour(figure.toPixel({0.5, 0.9}), palette::kInvalidSample, "an invalid sample");
  expectColour(figure.toPixel(frame.start), palette::kStart, "the start");
  const auto resultant = figure.resultantArrow();
  ASSERT_TRUE(resultant);
  const Vec2 along = resultant->tip - resultant->tail;
  expectColour(resultant->tip - along * (6.0 / along.length()), palette::kResultantForce,
               "the resultant's head");
}

TEST(SlicePdf, ARowIsOnePageAsWideAsItsPanels) {
  const SliceFrame frame = test::knownCorridor();
  FigureOptions options;
  options.page = {400, 420};
  const std::vector<SliceFrame> panels = {frame, frame, frame};
  const std::string path = test::outputPath("row.pdf");
  writeSliceRowPdf(panels, options, path);
  const SliceRow row(panels, options);
  const auto [w, h] = mediaBox(slurp(path));
  EXPECT_NEAR(w, row.page().width * 0.75, 1e-3);  // the file keeps 6 digits
  EXPECT_NEAR(h, row.page().height * 0.75, 1e-3);
}

}  // namespace
}  // namespace fdit::viz
