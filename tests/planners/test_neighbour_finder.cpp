#include <gtest/gtest.h>

#include <cmath>

#include "fdit/planners/informed/neighbour_finder.h"

namespace fdit::planners {
namespace {

// A lattice of samples 0.02 apart around the mouth of a corridor along +x: for x >= 0 only
// the corridor |y - offset| < 0.01 is free (the walls' samples are invalid), for x < 0
// everything is free. The query vertex is at the origin: on the corridor's axis when offset
// is 0, else nearer one wall. (Its own lattice point is left out when offset is 0.)
struct Mouth {
  explicit Mouth(double offset = 0.0) : graph(2) {
    const double origin[2] = {0.0, 0.0};
    query = graph.addSample(origin, true, true);
    for (int i = -8; i <= 8; ++i) {
      for (int j = -8; j <= 8; ++j) {
        if (i == 0 && j == 0 && offset == 0.0) continue;
        const double p[2] = {i * 0.02, j * 0.02 - offset};
        const bool valid = !(p[0] >= 0 && std::abs(j * 0.02) >= 0.01);
        graph.addSample(p, valid, true);
      }
    }
  }
  SearchGraph graph;
  VertexId query = kNoVertex;
};

NeighbourParams fdit() {
  NeighbourParams p;
  p.elliptical = true;
  return p;
}

TEST(NeighbourFinder, TheBallSeesHalfWallsAndTheEllipseAlongTheForceNone) {
  Mouth m;
  NeighbourFinder finder(m.graph, fdit(), {1.0, 0.0});
  finder.setNeighbourhood(12, 0);
  std::vector<VertexId> out;
  trace::QueryEvent rec;
  finder.find(m.query, true, out, &rec, true);
  ASSERT_EQ(rec.steps.size(), 2u);
  // Step 0: the ball. Its 12 nearest: 4 at 0.02 and 4 at 0.028 (free or walls), 4 at 0.04.
  EXPECT_EQ(rec.steps[0].negatives, 6u);
  EXPECT_EQ(rec.steps[0].positives, 6u);
  EXPECT_DOUBLE_EQ(rec.steps[0].phi, 0.5);
  EXPECT_EQ(rec.steps[0].ellipsoid.v, (std::vector<double>{1, 1}));
  // The walls above and below cancel in y; the free half-plane pulls along -x: the next
  // ellipsoid is long in x (v_x / v_y = 1 / v_min) and finds only free samples.
  const auto& s1 = rec.steps[1];
  EXPECT_LT(s1.direction[0], 0);
  EXPECT_NEAR(s1.direction[1], 0, 1e-12);
  EXPECT_NEAR(s1.ellipsoid.v[0], std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(s1.ellipsoid.v[1], 1 / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(s1.ellipsoid.v[0] * s1.ellipsoid.v[1], 1.0, 1e-12);
  EXPECT_EQ(s1.negatives, 0u);
  EXPECT_EQ(s1.positives, 12u);
  EXPECT_EQ(rec.chosen_step, 1u);
  // Neighbours: the valid members of the kept set, all on the corridor's axis.
  ASSERT_EQ(out.size(), 12u);
  for (VertexId v : out) EXPECT_NEAR(m.graph.coordinates(v)[1], 0.0, 1e-12);
  EXPECT_EQ(rec.neighbours, out);
  // Each charge's contribution points from the query to it (valid) or away (invalid).
  for (const auto& c : rec.steps[0].charges) {
    const double* p = m.graph.coordinates(c.id);
    const double dot = c.force[0] * p[0] + c.force[1] * p[1];
    EXPECT_EQ(dot > 0, c.sign > 0);
    EXPECT_NEAR(c.distance, std::hypot(p[0], p[1]), 1e-15);
  }
}

// Off the corridor's axis the nearer wall's push dominates: the paper's axis ellipsoid,
// stretched along the force, reaches into the walls and Phi rises. The rules for that case
// are parameters: `rise` stops and keeps the set before the rise, `best` keeps the lowest Phi.
TEST(NeighbourFinder, WhenPhiRisesTheStopRuleAndKeepRuleDecide) {
  Mouth m(0.005);
  std::vector<VertexId> out;
  {
    NeighbourFinder finder(m.graph, fdit(), {1.0, 0.0});
    finder.setNeighbourhood(12, 0);
    trace::QueryEvent rec;
    finder.find(m.query, true, out, &rec, false);
    // Phi never drops below 0.1; the third refinement finds the second's set again, a fixed
    // point (the same set gives the same force), which ends the loop.
    ASSERT_EQ(rec.steps.size(), 4u);
    EXPECT_GT(rec.steps[1].phi, rec.steps[0].phi);
    EXPECT_EQ(rec.steps[3].phi, rec.steps[2].phi);
    EXPECT_EQ(rec.steps[3].ellipsoid.v, rec.steps[2].ellipsoid.v);
    EXPECT_EQ(rec.chosen_step, 3u);
    EXPECT_TRUE(rec.steps[3].charges.empty());  // not asked for
  }
  {
    NeighbourParams p = fdit();
    p.max_steps = 1;
    NeighbourFinder finder(m.graph, p, {1.0, 0.0});
    finder.setNeighbourhood(12, 0);
    trace::QueryEvent rec;
    finder.find(m.query, true, out, &rec, false);
    EXPECT_EQ(rec.steps.size(), 2u);  // the ball and max_steps refinements at most
    EXPECT_EQ(rec.chosen_step, 1u);
  }
  {
    NeighbourParams p = fdit();
    p.stop_rule = StopRule::kRise;
    NeighbourFinder finder(m.graph, p, {1.0, 0.0});
    finder.setNeighbourhood(12, 0);
    trace::QueryEvent rec;
    finder.find(m.query, true, out, &rec, false);
    EXPECT_EQ(rec.steps.size(), 2u);
    EXPECT_EQ(rec.chosen_step, 0u);
    EXPECT_EQ(out.size(), rec.steps[0].positives);
  }
  {
    NeighbourParams p = fdit();
    p.keep = KeepRule::kBest;
    NeighbourFinder finder(m.graph, p, {1.0, 0.0});
    finder.setNeighbourhood(12, 0);
    trace::QueryEvent rec;
    finder.find(m.query, true, out, &rec, false);
    EXPECT_EQ(rec.steps.size(), 4u);
    EXPECT_EQ(rec.chosen_step, 0u);
  }
}

// The reciprocal shape (short along the force) runs beside the nearer wall instead of into it.
TEST(NeighbourFinder, StretchingAcrossTheForceLowersPhiWhereAlongRaisesIt) {
  Mouth m(0.005);
  NeighbourParams p = fdit();
  p.stretch = Stretch::kAcross;
  NeighbourFinder finder(m.graph, p, {1.0, 0.0});
  finder.setNeighbourhood(12, 0);
  std::vector<VertexId> out;
  trace::QueryEvent rec;
  finder.find(m.query, true, out, &rec, false);
  ASSERT_GE(rec.steps.size(), 2u);
  EXPECT_LT(rec.steps.back().phi, rec.steps[0].phi);
  // Short along the force (mostly +y, away from the near wall), long across it (x).
  EXPECT_GT(rec.steps.back().ellipsoid.v[0], rec.steps.back().ellipsoid.v[1]);
}

TEST(NeighbourFinder, PlainKnnIgnoresInvalidSamplesAndNeverRefines) {
  Mouth m;
  NeighbourFinder finder(m.graph, fdit(), {1.0, 0.0});
  finder.setNeighbourhood(12, 0);
  std::vector<VertexId> out;
  trace::QueryEvent rec;
  finder.find(m.query, false, out, &rec, true);
  ASSERT_EQ(rec.steps.size(), 1u);
  EXPECT_FALSE(rec.elliptical);
  EXPECT_EQ(rec.steps[0].negatives, 0u);
  EXPECT_EQ(out.size(), 12u);
  for (VertexId v : out) EXPECT_TRUE(m.graph.isValidSample(v));
}

TEST(NeighbourFinder, WithoutInvalidChargesOrForceItIsThePlainSearch) {
  Mouth m;
  std::vector<VertexId> plain, off;
  NeighbourFinder reference(m.graph, fdit(), {1.0, 0.0});
  reference.setNeighbourhood(12, 0);
  reference.find(m.query, false, plain, nullptr, false);
  NeighbourParams p = fdit();
  p.invalid_charges = false;
  p.force = false;
  NeighbourFinder finder(m.graph, p, {1.0, 0.0});
  finder.setNeighbourhood(12, 0);
  finder.find(m.query, true, off, nullptr, false);
  EXPECT_EQ(plain, off);
}

TEST(NeighbourFinder, ExcludesItselfKnownInvalidEdgesAndGoalToGoal) {
  Mouth m;
  NeighbourFinder finder(m.graph, fdit(), {1.0, 0.0});
  finder.setNeighbourhood(12, 0);
  std::vector<VertexId> out;
  finder.find(m.query, false, out, nullptr, false);
  ASSERT_EQ(out.size(), 12u);
  const VertexId blocked = out[0];
  m.graph.edges().blacklist(blocked, m.query);
  std::vector<VertexId> again;
  finder.find(m.query, false, again, nullptr, false);
  EXPECT_EQ(again.size(), 11u);
  EXPECT_EQ(std::count(again.begin(), again.end(), blocked), 0);
  EXPECT_EQ(std::count(again.begin(), again.end(), m.query), 0);
  m.graph.markGoal(m.query);
  m.graph.markGoal(again[0]);
  std::vector<VertexId> goals;
  finder.find(m.query, false, goals, nullptr, false);
  EXPECT_EQ(std::count(goals.begin(), goals.end(), again[0]), 0);
}

TEST(NeighbourFinder, RadiusModeTakesEverySampleInTheEllipsoid) {
  Mouth m;
  NeighbourFinder finder(m.graph, fdit(), {1.0, 0.0});
  finder.setNeighbourhood(0, 0.021);
  std::vector<VertexId> out;
  trace::QueryEvent rec;
  finder.find(m.query, false, out, &rec, false);
  EXPECT_EQ(out.size(), 2u);  // (-0.02, 0) and (0.02, 0); (0, +-0.02) are wall samples
}

}  // namespace
}  // namespace fdit::planners
