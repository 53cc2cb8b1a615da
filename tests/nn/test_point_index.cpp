#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "brute_force.h"
#include "fdit/common/rng.h"
#include "fdit/force/search_shape.h"
#include "fdit/nn/point_index.h"

namespace fdit::nn {
namespace {

using testing::BruteForce;

}  // namespace

// gtest prints test parameters with this.
void PrintTo(Structure structure, std::ostream* os) {
  *os << structureName(structure);
}

namespace {

::testing::AssertionResult sameResults(const std::vector<Neighbour>& fast,
                                       const std::vector<Neighbour>& expected) {
  if (fast.size() != expected.size()) {
    return ::testing::AssertionFailure()
           << fast.size() << " results, brute force has " << expected.size();
  }
  for (std::size_t i = 0; i < fast.size(); ++i) {
    if (fast[i].id != expected[i].id || fast[i].squared_distance != expected[i].squared_distance) {
      return ::testing::AssertionFailure()
             << "result " << i << ": id " << fast[i].id << " d2 " << fast[i].squared_distance
             << ", brute force: id " << expected[i].id << " d2 " << expected[i].squared_distance;
    }
  }
  return ::testing::AssertionSuccess();
}

// Uniform points mixed with points on a coarse lattice ({0, 1/2, 1} per axis), which makes
// exact distance ties common under every metric.
std::vector<double> randomPoint(StableRng& rng, std::size_t n) {
  std::vector<double> x(n);
  const bool lattice = rng.uniform01() < 0.4;
  for (auto& c : x) c = lattice ? 0.5 * static_cast<double>(rng.next() % 3) : rng.uniform01();
  return x;
}

// The metrics a planner builds: the ball, v from a random force with v_min 0.1, a strongly
// elongated v, oriented spheroids (long, and flattened with along < across), and the planar
// arm's distance with unit or random link weights (scanned, never pruned).
Metric randomMetric(StableRng& rng, std::size_t n, std::string& label) {
  std::vector<double> v(n);
  switch (rng.next() % 6) {
    case 0:
      label = "euclidean";
      return Metric::euclidean(n);
    case 1: {
      std::vector<double> force(n);
      for (auto& f : force) f = rng.uniform(-1, 1);
      force::axisScales(force.data(), n, 0.1, v.data());
      label = "axis-weighted (force, v_min 0.1)";
      return Metric::axisWeighted(v.data(), n);
    }
    case 2: {
      for (auto& c : v) c = std::pow(10.0, rng.uniform(-2, 2));
      label = "axis-weighted (v in [0.01, 100])";
      return Metric::axisWeighted(v.data(), n);
    }
    case 5: {
      const bool unit = rng.uniform01() < 0.5;
      for (auto& c : v) c = std::pow(10.0, rng.uniform(-2, 2));
      label = unit ? "planar arm" : "planar arm (weights in [0.01, 100])";
      return Metric::planarArm(unit ? nullptr : v.data(), n);
    }
    default: {
      for (auto& c : v) c = rng.uniform(-1, 1);
      const double ratio = std::pow(10.0, rng.uniform(0, 1.5));
      const bool flat = rng.uniform01() < 0.3;
      label = flat ? "oriented (flattened)" : "oriented (elongated)";
      return flat ? Metric::oriented(v.data(), n, 1 / ratio, 1)
                  : Metric::oriented(v.data(), n, ratio, 1);
    }
  }
}

class IndexAgreesWithBruteForce
    : public ::testing::TestWithParam<std::tuple<std::size_t, Structure>> {};

// Interleaved batch adds, single adds and removes, and after each round exact k-NN and
// radius queries, with and without exclusion, compared with the brute-force scan.
TEST_P(IndexAgreesWithBruteForce, UnderInterleavedAddsAndRemoves) {
  // Plain variables, not a structured binding: C++17 lambdas cannot capture those (clang refuses).
  const std::size_t n = std::get<0>(GetParam());
  const Structure structure = std::get<1>(GetParam());
  StableRng rng(1000 + n * 7 + static_cast<std::uint64_t>(structure));
  PointIndex index(n, structure);
  BruteForce reference;
  Id next_id = 0;
  std::vector<Id> live;
  std::vector<Neighbour> out;
  std::size_t queries = 0;

  auto addBatch = [&](std::size_t count) {
    std::vector<Id> ids;
    std::vector<double> coords;
    for (std::size_t p = 0; p < count; ++p) {
      std::vector<double> x = randomPoint(rng, n);
      if (!live.empty() && rng.uniform01() < 0.05) {  // an exact duplicate of a live point
        x = reference.points().at(live[rng.next() % live.size()]);
      }
      const Id id = next_id;
      next_id += 1 + static_cast<Id>(rng.next() % 3);  // ids with gaps, as with two indices
      ids.push_back(id);
      coords.insert(coords.end(), x.begin(), x.end());
      reference.add(id, x);
      live.push_back(id);
    }
    index.add(ids.data(), coords.data(), count);
  };

  addBatch(300);
  for (int round = 0; round < 8; ++round) {
    addBatch(200);
    // Every third round, a tree over this batch: the singles below then sit in the tail and
    // the removals leave dead lanes in the tree, all three at once.
    if (round % 3 == 1) index.rebuild();
    for (int single = 0; single < 3; ++single) {
      const std::vector<double> x = randomPoint(rng, n);
      index.add(next_id, x.data());
      reference.add(next_id, x);
      live.push_back(next_id++);
    }
    const double remove_share = round % 2 == 0 ? 0.03 : 0.2;
    for (std::size_t r = 0; r < static_cast<std::size_t>(remove_share * live.size()); ++r) {
      const std::size_t at = rng.next() % live.size();
      index.remove(live[at]);
      reference.remove(live[at]);
      live[at] = live.back();
      live.pop_back();
    }
    ASSERT_EQ(index.size(), reference.size());

    for (int query = 0; query < 60; ++query, ++queries) {
      std::string label;
      const Metric metric = randomMetric(rng, n, label);
      std::vector<double> q;
      Id exclude = kNoId;
      if (rng.uniform01() < 0.5) {  // at a live point, leaving it out, as the planner does
        exclude = live[rng.next() % live.size()];
        q = reference.points().at(exclude);
      } else {
        q = randomPoint(rng, n);
      }
      const std::size_t size = reference.size();
      const std::size_t ks[] = {1, 2, 5, 20, 64, size - 1, size, size + 10};
      const std::size_t k = ks[rng.next() % 8];
      SCOPED_TRACE("round " + std::to_string(round) + ", query " + std::to_string(query) + ", " +
                   label + ", k " + std::to_string(k) + ", exclude " + std::to_string(exclude));

      index.nearest(q.data(), k, metric, out, exclude);
      const std::vector<Neighbour> expected = reference.nearest(q.data(), k, metric, exclude);
      ASSERT_TRUE(sameResults(out, expected));

      // A radius at exactly the k-th distance puts ties right on the boundary.
      const double radius =
          rng.uniform01() < 0.5 && !expected.empty()
              ? expected[std::min<std::size_t>(expected.size(), 20) - 1].distance()
              : rng.uniform(0, 0.6);
      index.withinRadius(q.data(), radius, metric, out, exclude);
      ASSERT_TRUE(sameResults(out, reference.withinRadius(q.data(), radius, metric, exclude)));
    }
  }
  EXPECT_EQ(queries, 480u);
}

std::string scenarioName(const ::testing::TestParamInfo<std::tuple<std::size_t, Structure>>& info) {
  std::string s = structureName(std::get<1>(info.param));
  std::replace(s.begin(), s.end(), '-', '_');
  return "R" + std::to_string(std::get<0>(info.param)) + "_" + s;
}

INSTANTIATE_TEST_SUITE_P(Dimensions, IndexAgreesWithBruteForce,
                         ::testing::Combine(::testing::Values<std::size_t>(2, 4, 8, 16),
                                            ::testing::Values(Structure::kKdTree, Structure::kScan,
                                                              Structure::kAuto)),
                         scenarioName);

// A larger set, so the k-d tree is deep, with the elongated metrics the refinement loop makes.
TEST(PointIndex, DeepTreeAgreesWithBruteForce) {
  for (const std::size_t n : {2u, 4u, 8u}) {
    StableRng rng(77 + n);
    PointIndex index(n, Structure::kKdTree);
    BruteForce reference;
    for (Id id = 0; id < 20000; ++id) {
      const std::vector<double> x = randomPoint(rng, n);
      index.add(id, x.data());
      reference.add(id, x);
    }
    std::vector<Neighbour> out;
    for (int query = 0; query < 150; ++query) {
      std::string label;
      const Metric metric = randomMetric(rng, n, label);
      const std::vector<double> q = randomPoint(rng, n);
      const std::size_t k = 1 + rng.next() % 40;
      SCOPED_TRACE("R" + std::to_string(n) + " query " + std::to_string(query) + " " + label);
      index.nearest(q.data(), k, metric, out);
      ASSERT_TRUE(sameResults(out, reference.nearest(q.data(), k, metric)));
    }
  }
}

// Shapes far beyond what the planner builds, where rounding in the pruning bounds would show:
// spheroids 1000 times longer (or flatter) than wide, axis scales spanning 1e-4..1e4.
TEST(PointIndex, ExtremeShapesStayExact) {
  for (const std::size_t n : {2u, 4u, 8u}) {
    StableRng rng(300 + n);
    PointIndex index(n, Structure::kKdTree);
    BruteForce reference;
    for (Id id = 0; id < 5000; ++id) {
      const std::vector<double> x = randomPoint(rng, n);
      index.add(id, x.data());
      reference.add(id, x);
    }
    std::vector<Neighbour> out;
    std::vector<double> shape(n);
    for (int query = 0; query < 200; ++query) {
      for (auto& c : shape) c = rng.uniform(-1, 1);
      if (query % 4 == 0) shape.assign(n, 0.0), shape[query % n] = 1;  // on a lattice axis
      Metric metric = Metric::euclidean(n);
      switch (query % 3) {
        case 0:
          metric = Metric::oriented(shape.data(), n, 1000, 1);
          break;
        case 1:
          metric = Metric::oriented(shape.data(), n, 1, 1000);
          break;
        default:
          for (auto& c : shape) c = std::pow(10.0, rng.uniform(-4, 4));
          metric = Metric::axisWeighted(shape.data(), n);
      }
      const std::vector<double> q = randomPoint(rng, n);
      const std::size_t k = 1 + rng.next() % 30;
      SCOPED_TRACE("R" + std::to_string(n) + " query " + std::to_string(query));
      index.nearest(q.data(), k, metric, out);
      ASSERT_TRUE(sameResults(out, reference.nearest(q.data(), k, metric)));
      const double radius = out.back().distance();
      index.withinRadius(q.data(), radius, metric, out);
      ASSERT_TRUE(sameResults(out, reference.withinRadius(q.data(), radius, metric)));
    }
  }
}

// The planner keeps valid and invalid samples in two indices; the k nearest of all samples
// are the merge of both answers.
TEST(PointIndex, MergedAnswersOfTwoIndicesEqualOneIndex) {
  StableRng rng(8);
  PointIndex valid(4), invalid(4), all(4);
  for (Id id = 0; id < 3000; ++id) {
    const std::vector<double> x = randomPoint(rng, 4);
    (rng.uniform01() < 0.3 ? invalid : valid).add(id, x.data());
    all.add(id, x.data());
  }
  std::vector<Neighbour> a, b, merged, expected;
  for (int query = 0; query < 200; ++query) {
    std::string label;
    const Metric metric = randomMetric(rng, 4, label);
    const std::vector<double> q = randomPoint(rng, 4);
    const std::size_t k = 1 + rng.next() % 40;
    valid.nearest(q.data(), k, metric, a);
    invalid.nearest(q.data(), k, metric, b);
    mergeNearest(a, b, k, merged);
    all.nearest(q.data(), k, metric, expected);
    ASSERT_TRUE(sameResults(merged, expected)) << label;
  }
}

// A bound known to hold k points changes nothing: the refinement loop passes the k-th
// distance of the previous step's set under the new metric, and the invalid samples' query
// the k-th valid one. Exactly at the bound (lattice ties) and a hair below it too: then the
// answer is the brute-force answer cut at the bound. R^16 is scanned, R^4 in the k-d tree.
TEST(PointIndex, BoundedQueriesEqualTheUnboundedOnesCutAtTheBound) {
  for (const std::size_t n : {4u, 16u}) {
    for (const Structure structure : {Structure::kKdTree, Structure::kScan}) {
      StableRng rng(500 + n);
      PointIndex index(n, structure);
      BruteForce reference;
      for (Id id = 0; id < 3000; ++id) {
        const std::vector<double> x = randomPoint(rng, n);
        index.add(id, x.data());
        reference.add(id, x);
      }
      std::vector<Neighbour> out;
      for (int query = 0; query < 150; ++query) {
        std::string label;
        const Metric metric = randomMetric(rng, n, label);
        const std::vector<double> q = randomPoint(rng, n);
        const std::size_t k = 1 + rng.next() % 40;
        const Id exclude = static_cast<Id>(rng.next() % 3000);
        SCOPED_TRACE("R" + std::to_string(n) + " " + structureName(structure) + " query " +
                     std::to_string(query) + " " + label);
        const std::vector<Neighbour> expected = reference.nearest(q.data(), k, metric, exclude);
        // A bound from k points of the set other than the nearest: at or above the k-th.
        const double wide = expected.back().squared_distance * (1 + rng.uniform01());
        for (const double bound : {expected.back().squared_distance, wide}) {
          index.nearest(q.data(), k, metric, out, exclude, bound);
          ASSERT_TRUE(sameResults(out, expected));
        }
        const double below = std::nextafter(expected.back().squared_distance, 0.0);
        std::vector<Neighbour> cut = expected;
        cut.erase(std::find_if(cut.begin(), cut.end(),
                               [&](const Neighbour& m) { return m.squared_distance > below; }),
                  cut.end());
        index.nearest(q.data(), k, metric, out, exclude, below);
        ASSERT_TRUE(sameResults(out, cut));
      }
    }
  }
}

// Above R^12 an unbounded k-NN runs the float pass once it holds k points. Far from the origin
// (coordinates near 1e4, spread 1e-3) a float copy is off by about as much as two points differ,
// so a threshold without the rounding allowance would rule true neighbours out; near-duplicate
// clusters and lattice ties put many points right at the k-th distance.
TEST(PointIndex, UnboundedHighDimensionalQueriesStayExactFarFromTheOrigin) {
  for (const std::size_t n : {13u, 16u, 24u}) {
    for (const Structure structure : {Structure::kAuto, Structure::kScan}) {
      StableRng rng(900 + n);
      PointIndex index(n, structure);
      BruteForce reference;
      std::vector<double> centre(n);
      for (auto& c : centre) c = 1e4 + rng.uniform(-1, 1);
      for (Id id = 0; id < 2500; ++id) {
        std::vector<double> x = randomPoint(rng, n);
        for (std::size_t i = 0; i < n; ++i) x[i] = centre[i] + 1e-3 * x[i];
        index.add(id, x.data());
        reference.add(id, x);
        if (id == 1200) index.rebuild();  // a tree and a tail
      }
      std::vector<Neighbour> out;
      for (int query = 0; query < 120; ++query) {
        std::string label;
        const Metric metric = randomMetric(rng, n, label);
        std::vector<double> q = randomPoint(rng, n);
        for (std::size_t i = 0; i < n; ++i) q[i] = centre[i] + 1e-3 * q[i];
        const std::size_t k = 1 + rng.next() % 40;
        SCOPED_TRACE("R" + std::to_string(n) + " " + structureName(structure) + " query " +
                     std::to_string(query) + " " + label);
        index.nearest(q.data(), k, metric, out);
        ASSERT_TRUE(sameResults(out, reference.nearest(q.data(), k, metric)));
      }
    }
  }
}

TEST(PointIndex, CoincidentPointsAreOrderedById) {
  for (const Structure structure : {Structure::kKdTree, Structure::kScan}) {
    PointIndex index(3, structure);
    const double x[] = {0.25, 0.5, 0.75};
    for (Id id = 500; id > 0; --id) index.add(id, x);  // 500 copies, added in reverse id order
    std::vector<Neighbour> out;
    index.nearest(x, 10, Metric::euclidean(3), out, 3);
    ASSERT_EQ(out.size(), 10u);
    const Id expected[] = {1, 2, 4, 5, 6, 7, 8, 9, 10, 11};
    for (std::size_t i = 0; i < 10; ++i) {
      EXPECT_EQ(out[i].id, expected[i]);
      EXPECT_EQ(out[i].squared_distance, 0.0);
    }
  }
}

TEST(PointIndex, HandComputedNeighboursIn2D) {
  PointIndex index(2);
  const double points[][2] = {{0, 0}, {1, 0}, {0, 2}, {3, 0}, {-1, -1}};
  for (Id id = 0; id < 5; ++id) index.add(id, points[id]);
  const double q[] = {0, 0};
  std::vector<Neighbour> out;
  index.nearest(q, 3, Metric::euclidean(2), out, 0);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].id, 1u);  // d^2 1
  EXPECT_EQ(out[1].id, 4u);  // d^2 2
  EXPECT_EQ(out[2].id, 2u);  // d^2 4
  EXPECT_EQ(out[1].squared_distance, 2.0);
  // v = (4, 1/4): x is cheap, y dear. d^2 = (x/4)^2 + (4y)^2:
  // (1,0) 1/16, (3,0) 9/16, (-1,-1) 1/16 + 16, (0,2) 64.
  const double v[] = {4, 0.25};
  index.nearest(q, 4, Metric::axisWeighted(v, 2), out, 0);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].id, 1u);
  EXPECT_EQ(out[1].id, 3u);
  EXPECT_EQ(out[2].id, 4u);
  EXPECT_EQ(out[3].id, 2u);
  EXPECT_DOUBLE_EQ(out[1].squared_distance, 9.0 / 16.0);
  index.withinRadius(q, 0.75, Metric::axisWeighted(v, 2), out);  // r^2 = 9/16: boundary kept
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].id, 0u);
  EXPECT_EQ(out[2].id, 3u);
}

TEST(PointIndex, QueriesReuseTheCallersBuffer) {
  PointIndex index(4);
  StableRng rng(5);
  for (Id id = 0; id < 5000; ++id) {
    const std::vector<double> x = randomPoint(rng, 4);
    index.add(id, x.data());
  }
  std::vector<Neighbour> out;
  const double q[] = {0.5, 0.5, 0.5, 0.5};
  index.nearest(q, 20, Metric::euclidean(4), out);
  const Neighbour* data = out.data();
  for (int i = 0; i < 100; ++i) {
    const double qi[] = {rng.uniform01(), rng.uniform01(), rng.uniform01(), rng.uniform01()};
    index.nearest(qi, 20, Metric::euclidean(4), out);
    ASSERT_EQ(out.data(), data);
  }
}

TEST(PointIndex, EmptyAndDegenerateQueries) {
  PointIndex index(2);
  std::vector<Neighbour> out = {{7, 1.0}};
  const double q[] = {0, 0};
  index.nearest(q, 5, Metric::euclidean(2), out);
  EXPECT_TRUE(out.empty());
  index.add(1, q);
  index.nearest(q, 0, Metric::euclidean(2), out);
  EXPECT_TRUE(out.empty());
  index.nearest(q, 5, Metric::euclidean(2), out, 1);
  EXPECT_TRUE(out.empty());
  index.withinRadius(q, std::numeric_limits<double>::infinity(), Metric::euclidean(2), out);
  EXPECT_EQ(out.size(), 1u);
}

TEST(PointIndex, RejectsBadUse) {
  PointIndex index(2);
  const double x[] = {0, 1};
  const double nan[] = {0, std::nan("")};
  index.add(3, x);
  EXPECT_THROW(index.add(3, x), std::invalid_argument);
  EXPECT_THROW(index.add(kNoId, x), std::invalid_argument);
  EXPECT_THROW(index.add(4, nan), std::invalid_argument);
  EXPECT_THROW(index.remove(4), std::invalid_argument);
  double c[2];
  EXPECT_THROW(index.coordinates(4, c), std::invalid_argument);
  std::vector<Neighbour> out;
  EXPECT_THROW(index.nearest(x, 1, Metric::euclidean(3), out), std::invalid_argument);
  EXPECT_THROW(index.nearest(nan, 1, Metric::euclidean(2), out), std::invalid_argument);
  EXPECT_THROW(index.withinRadius(x, -1, Metric::euclidean(2), out), std::invalid_argument);
  EXPECT_THROW(PointIndex(0), std::invalid_argument);
  EXPECT_THROW(PointIndex(kMaxDimension + 1), std::invalid_argument);

  // A batch with a repeated id adds nothing.
  const Id ids[] = {10, 11, 10};
  const double coords[] = {0, 0, 1, 1, 2, 2};
  EXPECT_THROW(index.add(ids, coords, 3), std::invalid_argument);
  EXPECT_EQ(index.size(), 1u);
  EXPECT_FALSE(index.contains(10));
  EXPECT_FALSE(index.contains(11));
}

TEST(PointIndex, KeepsCoordinatesThroughRebuildsAndRemovals) {
  PointIndex index(3, Structure::kKdTree);
  for (Id id = 0; id < 1000; ++id) {
    const double x[] = {double(id), -double(id), 0.5 * id};
    index.add(id, x);
  }
  index.rebuild();
  for (Id id = 0; id < 1000; id += 3) index.remove(id);
  for (Id id = 1000; id < 1010; ++id) {
    const double x[] = {double(id), -double(id), 0.5 * id};
    index.add(id, x);
  }
  EXPECT_EQ(index.size(), 1000u - 334u + 10u);
  for (Id id = 0; id < 1010; ++id) {
    ASSERT_EQ(index.contains(id), id >= 1000 || id % 3 != 0);
    if (!index.contains(id)) continue;
    double c[3];
    index.coordinates(id, c);
    EXPECT_EQ(c[0], double(id));
    EXPECT_EQ(c[1], -double(id));
    EXPECT_EQ(c[2], 0.5 * id);
  }
}

TEST(PointIndex, ChoosesTheStructureByDimension) {
  EXPECT_EQ(PointIndex(2).structure(), Structure::kKdTree);
  EXPECT_EQ(PointIndex(kKdTreeMaxDimension).structure(), Structure::kKdTree);
  // Above it auto keeps the tree for its leaf order and runs through the blocks in that order.
  EXPECT_EQ(PointIndex(kKdTreeMaxDimension + 1).structure(), Structure::kKdTree);
  EXPECT_EQ(PointIndex(16).structure(), Structure::kKdTree);
  EXPECT_EQ(PointIndex(16, Structure::kKdTree).structure(), Structure::kKdTree);
  EXPECT_EQ(PointIndex(2, Structure::kScan).structure(), Structure::kScan);
}

}  // namespace
}  // namespace fdit::nn
