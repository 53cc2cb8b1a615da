// The inspector's concave fills: convexity and winding as ImGui needs them, and ear clipping
// that covers a polygon exactly (an arrow, the goal's star) with n - 2 triangles.

#include <gtest/gtest.h>

#include <cmath>

#include "fdit/viz/inspector/polygon_fill.h"
#include "fdit/viz/slice/canvas.h"

namespace fdit::viz {
namespace {

double triangleArea(const std::vector<Vec2>& p, const std::array<int, 3>& t) {
  const Vec2 a = p[static_cast<std::size_t>(t[0])], b = p[static_cast<std::size_t>(t[1])],
             c = p[static_cast<std::size_t>(t[2])];
  return std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2;
}

double coveredArea(const std::vector<Vec2>& p) {
  double sum = 0;
  for (const auto& t : triangulate(p)) sum += triangleArea(p, t);
  return sum;
}

// Whether q is inside triangle t of p (or on its edge).
bool inside(const std::vector<Vec2>& p, const std::array<int, 3>& t, Vec2 q) {
  auto side = [](Vec2 a, Vec2 b, Vec2 c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  const Vec2 a = p[static_cast<std::size_t>(t[0])], b = p[static_cast<std::size_t>(t[1])],
             c = p[static_cast<std::size_t>(t[2])];
  const double d1 = side(a, b, q), d2 = side(b, c, q), d3 = side(c, a, q);
  return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

bool covered(const std::vector<Vec2>& p, Vec2 q) {
  for (const auto& t : triangulate(p)) {
    if (inside(p, t, q)) return true;
  }
  return false;
}

TEST(PolygonFill, SquaresAreConvexAndTheirWindingHasASign) {
  const std::vector<Vec2> clockwise_on_page{{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // y points down
  EXPECT_TRUE(isConvex(clockwise_on_page));
  EXPECT_DOUBLE_EQ(signedArea2(clockwise_on_page), 2);
  const std::vector<Vec2> other_way(clockwise_on_page.rbegin(), clockwise_on_page.rend());
  EXPECT_DOUBLE_EQ(signedArea2(other_way), -2);
}

TEST(PolygonFill, AnArrowIsConcaveAndItsTrianglesCoverItExactly) {
  const std::vector<Vec2> arrow = arrowOutline({10, 50}, {90, 50}, {{0, 0, 0}, 4, 20, 16});
  ASSERT_EQ(arrow.size(), 7u);
  EXPECT_FALSE(isConvex(arrow));
  EXPECT_EQ(triangulate(arrow).size(), 5u);
  // Shaft 60 x 4 plus a head of base 16 and length 20.
  EXPECT_NEAR(coveredArea(arrow), 60 * 4 + 16 * 20 / 2.0, 1e-9);
  EXPECT_NEAR(coveredArea(arrow), std::abs(signedArea2(arrow)) / 2, 1e-9);
  EXPECT_TRUE(covered(arrow, {30, 50}));   // on the shaft
  EXPECT_TRUE(covered(arrow, {80, 50}));   // in the head
  EXPECT_FALSE(covered(arrow, {30, 56}));  // beside the shaft, under the head's barbs
}

TEST(PolygonFill, AStarIsCoveredWhicheverWayItIsWound) {
  std::vector<Vec2> star;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 == 0 ? 10 : 4, a = M_PI * i / 5;
    star.push_back({r * std::sin(a), -r * std::cos(a)});
  }
  const double area = std::abs(signedArea2(star)) / 2;
  EXPECT_FALSE(isConvex(star));
  EXPECT_EQ(triangulate(star).size(), 8u);
  EXPECT_NEAR(coveredArea(star), area, 1e-9);
  std::vector<Vec2> reversed(star.rbegin(), star.rend());
  EXPECT_NEAR(coveredArea(reversed), area, 1e-9);
  EXPECT_TRUE(covered(star, {0, 0}));
  EXPECT_TRUE(covered(star, {0, -8}));   // in the top point
  EXPECT_FALSE(covered(star, {5, -6}));  // between two points
}

TEST(PolygonFill, DegenerateInputGivesNoTrianglesOrDropsCollinearCorners) {
  EXPECT_TRUE(triangulate({{0, 0}, {1, 1}}).empty());
  // A square with a corner in the middle of one side: the flat corner adds no triangle.
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_NEAR(coveredArea(square), 4, 1e-12);
  EXPECT_LE(triangulate(square).size(), 3u);
}

}  // namespace
}  // namespace fdit::viz
