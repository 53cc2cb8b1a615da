// A bad frame or bad options get one clear message naming what is wrong; a good one lays out.

#include <gtest/gtest.h>

#include <string>

#include "fdit/viz/slice/slice_figure.h"
#include "support/known_frames.h"

namespace fdit::viz {
namespace {

// The message of the std::invalid_argument that building a figure throws ("" if none).
std::string complaint(const SliceFrame& frame, const FigureOptions& options = {}) {
  try {
    SliceFigure figure(frame, options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SliceFrame, AGoodFrameLaysOut) {
  EXPECT_EQ(complaint(test::knownCorridor()), "");
}

TEST(SliceFrame, NamesTheSampleWithTheWrongDimension) {
  SliceFrame f = test::knownCorridor();
  const std::vector<double> x = f.samples[3].x.vector();
  f.samples.erase(f.samples.begin() + 3);
  f.addSample(20, {x[0], x[1], 0.5});
  const std::string message = complaint(f);
  EXPECT_NE(message.find("sample 20"), std::string::npos) << message;
  EXPECT_NE(message.find("3 coordinates, expected 2"), std::string::npos) << message;
}

TEST(SliceFrame, AddingASampleToACopyLeavesTheOriginalsPointsAsTheyWere) {
  const SliceFrame original = test::knownCorridor();
  SliceFrame copy = original;
  ASSERT_EQ(copy.points, original.points);  // shared, not copied
  const std::vector<double> before = *original.points;
  copy.addSample(99, {0.25, 0.75}, false);
  EXPECT_NE(copy.points, original.points);
  EXPECT_EQ(*original.points, before);
  EXPECT_EQ(original.samples.size() + 1, copy.samples.size());
  for (std::size_t i = 0; i < original.samples.size(); ++i) {
    EXPECT_EQ(copy.samples[i].x.vector(), original.samples[i].x.vector());
    EXPECT_NE(copy.samples[i].x.data(), original.samples[i].x.data());  // follows its points
  }
  EXPECT_EQ(copy.samples.back().x.vector(), (std::vector<double>{0.25, 0.75}));
  EXPECT_EQ(complaint(copy), "");
  EXPECT_EQ(complaint(original), "");
}

TEST(SliceFrame, NamesASampleWhosePointLiesOutsideTheFramesPoints) {
  SliceFrame f = test::knownCorridor();
  const std::vector<double> elsewhere{0.5, 0.5};
  f.samples[2].x = trace::PointView(elsewhere);
  const std::string message = complaint(f);
  EXPECT_NE(message.find("lies outside the frame's points"), std::string::npos) << message;
}

TEST(SliceFrame, NamesAnIdTheSamplesLack) {
  SliceFrame f = test::knownCorridor();
  f.tree.push_back({2, 99});
  const std::string message = complaint(f);
  EXPECT_NE(message.find("tree edge 4"), std::string::npos) << message;
  EXPECT_NE(message.find("sample 99"), std::string::npos) << message;
  f = test::knownCorridor();
  f.path.push_back(77);
  EXPECT_NE(complaint(f).find("path entry 4"), std::string::npos);
  f = test::knownCorridor();
  f.query->steps[0].charges[0].id = 55;
  EXPECT_NE(complaint(f).find("charge 0"), std::string::npos);
}

TEST(SliceFrame, RejectsRepeatedIdsBadBoundsAndAStepPastTheEnd) {
  SliceFrame f = test::knownCorridor();
  f.samples.push_back(f.samples[0]);
  EXPECT_NE(complaint(f).find("appears twice"), std::string::npos);
  f = test::knownCorridor();
  f.upper[1] = -1;
  EXPECT_NE(complaint(f).find("lower > upper on axis 1"), std::string::npos);
  f = test::knownCorridor();
  f.step = 3;
  EXPECT_NE(complaint(f).find("past the query's 1 refinement steps"), std::string::npos);
  f = test::knownCorridor();
  f.obstacles[0].upper.pop_back();
  EXPECT_NE(complaint(f).find("obstacle 0"), std::string::npos);
  f = test::knownCorridor();
  f.query->steps[0].ellipsoid.model = "cube";
  EXPECT_NE(complaint(f).find("unknown ellipsoid model 'cube'"), std::string::npos);
  f = test::knownCorridor();
  f.lower = {0};
  f.upper = {1};
  EXPECT_NE(complaint(f).find("at least 2"), std::string::npos);
}

TEST(SliceFrame, RejectsBadOptions) {
  const SliceFrame f = test::knownCorridor();
  FigureOptions o;
  o.axes = std::make_pair(std::size_t{0}, std::size_t{2});
  EXPECT_NE(complaint(f, o).find("below the dimension 2"), std::string::npos);
  o = {};
  o.through = std::vector<double>{0.5};
  EXPECT_NE(complaint(f, o).find("1 coordinates, expected 2"), std::string::npos);
  o = {};
  o.font_scale = 8;
  EXPECT_NE(complaint(f, o).find("no room for the plot"), std::string::npos);
  o = {};
  o.window = PlaneBox{{0, 0}, {0, 1}};
  EXPECT_NE(complaint(f, o), "");
}

TEST(SliceFigure, DefaultsSliceThroughTheQueryVertexOnTheLargestEllipseAxes) {
  SliceFrame f = test::knownSlab();
  trace::QueryEvent q;
  q.centre = {0.4, 0.6, 0.2};
  q.k = 1;
  trace::RefinementStep step;
  step.ellipsoid.model = "axis";
  step.ellipsoid.v = {0.5, 0.2, 2.0};
  step.ellipsoid.radius = 0.1;
  step.charges.push_back({3, 1, 0, 0, {}});
  q.steps.push_back(step);
  f.query = q;
  test::fillForces(f, f.query->steps[0]);
  const SliceFigure figure(f);
  EXPECT_EQ(figure.slice().axis_x, 0u);
  EXPECT_EQ(figure.slice().axis_y, 2u);
  EXPECT_EQ(figure.slice().through, q.centre);
  EXPECT_DOUBLE_EQ(figure.slice().slab_half_width, 0.05);  // 5 % of the mean extent 1
  ASSERT_TRUE(figure.searchSection());
  EXPECT_NEAR(figure.searchSection()->semi_major, 0.2, 1e-12);
  EXPECT_NEAR(figure.searchSection()->semi_minor, 0.05, 1e-12);
}

}  // namespace
}  // namespace fdit::viz
