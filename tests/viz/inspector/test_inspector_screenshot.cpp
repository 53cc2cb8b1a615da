// The headless inspector (OffscreenInspector, behind `fdit inspect --screenshot`) on a real
// FDIT* run: the slice view has the figure's colours where the trace says a wall, a valid and
// an invalid sample, the query vertex and the resultant are (placed by SliceFigure::toPixel,
// offset by the view's place in the window), agrees with `fdit render` of the same request
// pixel for pixel nearly everywhere, and the panels show their background with text on it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "fdit/viz/inspector/inspector_context.h"
#include "fdit/viz/inspector/offscreen_inspector.h"
#include "fdit/viz/render/render_request.h"
#include "support/colour_share.h"
#include "support/known_trace.h"
#include "support/png_pixels.h"
#include "support/run_command.h"

namespace fdit::viz {
namespace {

const Rgba kWhite{1, 1, 1};

double segmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double length2 = ab.dot(ab);
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0;
  return (p - (a + ab * t)).length();
}

// Everything the figure draws in the plot, as points and segments in page px, so a check can
// pick a pixel that only one thing covers.
struct Marks {
  std::vector<Vec2> points;
  std::vector<std::pair<Vec2, Vec2>> segments;

  double clearance(Vec2 p, const Vec2* except = nullptr) const {
    double d = 1e9;
    for (const Vec2& q : points) {
      if (except == nullptr || (q - *except).length() > 1e-9) d = std::min(d, (p - q).length());
    }
    for (const auto& [a, b] : segments) d = std::min(d, segmentDistance(p, a, b));
    return d;
  }
};

void addEllipse(Marks& m, const SliceFigure& f, const std::optional<PlaneEllipse>& e) {
  if (!e) return;
  Vec2 last;
  for (int i = 0; i <= 360; ++i) {
    const double t = 2 * M_PI * i / 360, c = std::cos(e->angle), s = std::sin(e->angle);
    const double x = e->semi_major * std::cos(t), y = e->semi_minor * std::sin(t);
    const Vec2 p = f.transform()({e->centre.x + c * x - s * y, e->centre.y + s * x + c * y});
    if (i > 0) m.segments.push_back({last, p});
    last = p;
  }
}

Marks marksOf(const SliceFigure& f, const SliceFrame& frame) {
  Marks m;
  std::map<trace::SampleId, Vec2> at;
  for (const FrameSample& s : frame.samples) {
    at[s.id] = f.toPixel(s.x);
    m.points.push_back(at[s.id]);
  }
  for (const TreeEdge& e : frame.tree) m.segments.push_back({at[e.parent], at[e.child]});
  for (std::size_t i = 0; i + 1 < frame.path.size(); ++i) {
    m.segments.push_back({at[frame.path[i]], at[frame.path[i + 1]]});
  }
  for (const auto& a : f.chargeArrows()) {
    if (a) m.segments.push_back({a->tail, a->tip});
  }
  if (const auto r = f.resultantArrow()) m.segments.push_back({r->tail, r->tip});
  addEllipse(m, f, f.searchSection());
  addEllipse(m, f, f.informedSection());
  m.points.push_back(f.toPixel(frame.start));
  m.points.push_back(f.toPixel(frame.goal));
  return m;
}

::testing::AssertionResult shows(const RgbImage& image, Vec2 p, const Rgba& colour) {
  const Rgba seen = image.at(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
  if (test::near(seen, colour, 4.0 / 255)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "at (" << p.x << ", " << p.y << "): " << test::describe(seen) << ", expected "
         << test::describe(colour);
}

class HeadlessInspector : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    trace_ = new std::string(
        test::outputPath("inspector-corridor-" + std::to_string(getpid()) + ".jsonl"));
    const auto r = runCommand(fditCommand(
        "plan --scene scenes/corridor-2d.yaml --planner fdit --seed 3 --batches 2 --time 30 "
        "--set samples_per_batch=60 --trace " +
        *trace_));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    std::filesystem::remove(*trace_);
    delete trace_;
  }

  void SetUp() override {
    session_ = std::make_unique<InspectorSession>(*trace_);
    ASSERT_TRUE(session_->navigator().pick(state_, PickRule::kMostSteps));
    shot_ = inspector_.capture(*session_, state_);
    figure_ = &session_->figure(state_, {shot_.layout.view.width, shot_.layout.view.height});
    origin_ = {shot_.layout.view.x, shot_.layout.view.y};
  }
  // A page px of the figure in the screenshot.
  Vec2 screen(Vec2 page_px) const { return origin_ + page_px; }

  static std::string* trace_;
  OffscreenInspector inspector_{1400, 900};
  std::unique_ptr<InspectorSession> session_;
  InspectorState state_;
  InspectorScreenshot shot_;
  const SliceFigure* figure_ = nullptr;
  Vec2 origin_;
};
std::string* HeadlessInspector::trace_ = nullptr;

TEST_F(HeadlessInspector, IsTheSizeAskedWithTheViewWhereTheLayoutPutsIt) {
  EXPECT_EQ(shot_.image.width, 1400);
  EXPECT_EQ(shot_.image.height, 900);
  const InspectorLayout expected = inspectorLayout(1400, 900);
  EXPECT_EQ(shot_.layout.view.width, expected.view.width);
  EXPECT_EQ(shot_.layout.side.x, expected.side.x);
  EXPECT_GT(shot_.layout.view.width, 0.6 * 1400) << "the slice should get most of the window";
  EXPECT_GT(shot_.frame_ms, 0);
}

TEST_F(HeadlessInspector, TheViewShowsWallsAndSamplesWhereTheTraceHasThem) {
  const SliceFrame& frame = session_->frame(state_);
  const Marks marks = marksOf(*figure_, frame);
  const Rect& plot = figure_->plot();
  auto inPlot = [&](Vec2 p) {
    return p.x > plot.x + 3 && p.x < plot.right() - 3 && p.y > plot.y + 3 &&
           p.y < plot.bottom() - 3;
  };

  // Walls: inside each obstacle, points no sample, edge, arrow or ellipse comes near.
  int walls = 0;
  for (const validity::Box& box : session_->frames().scene().obstacles) {
    for (int i = 1; i < 10; ++i) {
      for (int j = 1; j < 10; ++j) {
        const double u = i / 10.0, v = j / 10.0;
        const std::vector<double> x{box.lower[0] + u * (box.upper[0] - box.lower[0]),
                                    box.lower[1] + v * (box.upper[1] - box.lower[1])};
        const Vec2 p = figure_->toPixel(x);
        if (!inPlot(p) || marks.clearance(p) < 12) continue;
        EXPECT_TRUE(shows(shot_.image, screen(p), palette::kObstacle))
            << "wall at " << u << ", " << v;
        ++walls;
      }
    }
  }
  EXPECT_GE(walls, 10);

  // Samples off the query: each alone in its neighbourhood shows its colour at its centre.
  int valid = 0, invalid = 0;
  std::vector<trace::SampleId> charges;
  for (const trace::Charge& c : frame.currentStep()->charges) charges.push_back(c.id);
  for (const FrameSample& s : frame.samples) {
    if (s.id <= 1 || std::count(charges.begin(), charges.end(), s.id) != 0) continue;
    const Vec2 p = figure_->toPixel(s.x);
    if (!inPlot(p) || marks.clearance(p, &p) < 12) continue;
    EXPECT_TRUE(
        shows(shot_.image, screen(p), s.valid ? palette::kValidSample : palette::kInvalidSample))
        << "sample " << s.id;
    ++(s.valid ? valid : invalid);
  }
  EXPECT_GE(valid, 5);
  EXPECT_GE(invalid, 5);

  // Free space far from everything is white.
  int free_space = 0;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      const double u = 0.05 + i / 10.0, v = 0.05 + j / 10.0;
      const Vec2 p{plot.x + u * plot.width, plot.y + v * plot.height};
      const Vec2 plane = figure_->transform().toPlane(p);
      bool in_wall = false;
      for (const validity::Box& box : session_->frames().scene().obstacles) {
        in_wall |= plane.x >= box.lower[0] - 0.02 && plane.x <= box.upper[0] + 0.02 &&
                   plane.y >= box.lower[1] - 0.02 && plane.y <= box.upper[1] + 0.02;
      }
      if (in_wall || marks.clearance(p) < 12) continue;
      EXPECT_TRUE(shows(shot_.image, screen(p), kWhite)) << "free space at " << u << ", " << v;
      ++free_space;
    }
  }
  EXPECT_GE(free_space, 5);
}

TEST_F(HeadlessInspector, TheQueryVertexIsARingAndTheResultantPointsFromIt) {
  const SliceFrame& frame = session_->frame(state_);
  const Vec2 vertex = screen(figure_->toPixel(frame.query->centre));
  EXPECT_TRUE(shows(shot_.image, vertex, kWhite));
  // A black ring around the white centre, found on most rays out of it (arrows cross a few).
  int rays_with_ring = 0;
  for (int k = 0; k < 16; ++k) {
    const Vec2 dir{std::cos(2 * M_PI * k / 16), std::sin(2 * M_PI * k / 16)};
    for (double r = 1; r < 12; r += 0.5) {
      const Vec2 p = vertex + dir * r;
      const Rgba c = shot_.image.at(static_cast<int>(p.x), static_cast<int>(p.y));
      if (c.r < 0.25 && c.g < 0.25 && c.b < 0.25) {
        ++rays_with_ring;
        break;
      }
    }
  }
  EXPECT_GE(rays_with_ring, 12);
  const auto resultant = figure_->resultantArrow();
  ASSERT_TRUE(resultant);
  const Vec2 along = resultant->tip - resultant->tail;
  ASSERT_GT(along.length(), 10);
  EXPECT_TRUE(shows(shot_.image, screen(resultant->tip - along * (6.0 / along.length())),
                    palette::kResultantForce));
}

double share(const RgbImage& image, const Rect& r, const Rgba& colour) {
  return test::colourShare(r, colour, [&image](int x, int y) { return image.at(x, y); });
}

TEST_F(HeadlessInspector, ThePanelsShowTheirBackgroundWithTextOnIt) {
  for (const Rect& panel : {shot_.layout.side, shot_.layout.timeline}) {
    const double background = share(shot_.image, panel, kPanelBackground);
    EXPECT_GT(background, 0.4) << "most of a panel is its background";
    EXPECT_LT(background, 0.97) << "and some of it is text and widgets";
  }
  // Text in the panel's first lines, where the run's header is: light pixels on the dark.
  const Rect header{shot_.layout.side.x + 10, 40, shot_.layout.side.width - 20, 60};
  EXPECT_GT(share(shot_.image, header, kPanelBackground), 0.5);
  std::size_t light = 0;
  for (int y = static_cast<int>(header.y); y < static_cast<int>(header.bottom()); ++y) {
    for (int x = static_cast<int>(header.x); x < static_cast<int>(header.right()); ++x) {
      const Rgba c = shot_.image.at(x, y);
      light += c.r + c.g + c.b > 1.8 ? 1 : 0;
    }
  }
  EXPECT_GT(light, 100u) << "the header should have text";
}

TEST_F(HeadlessInspector, TheViewAgreesWithFditRenderOfTheSameRequest) {
  const PageSize page{shot_.layout.view.width, shot_.layout.view.height};
  const RenderRequest request =
      session_->renderRequest(state_, page, test::outputPath("inspector-as-render.png"));
  renderTrace(request);
  const test::PngPixels file(request.out);
  ASSERT_EQ(file.width(), static_cast<int>(page.width));
  // Pixel by pixel over the plot: the two rasterisers differ only along edges (anti-aliasing)
  // and in the glyphs, so nearly every pixel has the same colour in both.
  const Rect& plot = figure_->plot();
  std::size_t n = 0, differ = 0;
  for (double y = plot.y + 0.5; y < plot.bottom(); y += 1) {
    for (double x = plot.x + 0.5; x < plot.right(); x += 1) {
      const Rgba a = file.at({x, y});
      const Vec2 s = screen({x, y});
      const Rgba b = shot_.image.at(static_cast<int>(s.x), static_cast<int>(s.y));
      ++n;
      differ += test::near(a, b, 0.2) ? 0 : 1;
    }
  }
  const double fraction = static_cast<double>(differ) / static_cast<double>(n);
  EXPECT_LT(fraction, 0.01) << differ << " of " << n << " plot pixels differ";
  std::cout << "plot pixels differing from fdit render's: " << 100 * fraction << " %\n";
}

}  // namespace
}  // namespace fdit::viz
