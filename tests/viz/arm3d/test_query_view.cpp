// A query step in 3D from a real DARKO run (fdit plan, seed 4, two batches): its force arrow
// is the tool's motion by forward kinematics, its search area is the ellipsoid's boundary
// mapped through forward kinematics (so a stretched step's differs from the ball's), and
// `fdit render3d --pick` draws the charges, the arrow and the search area in their colours.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "fdit/scene/scene_checkers.h"
#include "fdit/viz/arm3d/query_figure.h"
#include "fdit/viz/arm3d/query_view.h"
#include "fdit/viz/replay/query_pick.h"
#include "fdit/viz/replay/trace_frames.h"
#include "support/png_pixels.h"
#include "support/run_command.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;

class QueryView3d : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each case as a process of its own, in parallel: a folder each.
    dir_ = fs::temp_directory_path() / ("fdit-query-view-3d-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    trace_ = (dir_ / "darko.fdtrace.zst").string();
    const auto r = runCommand(fditCommand(std::string("plan --scene ") + FDIT_SOURCE_DIR +
                                          "/scenes/darko-shelf.yaml --planner fdit --seed 4 "
                                          "--batches 2 --trace " +
                                          trace_));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // The query with the most refinement steps at `step` (chosen: its chosen step).
  static viz::SliceFrame frameAt(viz::TraceFrames& frames, std::optional<std::size_t> step) {
    const auto q = viz::pickQuery(frames.trace(), viz::PickRule::kMostSteps);
    EXPECT_TRUE(q.has_value());
    const trace::QueryEvent query = frames.query(*q);
    return frames.frame(viz::Moment::atQuery(*q, step.value_or(query.chosen_step)));
  }

  static fs::path dir_;
  static std::string trace_;
};
fs::path QueryView3d::dir_;
std::string QueryView3d::trace_;

TEST_F(QueryView3d, TheForceArrowIsTheToolsMotionAlongTheForceByForwardKinematics) {
  viz::TraceFrames frames(trace_);
  const robot::RobotChecker checker = scene::makeRobotChecker(frames.scene());
  int checked = 0;
  const viz::SliceFrame chosen = frameAt(frames, std::nullopt);
  for (std::size_t s = 0; s < chosen.query->steps.size(); ++s) {
    viz::SliceFrame frame = chosen;
    frame.step = s;
    const viz::QueryView view = viz::buildQueryView(frames.scene(), frame);
    const std::vector<double>& q = frame.query->centre;
    const std::vector<double>& f = frame.currentStep()->resultant;
    double norm = 0;
    for (double c : f) norm += c * c;
    norm = std::sqrt(norm);
    ASSERT_GT(norm, 0) << "step " << s;
    ASSERT_TRUE(view.force_tip.has_value()) << "step " << s;
    // A forward difference of our own, with another step than the view's central one.
    constexpr double h = 1e-4;
    std::vector<double> ahead = q;
    for (std::size_t i = 0; i < q.size(); ++i) ahead[i] += h * f[i] / norm;
    const Eigen::Vector3d moved =
        (viz::endEffector(checker, ahead.data()) - viz::endEffector(checker, q.data())) / h;
    const Eigen::Vector3d arrow = *view.force_tip - view.tool;
    EXPECT_GT(arrow.normalized().dot(moved.normalized()), 0.9999) << "step " << s;
    EXPECT_NEAR(view.tool_speed, moved.norm(), 1e-3 * moved.norm()) << "step " << s;
    EXPECT_TRUE(view.tool.isApprox(viz::endEffector(checker, q.data())));
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST_F(QueryView3d, EveryChargeSitsAtItsToolPointSizedOnTheLogScale) {
  viz::TraceFrames frames(trace_);
  const robot::RobotChecker checker = scene::makeRobotChecker(frames.scene());
  const viz::SliceFrame frame = frameAt(frames, std::nullopt);
  const viz::QueryView view = viz::buildQueryView(frames.scene(), frame);
  const trace::RefinementStep& step = *frame.currentStep();
  ASSERT_EQ(view.charge_tools.size(), step.charges.size());
  double smallest = 1e9, largest = 0;
  for (std::size_t i = 0; i < step.charges.size(); ++i) {
    for (const viz::FrameSample& s : frame.samples) {
      if (s.id == step.charges[i].id) {
        EXPECT_TRUE(view.charge_tools[i].isApprox(viz::endEffector(checker, s.x.data())));
      }
    }
    smallest = std::min(smallest, view.charge_radii[i]);
    largest = std::max(largest, view.charge_radii[i]);
  }
  EXPECT_GT(largest, 2 * smallest) << "the sizes should say which charges push hardest";
  EXPECT_GT(view.neighbour_links, 0u);
}

TEST_F(QueryView3d, TheSearchAreaOfAStretchedStepDiffersFromTheBalls) {
  viz::TraceFrames frames(trace_);
  const viz::SliceFrame ball = frameAt(frames, 0);
  const viz::SliceFrame chosen = frameAt(frames, std::nullopt);
  ASSERT_GT(chosen.step, 0u);
  const trace::Ellipsoid& stretched = chosen.currentStep()->ellipsoid;
  const double widest = *std::max_element(stretched.v.begin(), stretched.v.end());
  const double narrowest = *std::min_element(stretched.v.begin(), stretched.v.end());
  ASSERT_GT(widest / narrowest, 2) << "the chosen step's ellipse is not stretched";
  const viz::QueryView a = viz::buildQueryView(frames.scene(), ball);
  const viz::QueryView b = viz::buildQueryView(frames.scene(), chosen);
  ASSERT_EQ(a.search_tools.size(), b.search_tools.size());
  ASSERT_GT(a.search_tools.size(), 100u);
  // The same boundary directions: the tool points move as the ellipsoid's shape does.
  double moved = 0;
  for (std::size_t i = 0; i < a.search_tools.size(); ++i) {
    moved += (a.search_tools[i] - b.search_tools[i]).norm();
  }
  EXPECT_GT(moved / static_cast<double>(a.search_tools.size()), 0.05) << "metres, on average";
}

TEST_F(QueryView3d, BoundaryDirectionsAreUnitVectorsStartingWithTheAxes) {
  const auto d = viz::boundaryDirections(8, 50);
  ASSERT_EQ(d.size(), 66u);
  for (const auto& u : d) {
    double n = 0;
    for (double c : u) n += c * c;
    EXPECT_NEAR(n, 1, 1e-12);
  }
  EXPECT_EQ(d[0][0], 1);
  EXPECT_EQ(d[1][0], -1);
  EXPECT_EQ(viz::boundaryDirections(8, 50), d) << "the same on every call";
}

bool isRedMark(const viz::Rgba& c) {
  return c.r > 0.45 && c.g < 0.25 && c.b < 0.25;
}
bool isBlueMark(const viz::Rgba& c) {
  return c.b > 0.45 && c.r < 0.3 && c.b > c.g + 0.25;
}
bool isGreenMark(const viz::Rgba& c) {
  return c.g > 0.35 && c.g > c.r + 0.25 && c.g > c.b + 0.2;
}
// The translucent orange over the background blue: warmer than it by far.
bool isOrangeTint(const viz::Rgba& c) {
  return c.r > c.b + 0.08 && c.g > c.b && c.r >= c.g;
}

TEST_F(QueryView3d, Render3dDrawsChargesArrowAndSearchAreaInTheirColours) {
  std::map<std::string, std::vector<viz::Rgba>> pictures;
  for (const std::string step : {"0", "chosen"}) {
    const std::string out = (dir_ / ("step-" + step + ".png")).string();
    const std::string which = step == "chosen" ? "" : " --step " + step;
    const auto r = runCommand(fditCommand("render3d " + trace_ + " --pick most-steps" + which +
                                          " --no-world --no-grid --no-samples --size 480x400 "
                                          "--out " +
                                          out));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const viz::test::PngPixels png(out);
    ASSERT_EQ(png.width(), 480);
    ASSERT_EQ(png.height(), 400);
    // The picture is the page's top; caption, legend and bars are under it.
    int red = 0, blue = 0, green = 0, orange = 0;
    std::vector<viz::Rgba>& pixels = pictures[step];
    for (int y = 0; y < 200; ++y) {
      for (int x = 0; x < png.width(); ++x) {
        const viz::Rgba c = png.at({x + 0.5, y + 0.5});
        pixels.push_back(c);
        red += isRedMark(c);
        blue += isBlueMark(c);
        green += isGreenMark(c);
        orange += isOrangeTint(c);
      }
    }
    EXPECT_GT(red, 20) << "invalid charges, step " << step;
    EXPECT_GT(blue, 20) << "valid charges, step " << step;
    EXPECT_GT(green, 10) << "the force arrow, step " << step;
    EXPECT_GT(orange, 500) << "the search area, step " << step;
  }
  int differ = 0;
  for (std::size_t i = 0; i < pictures["0"].size(); ++i) {
    differ += isOrangeTint(pictures["0"][i]) != isOrangeTint(pictures["chosen"][i]);
  }
  EXPECT_GT(differ, 500) << "the ball's search area and the chosen step's look alike";
}

TEST_F(QueryView3d, BadQueryRequestsAreOneMessage) {
  const std::string out = (dir_ / "bad.png").string();
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"--query 999999", "query"},
           {"--pick most-steps --step 99", "step"},
           {"--pick most-steps --ghosts many", "--ghosts 'many'"},
           {"--pick nothing", "--pick 'nothing'"},
           {"--pick most-steps --config goal", "--config"},
       }) {
    const auto r = runCommand(fditCommand("render3d " + trace_ + " " + args + " --out " + out));
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

}  // namespace
}  // namespace fdit
