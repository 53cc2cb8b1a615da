// What `fdit render` draws from a trace (renderTrace, the function behind the command): the
// pixels where the trace says a wall, a valid and an invalid sample, the start and the
// resultant's tip are; in SVG one circle per drawn sample, one arrow per charge and the step's
// ellipse; one file per step with --all-steps, and every step in one file with --row.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fdit/common/usage_error.h"
#include "fdit/viz/render/render_request.h"
#include "fdit/viz/replay/trace_frames.h"
#include "fdit/viz/slice/slice_figure.h"
#include "fdit/viz/slice/slice_row.h"
#include "support/known_frames.h"
#include "support/known_trace.h"
#include "support/png_pixels.h"
#include "support/read_file.h"
#include "support/svg_scan.h"

namespace fdit::viz {
namespace {

using test::countFilled;
using test::isRound;

const Rgba kWhite{1, 1, 1};

::testing::AssertionResult shows(const test::PngPixels& image, Vec2 where, const Rgba& colour) {
  const Rgba seen = image.at(where);
  if (test::near(seen, colour)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "at (" << where.x << ", " << where.y << "): " << test::describe(seen) << ", expected "
         << test::describe(colour);
}

bool isArrow(const test::SvgPath& p) {
  return test::isPolygon(p, 7);
}

class RenderTrace : public ::testing::Test {
 protected:
  void SetUp() override { test::writeKnownTrace(trace_); }

  RenderRequest queryRequest(const std::string& out) const {
    RenderRequest r;
    r.trace = trace_;
    r.out = out;
    r.moment = Moment::Kind::kQuery;
    r.query = test::kKnownQuery;
    return r;
  }
  // Where the figure of `r` puts things: laid out from the same frame renderTrace draws.
  SliceFigure figureOf(const RenderRequest& r, SliceFrame& keep) {
    TraceFrames frames(trace_);
    keep = requestedFrame(frames, r);
    return SliceFigure(keep, r.figure);
  }

  std::string trace_ = test::outputPath("render-known.fdtrace");
};

TEST_F(RenderTrace, APngShowsWhatTheTraceSaysWhereItSaysIt) {
  const RenderRequest r = queryRequest(test::outputPath("render-query5.png"));
  const RenderResult result = renderTrace(r);
  ASSERT_EQ(result.files, std::vector<std::string>{r.out});
  EXPECT_EQ(result.query, test::kKnownQuery);
  EXPECT_TRUE(result.warnings.empty());
  SliceFrame frame;
  const SliceFigure figure = figureOf(r, frame);
  const test::PngPixels image(r.out);
  ASSERT_EQ(image.width(), 1200);
  EXPECT_TRUE(shows(image, figure.toPixel({0.5, 0.2}), palette::kObstacle));       // lower wall
  EXPECT_TRUE(shows(image, figure.toPixel({0.8, 0.12}), kWhite));                  // free space
  EXPECT_TRUE(shows(image, figure.toPixel({0.15, 0.8}), palette::kValidSample));   // sample 20
  EXPECT_TRUE(shows(image, figure.toPixel({0.5, 0.9}), palette::kInvalidSample));  // sample 21
  EXPECT_TRUE(shows(image, figure.toPixel(frame.start), palette::kStart));
  const auto resultant = figure.resultantArrow();
  ASSERT_TRUE(resultant);
  const Vec2 along = resultant->tip - resultant->tail;
  EXPECT_TRUE(
      shows(image, resultant->tip - along * (6.0 / along.length()), palette::kResultantForce));
}

TEST_F(RenderTrace, AnSvgHasOneCirclePerSampleOneArrowPerChargeAndTheStepsEllipse) {
  RenderRequest r = queryRequest(test::outputPath("render-query5.svg"));
  r.figure.layers = {};
  r.figure.layers.legend = r.figure.layers.caption = r.figure.layers.axes = false;
  renderTrace(r);
  SliceFrame frame;
  const SliceFigure figure = figureOf(r, frame);
  const test::SvgDocument doc = test::scanSvg(slurp(r.out));
  std::size_t valid = 0;
  for (const auto& s : frame.samples) valid += s.valid ? 1 : 0;
  EXPECT_EQ(countFilled(doc, palette::kValidSample, isRound), valid);
  EXPECT_EQ(countFilled(doc, palette::kInvalidSample, isRound), frame.samples.size() - valid);
  EXPECT_EQ(countFilled(doc, palette::kAttraction, isArrow), test::kValidCharges);
  EXPECT_EQ(countFilled(doc, palette::kRepulsion, isArrow), test::kInvalidCharges);
  EXPECT_EQ(countFilled(doc, palette::kResultantForce, isArrow), 1u);
  const test::SvgPath* outline = nullptr;
  for (const auto& p : doc.paths) {
    if (p.stroke && !p.fill && test::sameColour(*p.stroke, palette::kSearchEllipse)) outline = &p;
  }
  ASSERT_NE(outline, nullptr);
  const auto e = test::fitEllipse(outline->on_curve);
  const double scale = figure.transform().pixelsPerUnit();
  EXPECT_NEAR(e.semi_major, 0.13 * 1.5 * scale, 0.3);  // radius * v, from the trace
  EXPECT_NEAR(e.semi_minor, 0.13 / 1.5 * scale, 0.3);
}

TEST_F(RenderTrace, AnSvgNamesItsLayersAndKeepsItsCaptionAsText) {
  const RenderRequest r = queryRequest(test::outputPath("render-caption.svg"));
  renderTrace(r);
  const test::SvgDocument doc = test::scanSvg(slurp(r.out));
  for (const char* layer : {"obstacles", "samples", "charges", "charge_forces", "resultant",
                            "start_goal", "axes", "legend", "caption"}) {
    EXPECT_NE(std::find(doc.groups.begin(), doc.groups.end(), layer), doc.groups.end()) << layer;
  }
  auto hasText = [&doc](const std::string& text) {
    return std::any_of(doc.texts.begin(), doc.texts.end(), [&](const test::SvgText& t) {
      return t.text.find(text) != std::string::npos;
    });
  };
  // The counts as the trace has them, the spaces between them kept.
  EXPECT_TRUE(hasText("k = 7    negatives = 2    positives = 5"));
  EXPECT_TRUE(hasText("query 5 at vertex 2"));
  EXPECT_TRUE(hasText("Invalid Samples (Negative)"));
}

TEST_F(RenderTrace, AllStepsWritesOneFilePerStepAndPickFindsTheQuery) {
  RenderRequest r;
  r.trace = trace_;
  r.out = test::outputPath("render-steps.png");
  r.moment = Moment::Kind::kQuery;
  r.pick = PickRule::kMostSteps;
  r.all_steps = true;
  const RenderResult result = renderTrace(r);
  EXPECT_EQ(result.query, test::kLaterQuery);
  ASSERT_EQ(result.files.size(), 2u);
  for (std::size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(result.files[s], stepFileName(r.out, s));
    EXPECT_TRUE(std::filesystem::is_regular_file(result.files[s]));
  }
}

TEST_F(RenderTrace, ARowDrawsTheStepsSideBySideOverOneLegend) {
  RenderRequest r;
  r.trace = trace_;
  r.moment = Moment::Kind::kQuery;
  r.query = test::kLaterQuery;  // two steps
  r.row = true;
  r.figure.page = {500, 520};
  r.out = test::outputPath("render-row.svg");
  ASSERT_EQ(renderTrace(r).files, std::vector<std::string>{r.out});
  const test::SvgDocument doc = test::scanSvg(slurp(r.out));
  EXPECT_EQ(doc.width, "1000px");
  auto groups = [&doc](const std::string& name) {
    return std::count(doc.groups.begin(), doc.groups.end(), name);
  };
  EXPECT_EQ(groups("panel"), 2);
  EXPECT_EQ(groups("legend"), 1);
  // A resultant in each panel, and the legend's symbol.
  EXPECT_EQ(countFilled(doc, palette::kResultantForce, isArrow), 3u);
  for (const char* label : {"(a)", "(b)"}) {
    EXPECT_TRUE(std::any_of(doc.texts.begin(), doc.texts.end(), [&](const test::SvgText& t) {
      return t.text == label;
    })) << label;
  }

  // Panel (b)'s marks are where its own figure puts them, shifted by its place in the row.
  r.out = test::outputPath("render-row.png");
  renderTrace(r);
  TraceFrames frames(trace_);
  const std::vector<SliceFrame> steps = rowFrames(requestedFrame(frames, r), r);
  ASSERT_EQ(steps.size(), 2u);
  const SliceRow row(steps, r.figure);
  EXPECT_EQ(row.panel(0).arrowDecades(), row.panel(1).arrowDecades());  // one arrow scale
  const test::PngPixels image(r.out);
  ASSERT_EQ(image.width(), 1000);
  ASSERT_GT(image.height(), 520);
  const Vec2 origin = row.panelOrigin(1);
  EXPECT_TRUE(shows(image, row.panel(1).toPixel({0.5, 0.2}) + origin, palette::kObstacle));
  EXPECT_TRUE(shows(image, row.panel(1).toPixel({0.15, 0.8}) + origin, palette::kValidSample));
  const auto resultant = row.panel(1).resultantArrow();
  ASSERT_TRUE(resultant);
  const Vec2 along = resultant->tip - resultant->tail;
  EXPECT_TRUE(shows(image, resultant->tip - along * (6.0 / along.length()) + origin,
                    palette::kResultantForce));
}

// The frames of a stepper page: each figure's label, whether it starts hidden, and its SVG.
struct PageFrame {
  std::string label;
  bool hidden = false;
  std::string svg;
};

std::string fromBase64(const std::string& text) {
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    if (c == '=') break;
    bits = bits << 6 | static_cast<std::uint32_t>(digits.find(c));
    if ((count += 6) >= 8) out += static_cast<char>((bits >> (count -= 8)) & 0xFF);
  }
  return out;
}

std::vector<PageFrame> pageFrames(const std::string& html) {
  std::vector<PageFrame> frames;
  const std::string open = "<figure data-label=\"", data = "base64,";
  for (auto at = html.find(open); at != std::string::npos; at = html.find(open, at + 1)) {
    PageFrame f;
    const auto label_end = html.find('"', at + open.size());
    f.label = html.substr(at + open.size(), label_end - at - open.size());
    f.hidden = html.compare(label_end + 1, 7, " hidden") == 0;
    const auto from = html.find(data, label_end) + data.size();
    f.svg = fromBase64(html.substr(from, html.find('"', from) - from));
    frames.push_back(f);
  }
  return frames;
}

TEST_F(RenderTrace, AnHtmlPageStepsThroughTheQuerysStepsOrTheRunsBatches) {
  RenderRequest r = queryRequest(test::outputPath("steps.html"));
  r.query = test::kLaterQuery;  // two steps
  r.all_steps = true;
  r.figure.page = {400, 420};
  ASSERT_EQ(renderTrace(r).files, std::vector<std::string>{r.out});
  const std::vector<PageFrame> steps = pageFrames(slurp(r.out));
  ASSERT_EQ(steps.size(), 2u);
  // Each label says the step and what it found: k, negatives, positives and Φ.
  TraceFrames known(trace_);
  const trace::QueryEvent q = known.query(test::kLaterQuery);
  for (std::size_t s = 0; s < 2; ++s) {
    char phi[16];
    std::snprintf(phi, sizeof phi, "%.2f", q.steps[s].phi);
    EXPECT_EQ(steps[s].label, "query 6 \u00B7 step " + std::to_string(s) + " of 0\u20131" +
                                  (s == q.chosen_step ? " (chosen)" : "") +
                                  " \u00B7 k = " + std::to_string(q.k) + " \u00B7 negatives " +
                                  std::to_string(q.steps[s].negatives) + " \u00B7 positives " +
                                  std::to_string(q.steps[s].positives) + " \u00B7 \u03A6 = " + phi);
  }
  // The title names the run and the query.
  const std::string page = slurp(r.out);
  EXPECT_NE(page.find("<title>corridor-2d \u00B7 fdit \u00B7 seed 1 \u00B7 query 6: its refinement "
                      "steps</title>"),
            std::string::npos)
      << page.substr(0, 400);
  EXPECT_FALSE(steps[0].hidden);  // without the script the page shows the first
  EXPECT_TRUE(steps[1].hidden);
  for (const PageFrame& f : steps) {
    const test::SvgDocument doc = test::scanSvg(f.svg);
    EXPECT_EQ(doc.width, "400px");
    EXPECT_EQ(countFilled(doc, palette::kResultantForce, isArrow), 2u);  // plot and legend
  }

  RenderRequest b;
  b.trace = trace_;
  b.moment = Moment::Kind::kBatch;
  b.all_batches = true;
  b.out = test::outputPath("batches.html");
  renderTrace(b);
  const std::vector<PageFrame> batches = pageFrames(slurp(b.out));
  TraceFrames frames(trace_);
  ASSERT_EQ(batches.size(), frames.index().batchNumbers().size());
  EXPECT_EQ(
      batches.back().label.rfind(
          "after batch " + std::to_string(frames.index().batchNumbers().back()) + " \u00B7 ", 0),
      0u)
      << batches.back().label;
  EXPECT_NE(batches.back().label.find(" tree edges"), std::string::npos);

  // The same batches as separate images.
  b.out = test::outputPath("batch.png");
  const RenderResult files = renderTrace(b);
  ASSERT_EQ(files.files.size(), batches.size());
  EXPECT_EQ(files.files.back(), batchFileName(b.out, frames.index().batchNumbers().back()));
  for (const std::string& f : files.files) EXPECT_TRUE(std::filesystem::is_regular_file(f)) << f;
}

TEST_F(RenderTrace, TheMeasuresLayerBracketsTheCorridorsGap) {
  RenderRequest r;
  r.trace = trace_;
  r.moment = Moment::Kind::kBatch;
  r.batch = 0;
  r.figure.layers.legend = r.figure.layers.caption = r.figure.layers.axes = false;
  auto inkLines = [&](bool measures) {
    r.figure.layers.measures = measures;
    r.out = test::outputPath(measures ? "render-measures.svg" : "render-plain.svg");
    renderTrace(r);
    std::size_t n = 0;
    for (const auto& p : test::scanSvg(slurp(r.out)).paths) {
      n += p.stroke && !p.fill && test::sameColour(*p.stroke, palette::kInk) && p.commands == "ML";
    }
    return n;
  };
  // One gap (the corridor) between the two walls of one column: a bracket of three lines.
  EXPECT_EQ(inkLines(true) - inkLines(false), 3u);
}

TEST_F(RenderTrace, RequestsTheTraceCannotMeetAreUsageErrors) {
  auto message = [](const RenderRequest& r) {
    try {
      renderTrace(r);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("(drawn)");
  };
  RenderRequest r = queryRequest(test::outputPath("render-bad.png"));
  r.figure.axes = std::make_pair(std::size_t{0}, std::size_t{2});
  EXPECT_NE(message(r).find("--dims 0,2 does not fit the run: it is 2-D, so the axes are 0..1"),
            std::string::npos)
      << message(r);
  r.figure.axes.reset();
  r.step = 1;
  EXPECT_NE(message(r).find("1 refinement steps (0..0), so no step 1"), std::string::npos)
      << message(r);
  r.step.reset();
  r.row = true;
  r.steps = {0, 3};
  EXPECT_NE(message(r).find("1 refinement steps (0..0), so --steps cannot draw step 3"),
            std::string::npos)
      << message(r);
  r.step = 0;
  EXPECT_NE(message(r).find("choose them with --steps, not --step"), std::string::npos)
      << message(r);
  r.step.reset();
  r.row = false;
  EXPECT_NE(message(r).find("--steps chooses the steps that --row or --all-steps draws"),
            std::string::npos)
      << message(r);
  r.steps.clear();
  r.row = true;
  r.out = test::outputPath("render-bad.html");
  EXPECT_NE(message(r).find("--row draws one image"), std::string::npos) << message(r);
  r.row = false;
  r.moment = Moment::Kind::kBatch;
  r.all_batches = true;
  r.step = 0;
  EXPECT_NE(message(r).find("--all-batches draws the state after every batch"), std::string::npos)
      << message(r);
  r = queryRequest(test::outputPath("render-bad.jpg"));
  EXPECT_NE(message(r).find("must end in .png, .svg or .html"), std::string::npos);
}

}  // namespace
}  // namespace fdit::viz
