#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "fdit/common/rng.h"
#include "fdit/validity/box_motion.h"
#include "fdit/validity/box_world.h"
#include "fdit/validity/discrete_motion.h"

namespace fdit {
namespace {

// The plain definition: inside the bounds and inside no box on every axis.
bool bruteForceValid(const std::vector<double>& lo, const std::vector<double>& hi,
                     const std::vector<validity::Box>& boxes, const double* q) {
  for (std::size_t a = 0; a < lo.size(); ++a) {
    if (q[a] < lo[a] || q[a] > hi[a]) return false;
  }
  for (const validity::Box& b : boxes) {
    bool inside = true;
    for (std::size_t a = 0; a < lo.size(); ++a)
      inside = inside && q[a] >= b.lower[a] && q[a] <= b.upper[a];
    if (inside) return false;
  }
  return true;
}

TEST(BoxWorld, AgreesWithTheBruteForceDefinition) {
  StableRng rng(7);
  for (std::size_t n : {2u, 3u, 8u, 16u}) {
    const std::vector<double> lo(n, -1.0), hi(n, 2.0);
    std::vector<validity::Box> boxes;
    for (int b = 0; b < 25; ++b) {
      validity::Box box{lo, hi, "b"};
      // Some boxes constrain every axis, most only two or three (as the generators' do).
      const std::size_t constrained = (b % 5 == 0) ? n : std::min<std::size_t>(n, 2 + b % 2);
      for (std::size_t k = 0; k < constrained; ++k) {
        const std::size_t a = (b + 3 * k) % n;
        const double c = rng.uniform(-1.0, 2.0), w = rng.uniform(0.05, 0.4);
        box.lower[a] = c - w;
        box.upper[a] = c + w;
      }
      boxes.push_back(box);
    }
    const validity::BoxWorld world(lo, hi, boxes);
    std::vector<double> q(n);
    int agreeing = 0, free = 0;
    for (int i = 0; i < 20000; ++i) {
      for (auto& v : q) v = rng.uniform(-1.2, 2.2);
      const bool expected = bruteForceValid(lo, hi, boxes, q.data());
      agreeing += world.isValid(q.data()) == expected ? 1 : 0;
      free += expected ? 1 : 0;
    }
    EXPECT_EQ(agreeing, 20000) << "n = " << n;
    EXPECT_GT(free, 100) << "the test must see free states too";
    EXPECT_LT(free, 19900) << "and blocked ones";
  }
}

TEST(BoxWorld, BoxFacesAreInCollision) {
  const validity::BoxWorld w({0, 0}, {1, 1}, {validity::Box{{0.4, 0.4}, {0.6, 0.6}, "b"}});
  const double face[2] = {0.4, 0.5}, outside[2] = {0.3999999, 0.5}, out_of_bounds[2] = {1.01, 0.5};
  EXPECT_FALSE(w.isValid(face));
  EXPECT_TRUE(w.isValid(outside));
  EXPECT_FALSE(w.isValid(out_of_bounds));
  EXPECT_EQ(w.boxContaining(face), 0);
}

class CountingChecker final : public validity::StateChecker {
 public:
  explicit CountingChecker(const validity::StateChecker& inner) : inner_(inner) {}
  std::size_t dimension() const override { return inner_.dimension(); }
  bool isValid(const double* q) const override {
    ++calls;
    return inner_.isValid(q);
  }
  mutable int calls = 0;

 private:
  const validity::StateChecker& inner_;
};

TEST(DiscreteMotionChecker, TestsEveryStateOfAFreeSegmentOnce) {
  const validity::BoxWorld w({0, 0}, {1, 1}, {});
  CountingChecker counting(w);
  const validity::DiscreteMotionChecker m(counting, 0.01);
  const double a[2] = {0.1, 0.1}, b[2] = {0.9, 0.7};  // length 1.0: 100 segments
  std::uint64_t checks = 0;
  EXPECT_TRUE(m.isValid(a, b, &checks));
  EXPECT_EQ(m.segments(a, b, 2), 100u);
  EXPECT_EQ(checks, 100u);  // 99 interior states and b
  EXPECT_EQ(counting.calls, 100);
}

TEST(DiscreteMotionChecker, FindsAWallThinnerThanTheSegmentButWiderThanTheResolution) {
  const validity::BoxWorld w({0, 0}, {1, 1}, {validity::Box{{0.5, 0.0}, {0.502, 1.0}, "thin"}});
  const double a[2] = {0.1, 0.5}, b[2] = {0.9, 0.5};
  EXPECT_FALSE(validity::DiscreteMotionChecker(w, 0.001).isValid(a, b, nullptr));
  // At a resolution coarser than the wall the discrete check can step over it: that is why the
  // scene's resolution must be below the thinnest feature.
  const double c[2] = {0.0, 0.5}, d[2] = {0.9, 0.5};
  EXPECT_TRUE(validity::DiscreteMotionChecker(w, 0.5).isValid(c, d, nullptr));
  // The exact checker never does.
  EXPECT_FALSE(validity::BoxMotionChecker(w, 0.5).isValid(c, d, nullptr));
}

TEST(DiscreteMotionChecker, RejectsABlockedSegmentAfterFewChecks) {
  const validity::BoxWorld w({0, 0}, {1, 1}, {validity::Box{{0.45, 0.0}, {0.55, 1.0}, "wall"}});
  const double a[2] = {0.0, 0.5}, b[2] = {1.0, 0.5};
  std::uint64_t checks = 0;
  EXPECT_FALSE(validity::DiscreteMotionChecker(w, 0.001).isValid(a, b, &checks));
  EXPECT_LE(checks, 3u);  // b, then the midpoint is in the wall
}

// Length of the part of segment a->b inside the closed box (slab method); 0 when it misses.
double chordInBox(const double* a, const double* b, const validity::Box& box) {
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 2; ++k) {
    const double d = b[k] - a[k];
    if (d == 0) {
      if (a[k] < box.lower[k] || a[k] > box.upper[k]) return 0;
      continue;
    }
    double lo = (box.lower[k] - a[k]) / d, hi = (box.upper[k] - a[k]) / d;
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
  return t1 > t0 ? (t1 - t0) * std::hypot(b[0] - a[0], b[1] - a[1]) : 0;
}

TEST(DiscreteMotionChecker, AgreesWithExactSegmentBoxIntersection) {
  StableRng rng(11);
  std::vector<validity::Box> boxes;
  for (int i = 0; i < 30; ++i) {
    const double x = rng.uniform01(), y = rng.uniform01(), s = rng.uniform(0.02, 0.1);
    boxes.push_back(validity::Box{{x, y}, {x + s, y + s}, "b"});
  }
  const validity::BoxWorld w({0, 0}, {2, 2}, boxes);
  const double resolution = 0.002;
  const validity::DiscreteMotionChecker m(w, resolution);
  const validity::BoxMotionChecker exact(w, resolution);
  int blocked = 0;
  for (int i = 0; i < 3000; ++i) {
    double a[2] = {rng.uniform01(), rng.uniform01()}, b[2] = {rng.uniform01(), rng.uniform01()};
    if (!w.isValid(a)) continue;
    double longest = 0;
    for (const validity::Box& box : boxes) longest = std::max(longest, chordInBox(a, b, box));
    const bool valid = m.isValid(a, b, nullptr);
    // A free segment always passes; a passed one can only have clipped a box by less than a step.
    if (longest == 0) {
      EXPECT_TRUE(valid);
    }
    if (valid) {
      EXPECT_LT(longest, resolution * 1.0000001);
    }
    if (longest > resolution) {
      EXPECT_FALSE(valid);
    }
    EXPECT_EQ(exact.isValid(a, b, nullptr), longest == 0 && w.isValid(b));
    blocked += valid ? 0 : 1;
  }
  EXPECT_GT(blocked, 100);
}

TEST(BoxMotionChecker, SegmentsTouchingAFaceOrCornerAreBlocked) {
  // Binary-exact numbers, so "touching" is exact too.
  const validity::BoxWorld w({0, 0}, {1, 1}, {validity::Box{{0.25, 0.25}, {0.75, 0.75}, "b"}});
  const validity::BoxMotionChecker m(w, 0.001);
  const double a[2] = {0.125, 0.25}, b[2] = {0.875, 0.25};   // along the lower face
  const double c[2] = {0.0, 0.5}, d[2] = {0.5, 1.0};         // through the corner (0.25, 0.75) only
  const double e[2] = {0.0, 0.5 + 1e-9}, f[2] = {0.5, 1.0};  // passes just outside it
  EXPECT_FALSE(m.isValid(a, b, nullptr));
  EXPECT_FALSE(m.isValid(c, d, nullptr));
  EXPECT_TRUE(m.isValid(e, f, nullptr));
  // Axis-parallel segments beside the box.
  const double g[2] = {0.2, 0.1}, h[2] = {0.2, 0.9};
  EXPECT_TRUE(m.isValid(g, h, nullptr));
}

TEST(BoxMotionChecker, HighDimensionalBoxesOnlyConstrainTheirAxes) {
  std::vector<double> lo(16, 0.0), hi(16, 1.0);
  validity::Box wall{lo, hi, "wall"};
  wall.lower[0] = 0.45;
  wall.upper[0] = 0.55;
  wall.upper[1] = 0.5;  // open above x1 = 0.5
  const validity::BoxWorld w(lo, hi, {wall});
  const validity::BoxMotionChecker m(w, 0.001);
  std::vector<double> a(16, 0.3), b(16, 0.7);
  a[1] = b[1] = 0.6;
  EXPECT_TRUE(m.isValid(a.data(), b.data(), nullptr));
  b[1] = 0.4;  // crosses x0 = 0.5 at x1 = 0.5 exactly: touches the box's top face
  EXPECT_FALSE(m.isValid(a.data(), b.data(), nullptr));
}

// A run's time limit bounds one motion check too (issue 12): past its deadline a check reports
// the motion invalid, as it was not shown free; before it, the deadline changes nothing.
TEST(DiscreteMotionChecker, GivesUpOnceItsDeadlinePasses) {
  const validity::BoxWorld w({0, 0}, {1, 1}, {});
  CountingChecker counting(w);
  validity::DiscreteMotionChecker m(counting, 1e-6);
  auto deadline = std::make_shared<validity::Deadline>();
  m.watch(deadline);
  const double a[2] = {0.0, 0.0}, b[2] = {1.0, 1.0};  // 1.4 million states
  std::uint64_t checks = 0;
  deadline->set(validity::Deadline::Clock::now() + std::chrono::hours(1));
  EXPECT_TRUE(m.isValid(a, b, &checks));
  EXPECT_EQ(checks, m.segments(a, b, 2));
  deadline->set(validity::Deadline::Clock::now());
  checks = 0;
  EXPECT_FALSE(m.isValid(a, b, &checks));
  EXPECT_LE(checks, 257u);  // the clock is read every 256 states
  deadline->clear();
  EXPECT_TRUE(m.isValid(a, b, nullptr));
}

}  // namespace
}  // namespace fdit
