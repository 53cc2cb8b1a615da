// What a benchmark plot (the paper's Fig. 6) shows: each planner's success and median-cost
// curves as one line each in its colour, its band, its initial-solution cross, where the
// statistics put them.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "fdit/viz/plots/bench_figure.h"
#include "fdit/viz/slice/svg_canvas.h"
#include "support/known_trace.h"
#include "support/png_pixels.h"
#include "support/svg_scan.h"
#include "support/svg_text_box.h"

namespace fdit::viz {
namespace {

// Planner "fast": 20 runs, the first solution (cost 3) between 10 and 20 ms, improving to 2 at
// 0.1 s. Planner "slow": only runs 0-9 solve, at 50 ms with cost 2.5.
std::vector<BenchSeries> knownSeries() {
  BenchSeries fast{"fast", {}, {}}, slow{"slow", {}, {}};
  for (int i = 0; i < 20; ++i) {
    fast.runs.push_back({{0.01 * (1 + i / 20.0), 3.0}, {0.1, 2.0}});
    slow.runs.push_back(i < 10 ? bench::SolutionHistory{{0.05, 2.5}} : bench::SolutionHistory{});
  }
  return {fast, slow};
}

std::size_t polylinesOf(const test::SvgDocument& doc, const Rgba& colour) {
  std::size_t n = 0;
  for (const auto& p : doc.paths) {
    n += p.element == "polyline" && p.stroke && !p.fill && test::sameColour(*p.stroke, colour);
  }
  return n;
}

TEST(BenchFigure, DrawsASuccessAndAMedianLinePerPlannerAndOneLegend) {
  const BenchFigure figure(knownSeries(), 1.0, {});
  std::ostringstream out;
  writeSvg(out, figure.page(), [&figure](Canvas& c) { figure.draw(c); });
  const test::SvgDocument doc = test::scanSvg(out.str());
  // "fast": success and median. "slow": success only; its median is never finite (10 of 20).
  EXPECT_EQ(polylinesOf(doc, BenchFigure::colourOf(0)), 2u);
  EXPECT_EQ(polylinesOf(doc, BenchFigure::colourOf(1)), 1u);
  for (const char* group : {"success", "cost", "legend"}) {
    EXPECT_EQ(std::count(doc.groups.begin(), doc.groups.end(), group), 1) << group;
  }
  auto hasText = [&doc](const std::string& text) {
    return std::any_of(doc.texts.begin(), doc.texts.end(),
                       [&](const test::SvgText& t) { return t.text == text; });
  };
  EXPECT_TRUE(hasText("fast (20/20 solved)"));
  EXPECT_TRUE(hasText("slow (10/20 solved)"));
  EXPECT_TRUE(hasText("10 ms"));  // a decade of the log time axis
  EXPECT_EQ(figure.timeAxisStart(), 0.001);
}

TEST(BenchFigure, APngHasTheCurvesWhereTheStatisticsPutThem) {
  const BenchFigure figure(knownSeries(), 1.0, {});
  const std::string path = test::outputPath("bench.png");
  writeBenchFigure(figure, path);
  const test::PngPixels image(path);
  const Rgba fast = BenchFigure::colourOf(0), slow = BenchFigure::colourOf(1);
  // Every "fast" run has solved by 0.5 s; half the "slow" ones have.
  EXPECT_TRUE(test::near(image.at(figure.successPixel(0.5, 1.0)), fast, 0.05))
      << test::describe(image.at(figure.successPixel(0.5, 1.0)));
  EXPECT_TRUE(test::near(image.at(figure.successPixel(0.5, 0.5)), slow, 0.05))
      << test::describe(image.at(figure.successPixel(0.5, 0.5)));
  // The median cost of "fast" is 3 until 0.1 s and 2 after.
  EXPECT_TRUE(test::near(image.at(figure.costPixel(0.05, 3.0)), fast, 0.05));
  EXPECT_TRUE(test::near(image.at(figure.costPixel(0.5, 2.0)), fast, 0.05));
  // Nothing of "fast" at cost 2 before it gets there; the free plot is white.
  EXPECT_TRUE(test::near(image.at(figure.costPixel(0.03, 2.3)), {1, 1, 1}, 0.02))
      << test::describe(image.at(figure.costPixel(0.03, 2.3)));
}

// Filled polygons of series s's colour: its cost band.
std::size_t bandsOf(const test::SvgDocument& doc, std::size_t s) {
  std::size_t n = 0;
  for (const auto& p : doc.paths) {
    n += p.element == "polygon" && p.fill && !p.stroke &&
         test::sameColour(*p.fill, BenchFigure::colourOf(s));
  }
  return n;
}

bool hasTextWith(const test::SvgDocument& doc, const std::string& part) {
  return std::any_of(doc.texts.begin(), doc.texts.end(), [&](const test::SvgText& t) {
    return t.text.find(part) != std::string::npos;
  });
}

TEST(BenchFigure, TooFewRunsForTheIntervalDrawTheMediansAndSaySo) {
  // 99 % needs 8 runs. "many" has 20, "few" 5: few gets no band, and the subtitle names it.
  BenchSeries many{"many", {}, {}}, few{"few", {}, {}};
  for (int i = 0; i < 20; ++i) many.runs.push_back({{0.01 * (1 + i / 20.0), 3.0 - 0.01 * i}});
  for (int i = 0; i < 5; ++i) few.runs.push_back({{0.02 * (1 + i / 5.0), 2.5 - 0.01 * i}});
  const BenchFigure mixed({many, few}, 1.0, {});
  EXPECT_TRUE(mixed.hasBand(0));
  EXPECT_FALSE(mixed.hasBand(1));
  std::ostringstream out;
  writeSvg(out, mixed.page(), [&mixed](Canvas& c) { mixed.draw(c); });
  const test::SvgDocument doc = test::scanSvg(out.str());
  EXPECT_EQ(bandsOf(doc, 0), 1u);
  EXPECT_EQ(bandsOf(doc, 1), 0u);
  EXPECT_EQ(polylinesOf(doc, BenchFigure::colourOf(1)), 2u);  // its success and median still
  EXPECT_TRUE(
      hasTextWith(doc, "too few runs for a band or arms (a 99 % interval needs 8 runs): few (5)"))
      << mixed.subtitle().back();
  EXPECT_TRUE(hasTextWith(doc, "5\u201320 runs a planner, 1 s each"));

  const BenchFigure only_few({few}, 1.0, {});
  EXPECT_EQ(only_few.subtitle(),
            std::vector<std::string>{"medians only: a 99 % interval needs 8 runs a planner, and "
                                     "these have fewer (no bands, no arms)"});
  // The 90 % interval needs only 5.
  BenchFigureOptions ninety;
  ninety.confidence = 0.9;
  EXPECT_TRUE(BenchFigure({few}, 1.0, ninety).hasBand(0));
}

// Runs a batch limit ended (--batches) say so in the title: the time limit only bounded them.
TEST(BenchFigure, TheTitleNamesTheBatchLimitThatEndedTheRuns) {
  BenchFigureOptions options;
  options.batches = 3;
  const BenchFigure figure(knownSeries(), 0.3, options);
  std::ostringstream out;
  writeSvg(out, figure.page(), [&figure](Canvas& c) { figure.draw(c); });
  EXPECT_TRUE(
      hasTextWith(test::scanSvg(out.str()), "runs a planner, 3 batches each (at most 0.3 s)"));
}

test::SvgDocument svgOf(const BenchFigure& figure) {
  std::ostringstream out;
  writeSvg(out, figure.page(), [&figure](Canvas& c) { figure.draw(c); });
  return test::scanSvg(out.str());
}

// Ten runs a planner that a batch limit ended long before the 1.2 s time limit: "early" solves
// at 2-3 ms and stops at 5-14 ms, "late" solves at 4-5 ms and stops at 20-29 ms.
std::vector<BenchSeries> batchEndedSeries() {
  BenchSeries early{"early", {}, {}}, late{"late", {}, {}};
  for (int i = 0; i < 10; ++i) {
    early.runs.push_back({{0.002 + 0.0001 * i, 3.0 - 0.01 * i}, {0.004, 2.0 - 0.01 * i}});
    early.ends.push_back(0.005 + 0.001 * i);
    late.runs.push_back({{0.004 + 0.0001 * i, 2.5 - 0.01 * i}});
    late.ends.push_back(0.020 + 0.001 * i);
  }
  return {early, late};
}

// The largest x of the polylines (or polygons) drawn in series s's colour, and how many.
std::pair<double, std::size_t> rightmostOf(const test::SvgDocument& doc, std::size_t s,
                                           const std::string& element, bool dashed_only = false) {
  double right = -1;
  std::size_t n = 0;
  for (const auto& p : doc.paths) {
    const auto& colour = element == "polygon" ? p.fill : p.stroke;
    if (p.element != element || !colour || !test::sameColour(*colour, BenchFigure::colourOf(s))) {
      continue;
    }
    if (dashed_only && p.dash <= 0) continue;
    ++n;
    for (const Vec2& v : p.points) right = std::max(right, v.x);
  }
  return {right, n};
}

TEST(BenchFigure, EachPlannersCurvesStopWhereItsLastRunEnded) {
  const BenchFigure figure(batchEndedSeries(), 1.2, {});
  EXPECT_DOUBLE_EQ(figure.firstEnd(0), 0.005);
  EXPECT_DOUBLE_EQ(figure.lastEnd(0), 0.014);
  EXPECT_DOUBLE_EQ(figure.lastEnd(1), 0.029);
  // The axis ends at the next 1-2-3-5 step above the last run's end, not at the time limit.
  EXPECT_DOUBLE_EQ(figure.timeAxisEnd(), 0.03);
  const test::SvgDocument doc = svgOf(figure);
  for (std::size_t s = 0; s < 2; ++s) {
    const double end = figure.successPixel(figure.lastEnd(s), 0).x;
    // Success and median: each solid to the first run's end, dashed from there to the last's.
    const auto [right, lines] = rightmostOf(doc, s, "polyline");
    EXPECT_EQ(lines, 4u) << s;
    EXPECT_NEAR(right, end, 0.01) << s;
    const auto [dashed_right, dashed] = rightmostOf(doc, s, "polyline", true);
    EXPECT_EQ(dashed, 2u) << s;
    EXPECT_NEAR(dashed_right, end, 0.01) << s;
    EXPECT_NEAR(rightmostOf(doc, s, "polygon").first, end, 0.01) << s;  // the band, too
  }
  for (const auto& p : doc.paths) {  // each dashed part begins where the first run ended
    if (p.element != "polyline" || p.dash <= 0) continue;
    const std::size_t s = test::sameColour(*p.stroke, BenchFigure::colourOf(0)) ? 0 : 1;
    EXPECT_NEAR(p.points.front().x, figure.successPixel(figure.firstEnd(s), 0).x, 0.01);
  }
  EXPECT_TRUE(hasTextWith(doc, "each curve stops where its planner's last run ended"));
  EXPECT_TRUE(hasTextWith(doc, "30 ms"));

  // Runs without an end (a failed process, an older runs file) ran to the limit: the axis and
  // the curves reach it, nothing is dashed and the subtitle says nothing of ends.
  const BenchFigure limited(knownSeries(), 1.2, {});
  EXPECT_DOUBLE_EQ(limited.timeAxisEnd(), 1.2);
  const test::SvgDocument whole = svgOf(limited);
  EXPECT_EQ(rightmostOf(whole, 0, "polyline", true).second, 0u);
  EXPECT_NEAR(rightmostOf(whole, 0, "polyline").first, limited.successPixel(1.2, 0).x, 0.01);
  EXPECT_FALSE(hasTextWith(whole, "stops where"));
}

// No label runs into another or off the page: "1 s" and "1.2 s" at the end of a 1.2 s axis
// once drew as "11.2 s".
TEST(BenchFigure, NoTwoLabelsOverlap) {
  BenchFigureOptions batches;
  batches.batches = 3;
  struct Case {
    std::vector<BenchSeries> series;
    double limit;
    const char* end_label;
  };
  for (const Case& c :
       {Case{knownSeries(), 1.2, "1.2 s"}, Case{knownSeries(), 1.0, "1 s"},
        Case{knownSeries(), 0.3, "300 ms"}, Case{knownSeries(), 12, "12 s"},
        Case{knownSeries(), 0.11, "110 ms"}, Case{batchEndedSeries(), 1.2, "30 ms"}}) {
    const BenchFigure figure(c.series, c.limit, batches);
    const test::SvgDocument doc = svgOf(figure);
    EXPECT_TRUE(hasTextWith(doc, c.end_label)) << c.limit;
    std::vector<std::pair<Rect, std::string>> boxes;
    for (const test::SvgText& t : doc.texts) {
      if (!t.rotated) boxes.emplace_back(test::textBox(t), t.text);
    }
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const Rect& b = boxes[i].first;
      EXPECT_TRUE(b.x >= 0 && b.y >= 0 && b.right() <= figure.page().width &&
                  b.bottom() <= figure.page().height)
          << "'" << boxes[i].second << "' leaves the page (limit " << c.limit << ")";
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        EXPECT_FALSE(test::overlaps(b, boxes[j].first))
            << "'" << boxes[i].second << "' and '" << boxes[j].second << "' overlap (limit "
            << c.limit << ")";
      }
    }
  }
}

TEST(BenchFigure, WritesSvgAndPdfToo) {
  const BenchFigure figure(knownSeries(), 1.0, {});
  for (const char* ext : {".svg", ".pdf"}) {
    const std::string path = test::outputPath(std::string("bench") + ext);
    writeBenchFigure(figure, path);
    std::ifstream in(path);
    std::string head(5, '\0');
    in.read(head.data(), 5);
    EXPECT_EQ(head, ext == std::string(".pdf") ? "%PDF-" : "<?xml") << path;
  }
}

TEST(BenchFigure, RefusesWhatItCannotDraw) {
  EXPECT_THROW(BenchFigure({}, 1.0, {}), std::invalid_argument);
  EXPECT_THROW(BenchFigure(knownSeries(), 0, {}), std::invalid_argument);
  BenchFigureOptions tiny;
  tiny.page = {60, 60};
  EXPECT_THROW(BenchFigure(knownSeries(), 1.0, tiny), std::invalid_argument);
  EXPECT_THROW(writeBenchFigure(BenchFigure(knownSeries(), 1.0, {}), "x.jpg"),
               std::invalid_argument);
}

}  // namespace
}  // namespace fdit::viz
