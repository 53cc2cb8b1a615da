#include <gtest/gtest.h>

#include "fdit/common/rng.h"
#include "fdit/scene/generators.h"
#include "fdit/validity/box_world.h"

namespace fdit {
namespace {

bool freeAt(const validity::BoxWorld& w, std::vector<double> q) {
  return w.isValid(q.data());
}

std::vector<double> at(std::size_t n, double x0, double x1) {
  std::vector<double> q(n, 0.5);
  q[0] = x0;
  q[1] = x1;
  return q;
}

TEST(DividingWalls, HasThePdtGeometry) {
  for (std::size_t n : {2u, 4u, 16u}) {
    const validity::BoxWorld w(std::vector<double>(n, 0.0), std::vector<double>(n, 1.0),
                               scene::dividingWalls(n));
    // Inside each wall, away from every gap.
    EXPECT_FALSE(freeAt(w, at(n, 0.25, 0.05)));
    EXPECT_FALSE(freeAt(w, at(n, 0.5, 0.95)));
    EXPECT_FALSE(freeAt(w, at(n, 0.75, 0.5)));
    // Wall faces: thickness 0.05, 0.10, 0.05.
    EXPECT_FALSE(freeAt(w, at(n, 0.2251, 0.05)));
    EXPECT_TRUE(freeAt(w, at(n, 0.2249, 0.05)));
    EXPECT_FALSE(freeAt(w, at(n, 0.4501, 0.05)));
    EXPECT_TRUE(freeAt(w, at(n, 0.4499, 0.05)));
    EXPECT_FALSE(freeAt(w, at(n, 0.7749, 0.05)));
    EXPECT_TRUE(freeAt(w, at(n, 0.7751, 0.05)));
    // Gaps centred at i/7 with widths 0.05, 0.03, 0.01, 0.01, 0.03, 0.05, through all walls.
    const double widths[6] = {0.05, 0.03, 0.01, 0.01, 0.03, 0.05};
    for (int i = 1; i <= 6; ++i) {
      const double c = i / 7.0, h = widths[i - 1] / 2;
      for (double x0 : {0.25, 0.5, 0.75}) {
        EXPECT_TRUE(freeAt(w, at(n, x0, c))) << "gap " << i << " wall " << x0;
        EXPECT_TRUE(freeAt(w, at(n, x0, c + 0.99 * h)));
        EXPECT_FALSE(freeAt(w, at(n, x0, c + 1.01 * h)));
        EXPECT_FALSE(freeAt(w, at(n, x0, c - 1.01 * h)));
      }
    }
    // Between the walls everything is free, whatever the other coordinates.
    auto q = at(n, 0.6, 0.33);
    for (std::size_t a = 2; a < n; ++a) q[a] = 0.01 * a;
    EXPECT_TRUE(freeAt(w, q));
    EXPECT_TRUE(freeAt(w, at(n, 0.1, 0.5)));
    EXPECT_TRUE(freeAt(w, at(n, 0.9, 0.5)));
  }
}

TEST(RandomRectangles, IsDeterministicForASeedAndDiffersAcrossSeeds) {
  scene::RandomRectanglesParams p;
  p.dimension = 8;
  const std::vector<double> start(8, 0.4), goal(8, 0.9);
  p.seed = 3;
  const auto a = scene::randomRectangles(p, start, goal);
  const auto b = scene::randomRectangles(p, start, goal);
  p.seed = 4;
  const auto c = scene::randomRectangles(p, start, goal);
  ASSERT_EQ(a.size(), 35u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].lower, b[i].lower);
    EXPECT_EQ(a[i].upper, b[i].upper);
  }
  EXPECT_NE(a[0].lower, c[0].lower);
}

TEST(RandomRectangles, BoxesHaveThePapersShapeAndAvoidStartAndGoal) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    scene::RandomRectanglesParams p;
    p.dimension = 4;
    p.seed = seed;
    const std::vector<double> start(4, 0.4), goal(4, 0.9);
    const auto boxes = scene::randomRectangles(p, start, goal);
    ASSERT_EQ(boxes.size(), 35u);
    for (const validity::Box& b : boxes) {
      for (int a = 0; a < 2; ++a) {
        const double side = b.upper[a] - b.lower[a];
        // Clipping at the cube's faces can only shorten a side.
        EXPECT_LE(side, 0.2 + 1e-12);
        if (b.lower[a] > 0 && b.upper[a] < 1) {
          EXPECT_GE(side, 0.1 - 1e-12);
        }
      }
      for (std::size_t a = 2; a < 4; ++a) {
        EXPECT_EQ(b.lower[a], 0.0);
        EXPECT_EQ(b.upper[a], 1.0);
      }
    }
    const validity::BoxWorld w(std::vector<double>(4, 0.0), std::vector<double>(4, 1.0), boxes);
    EXPECT_TRUE(w.isValid(start.data()));
    EXPECT_TRUE(w.isValid(goal.data()));
    EXPECT_TRUE(scene::connectedInPlane(boxes, start, goal));
  }
}

TEST(RandomRectangles, MostInstancesBlockTheStraightLine) {
  // The paper's costs rule out a free straight start-goal line; count how often it is blocked.
  int blocked = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    scene::RandomRectanglesParams p;
    p.dimension = 16;
    p.seed = seed;
    const std::vector<double> start(16, 0.4), goal(16, 0.9);
    const validity::BoxWorld w(std::vector<double>(16, 0.0), std::vector<double>(16, 1.0),
                               scene::randomRectangles(p, start, goal));
    bool hit = false;
    std::vector<double> q(16);
    for (int i = 0; i <= 1000 && !hit; ++i) {
      for (auto& v : q) v = 0.4 + 0.5 * i / 1000.0;
      hit = !w.isValid(q.data());
    }
    blocked += hit ? 1 : 0;
  }
  EXPECT_GE(blocked, 8);
}

TEST(ConnectedInPlane, SeesAWallThatCutsTheSquare) {
  const std::vector<double> s{0.1, 0.5}, g{0.9, 0.5};
  validity::Box wall{{0.45, 0.0}, {0.55, 1.0}, "wall"};
  EXPECT_FALSE(scene::connectedInPlane({wall}, s, g));
  wall.upper[1] = 0.9;
  EXPECT_TRUE(scene::connectedInPlane({wall}, s, g));
}

TEST(Corridor, LeavesOneCorridorThroughTheWalls) {
  const validity::BoxWorld w({0, 0}, {1, 1}, scene::corridorWalls({0.35, 0.65, 0.5, 0.1}));
  EXPECT_TRUE(freeAt(w, {0.5, 0.5}));
  EXPECT_TRUE(freeAt(w, {0.5, 0.549}));
  EXPECT_FALSE(freeAt(w, {0.5, 0.551}));
  EXPECT_FALSE(freeAt(w, {0.5, 0.449}));
  EXPECT_FALSE(freeAt(w, {0.36, 0.1}));
  EXPECT_TRUE(freeAt(w, {0.34, 0.1}));
  EXPECT_TRUE(freeAt(w, {0.66, 0.9}));
}

}  // namespace
}  // namespace fdit
