#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "fdit/common/usage_error.h"
#include "fdit/scene/scene_checkers.h"
#include "fdit/viz/arm3d/arm_figure.h"
#include "fdit/viz/arm3d/camera.h"
#include "fdit/viz/osmesa/offscreen_view.h"
#include "support/arm_pixels.h"
#include "support/png_pixels.h"
#include "support/robot_fixture.h"

namespace fdit::viz {
namespace {

using robot::testing::shelfScene;
using test::countPixels;
using test::difference;
using test::isMagenta;
using test::isRed;

constexpr int kWidth = 320, kHeight = 240;

struct Rendered {
  ArmFigure figure;
  Camera camera;
  RgbImage image;
};

Rendered render(const ArmFigureSpec& spec, const std::string& camera = "front") {
  Rendered r;
  r.figure = buildArmFigure(shelfScene(), spec);
  r.camera = cameraFromSpec(camera, r.figure.focus, static_cast<double>(kWidth) / kHeight);
  OffscreenView view;
  r.image = view.render(r.figure.drawing, r.camera, {kWidth, kHeight, 2});
  return r;
}

int count(const RgbImage& image, bool (*is)(const Rgba&)) {
  return countPixels([&image](int x, int y) { return image.at(x, y); }, image.width, image.height,
                     is);
}

TEST(ArmView, RendersWithNoDisplay) {
  ::unsetenv("DISPLAY");
  ArmFigureSpec spec;
  spec.solid = {shelfScene().goal};
  const Rendered r = render(spec, "oblique");
  ASSERT_EQ(r.image.width, kWidth);
  ASSERT_EQ(r.image.height, kHeight);
  int drawn = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      drawn += difference(r.image.at(x, y), r.figure.drawing.background) > 0.02 ? 1 : 0;
    }
  }
  EXPECT_GT(drawn, kWidth * kHeight / 4);  // the shelf, the floor and the arm fill the view
}

TEST(ArmView, ArmPixelsAreWhereForwardKinematicsPutsTheLinks) {
  // The robot alone: every pixel is either robot or background.
  const scene::Scene& scene = shelfScene();
  ArmFigureSpec spec;
  spec.solid = {scene.start};
  spec.world = false;
  spec.ground_grid = false;
  const Rendered r = render(spec, "front");
  const Rgba background = r.figure.drawing.background;
  const auto checker = scene::makeRobotChecker(scene);
  const auto at = [&r](int x, int y) { return r.image.at(x, y); };
  const auto checks = test::expectRobotAloneAt(at, kWidth, kHeight, r.camera, checker, scene.start,
                                               background, "start");
  EXPECT_GT(checks.centres, 20);
  EXPECT_GT(checks.outside, 1000);
}

TEST(ArmView, CollidingBodiesAreRedWhenAsked) {
  // The wrist folded flat: the forearm and the flange housing collide.
  ArmFigureSpec spec;
  spec.solid = {{0, 0, 0, 0, -1.5, 0, 0.02, 0}};
  spec.world = false;
  auto countRed = [](const RgbImage& image) { return count(image, isRed); };
  const Rendered on = render(spec, "side");
  EXPECT_FALSE(on.figure.contacts.empty());
  EXPECT_GT(countRed(on.image), 200);
  spec.highlight_collisions = false;
  const Rendered off = render(spec, "side");
  EXPECT_EQ(countRed(off.image), 0);
  // A free configuration has nothing red either.
  spec.highlight_collisions = true;
  spec.solid = {shelfScene().start};
  EXPECT_EQ(countRed(render(spec, "side").image), 0);
}

TEST(ArmView, PathShowsGhostsAndTheEndEffectorTrail) {
  const scene::Scene& scene = shelfScene();
  ArmFigureSpec spec;
  spec.solid = {scene.goal};
  spec.world = false;
  spec.ground_grid = false;
  spec.path = {scene.start, scene.goal};
  spec.ghosts = 6;
  const Rendered r = render(spec, "top");
  int ghost_ids = 0;
  for (const auto& item : r.figure.drawing.items) ghost_ids = std::max(ghost_ids, item.layer);
  EXPECT_EQ(ghost_ids, 6);
  // The trail runs between the container's start and goal centres.
  EXPECT_GT(count(r.image, isMagenta), 40);
  spec.path.clear();
  EXPECT_EQ(count(render(spec, "top").image, isMagenta), 0);
}

TEST(ArmView, ABodyGetsANewGhostOnlyWhereItHasMovedHalfItsSize) {
  // The base's 0.7 m box drives 0.6 m along the shelf from start to goal: with 16 ghosts it
  // used to draw 16 overlapping copies, one smeared block. Now a copy only where it has moved
  // half its size (the diameter its primitives reach, about 1 m) since the last.
  const scene::Scene& scene = shelfScene();
  ArmFigureSpec spec;
  spec.world = false;
  spec.ground_grid = false;
  spec.path = {scene.start, scene.goal};
  spec.ghosts = 16;
  const ArmFigure figure = buildArmFigure(scene, spec);
  std::set<int> base_ghosts, ghosts;
  for (const DrawItem& item : figure.drawing.items) {
    if (item.layer == 0) continue;
    ghosts.insert(item.layer);
    if (item.size.isApprox(Eigen::Vector3d(0.7, 0.56, 0.4))) base_ghosts.insert(item.layer);
  }
  EXPECT_GE(ghosts.size(), 12u);  // the arm, which moves far, has a copy at most ghosts
  EXPECT_GE(base_ghosts.size(), 1u);
  EXPECT_LE(base_ghosts.size(), 2u);
  EXPECT_EQ(*base_ghosts.begin(), 1);  // the first ghost always shows the whole robot
}

TEST(ArmView, TheSlotFocusIsTheCarriedBoxAtTheGoal) {
  const ArmFigure figure = buildArmFigure(shelfScene(), {});
  ASSERT_FALSE(figure.slot_focus.isEmpty());
  // The 0.30 x 0.20 x 0.147 m container, upright, between the large containers (x from -0.005
  // to 0.305 m) on shelf board 2 (top at 0.6 m), 30 mm above it.
  const Eigen::Vector3d size = figure.slot_focus.sizes();
  EXPECT_NEAR(size.x(), 0.30, 0.01);
  EXPECT_NEAR(size.z(), 0.147, 0.01);
  EXPECT_GT(figure.slot_focus.min().x(), -0.005);
  EXPECT_LT(figure.slot_focus.max().x(), 0.305);
  EXPECT_NEAR(figure.slot_focus.min().z(), 0.63, 0.01);
}

TEST(ArmView, PngKeepsThePixels) {
  ArmFigureSpec spec;
  spec.solid = {shelfScene().goal};
  const Rendered r = render(spec, "oblique");
  const auto file = std::filesystem::temp_directory_path() / "fdit-arm-view.png";
  writePng(r.image, file.string());
  const test::PngPixels back(file.string());
  ASSERT_EQ(back.width(), kWidth);
  ASSERT_EQ(back.height(), kHeight);
  for (const auto& [x, y] : {std::pair{5, 5}, {160, 120}, {300, 200}, {40, 220}}) {
    EXPECT_LT(difference(back.at({x + 0.5, y + 0.5}), r.image.at(x, y)), 0.5 / 255);
  }
  std::filesystem::remove(file);
  EXPECT_THROW(writePng(r.image, "/nonexistent-dir/x.png"), std::runtime_error);
}

TEST(ArmCamera, PresetsFrameTheFocusBox) {
  const Eigen::AlignedBox3d focus(Eigen::Vector3d(-1.6, -0.6, 0), Eigen::Vector3d(0.8, 1.1, 1.8));
  for (const char* preset : {"front", "side", "top", "oblique", "orbit:30,40"}) {
    const Camera c = cameraFromSpec(preset, focus, 4.0 / 3);
    const Eigen::Vector2d centre = c.toPixel(c.target, 400, 300);
    EXPECT_NEAR(centre.x(), 200, 1e-6) << preset;
    EXPECT_NEAR(centre.y(), 150, 1e-6) << preset;
    double nearest_edge = 1e9;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector2d p =
          c.toPixel(focus.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)), 400, 300);
      EXPECT_TRUE(p.x() > 0 && p.x() < 400 && p.y() > 0 && p.y() < 300) << preset << " " << k;
      nearest_edge = std::min({nearest_edge, p.x(), 400 - p.x(), p.y(), 300 - p.y()});
    }
    EXPECT_LT(nearest_edge, 20) << preset << ": framed loosely";  // tight, not just inside
  }
  const Camera look = cameraFromSpec("look:1,2,3,0,0,1", focus, 1.0);
  EXPECT_EQ(look.eye, Eigen::Vector3d(1, 2, 3));
  // Up in the picture is up in the world; +x is to the right seen from the front.
  const Camera front = cameraFromSpec("front", focus, 4.0 / 3);
  EXPECT_LT(front.toPixel(focus.center() + Eigen::Vector3d(0, 0, 0.5), 400, 300).y(), 150);
  EXPECT_GT(front.toPixel(focus.center() + Eigen::Vector3d(0.5, 0, 0), 400, 300).x(), 200);
}

TEST(ArmCamera, BadSpecsAreUsageErrors) {
  const Eigen::AlignedBox3d focus(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  for (const char* bad :
       {"fisheye", "orbit:10", "orbit:a,b", "orbit:10,20,-1", "look:1,2,3", "look:1,1,1,1,1,1"}) {
    EXPECT_THROW(cameraFromSpec(bad, focus, 1.0), UsageError) << bad;
  }
}

TEST(ArmFigure, EvenlySpacedFollowsPathLength) {
  const std::vector<Configuration> path = {{0, 0}, {1, 0}, {1, 3}};
  const auto q = evenlySpaced(path, 5);  // length 4: every 1.0
  ASSERT_EQ(q.size(), 5u);
  EXPECT_EQ(q[0], (Configuration{0, 0}));
  EXPECT_EQ(q[1], (Configuration{1, 0}));
  EXPECT_EQ(q[2], (Configuration{1, 1}));
  EXPECT_EQ(q[4], (Configuration{1, 3}));
}

}  // namespace
}  // namespace fdit::viz
