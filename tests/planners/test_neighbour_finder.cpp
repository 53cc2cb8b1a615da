#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "fdit/common/rng.h"
#include "fdit/planners/informed/neighbour_finder.h"
#include "fdit/planners/parameter_table.h"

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
  p.search = NeighbourSearch::kElliptical;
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
// Issue 12: the run's clock is asked before every refinement step, so a query of up to 100
// steps over a large graph ends when the time is up (the loop keeps the step it reached).
TEST(NeighbourFinder, TheStopCheckEndsTheRefinementLoopAtTheStepReached) {
  Mouth m(0.005);  // refines three times when left alone (the test above)
  std::vector<VertexId> out;
  for (int allowed : {0, 1, 2}) {
    NeighbourFinder finder(m.graph, fdit(), {1.0, 0.0});
    finder.setNeighbourhood(12, 0);
    int asked = 0;
    finder.setStopCheck([&] { return asked++ >= allowed; });
    trace::QueryEvent rec;
    finder.find(m.query, true, out, &rec, false);
    EXPECT_EQ(rec.steps.size(), static_cast<std::size_t>(allowed) + 1) << allowed;
    EXPECT_EQ(rec.chosen_step, static_cast<std::uint32_t>(allowed));
    EXPECT_EQ(finder.refinementSteps(), static_cast<std::uint64_t>(allowed));
  }
}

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

// ---------------------------------------------------------------------------------------------
// The authors' variations (docs/design.md, "The authors' code")

// Every sample other than v, by (squared distance under `metric`, id): what a scan returns.
std::vector<nn::Neighbour> scan(SearchGraph& g, VertexId v, const nn::Metric& metric,
                                bool with_invalid) {
  std::vector<nn::Neighbour> all;
  for (VertexId id = 0; id < g.sampleCount(); ++id) {
    if (id == v || !g.isAlive(id) || (!with_invalid && !g.isValidSample(id))) continue;
    all.push_back({id, metric.squaredDistance(g.coordinates(id), g.coordinates(v))});
  }
  std::sort(all.begin(), all.end(), nn::precedes);
  return all;
}

std::vector<VertexId> ids(const std::vector<nn::Neighbour>& members, std::size_t count) {
  std::vector<VertexId> out;
  for (std::size_t i = 0; i < std::min(count, members.size()); ++i) out.push_back(members[i].id);
  return out;
}

TEST(NeighbourFinder, KIncludesSelfLeavesKMinusOneOthersInPlainQueriesOnly) {
  Mouth m;
  NeighbourParams p = fdit();
  p.k_includes_self = true;
  NeighbourFinder finder(m.graph, p, {1.0, 0.0});
  finder.setNeighbourhood(12, 0);
  std::vector<VertexId> out;
  trace::QueryEvent rec;
  finder.find(m.query, false, out, &rec, false);
  const auto plain = scan(m.graph, m.query, nn::Metric::euclidean(2), false);
  EXPECT_EQ(out, ids(plain, 11));
  EXPECT_EQ(rec.k, 12u);
  // A charge set is not a k-NN of the graph: still 12 members.
  finder.find(m.query, true, out, &rec, false);
  EXPECT_EQ(rec.steps[0].negatives + rec.steps[0].positives, 12u);
}

// k_valid: nearest first until 12 valid ones are in. At the mouth's centre the ball's 12
// nearest are half walls; counting only valid ones reaches further and takes every invalid
// sample met on the way.
TEST(NeighbourFinder, KValidTakesInvalidSamplesOnTheWayToKValidOnes) {
  Mouth m;
  NeighbourParams p = fdit();
  p.charge_count = ChargeCount::kValid;
  p.force = false;
  NeighbourFinder finder(m.graph, p, {1.0, 0.0});
  finder.setNeighbourhood(12, 0);
  std::vector<VertexId> out;
  trace::QueryEvent rec;
  finder.find(m.query, true, out, &rec, true);
  const auto all = scan(m.graph, m.query, nn::Metric::euclidean(2), true);
  std::vector<VertexId> expected;
  std::size_t valid = 0;
  for (const auto& n : all) {
    if (valid == 12) break;
    expected.push_back(n.id);
    valid += m.graph.isValidSample(n.id) ? 1 : 0;
  }
  std::vector<VertexId> got;
  for (const auto& c : rec.steps[0].charges) got.push_back(c.id);
  EXPECT_EQ(got, expected);
  EXPECT_EQ(rec.steps[0].positives, 12u);
  EXPECT_GT(rec.steps[0].negatives, 6u);
  // Fewer valid samples than k in the pool: all of them, and every invalid one.
  finder.setNeighbourhood(1000, 0);
  finder.find(m.query, true, out, &rec, false);
  EXPECT_EQ(rec.steps[0].negatives + rec.steps[0].positives, m.graph.sampleCount() - 1);
}

// The authors' stop rule: when the first refinement raises Phi (off the axis, stretched into
// the nearer wall) the neighbours are the plain Euclidean k-NN, recorded as a last step.
TEST(NeighbourFinder, AuthorsStopRuleFallsBackToThePlainKnnWhenTheFirstStepRaisesPhi) {
  Mouth m(0.005);
  NeighbourParams p = fdit();
  p.stop_rule = StopRule::kAuthors;
  NeighbourFinder finder(m.graph, p, {1.0, 0.0});
  finder.setNeighbourhood(12, 0);
  std::vector<VertexId> out, plain;
  trace::QueryEvent rec;
  finder.find(m.query, true, out, &rec, false);
  ASSERT_EQ(rec.steps.size(), 3u);  // the ball, the first refinement, the plain k-NN
  EXPECT_GT(rec.steps[1].phi, rec.steps[0].phi);
  EXPECT_EQ(rec.chosen_step, 2u);
  EXPECT_EQ(rec.steps[2].negatives, 0u);
  EXPECT_EQ(rec.steps[2].ellipsoid.v, (std::vector<double>{1, 1}));
  finder.find(m.query, false, plain, nullptr, false);
  EXPECT_EQ(out, plain);
  // On the axis the first refinement lowers Phi: no fallback, the refined set is kept.
  Mouth centred;
  NeighbourFinder on_axis(centred.graph, p, {1.0, 0.0});
  on_axis.setNeighbourhood(12, 0);
  on_axis.find(centred.query, true, out, &rec, false);
  EXPECT_LT(rec.steps[1].phi, rec.steps[0].phi);
  EXPECT_GE(rec.chosen_step, 1u);
  EXPECT_EQ(rec.chosen_step + 1, rec.steps.size());
  EXPECT_EQ(out.size(), rec.steps.back().positives);
}

// The rule on random scenes, query by query: a rise at step 1 gives the plain k-NN; otherwise
// step j runs after step j - 1 did not raise Phi, up to max_steps, and the last step run is
// kept, risen or not. A later rise must show up at least once.
TEST(NeighbourFinder, AuthorsStopRuleOnRandomScenes) {
  NeighbourParams p = fdit();
  CoreParams core;
  setVariant(Variant::kReference, core, p);
  p.charge_pool = ChargePool::kGraph;  // this test fills the graph only
  p.widen_final_query = false;         // the kept step's valid members are the neighbours
  p.search = NeighbourSearch::kElliptical;
  std::size_t fallbacks = 0, later_rises = 0, full = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    StableRng rng(seed);
    SearchGraph g(4);
    // A slab of obstacle across the middle of the unit box, with a gap.
    for (int i = 0; i < 600; ++i) {
      double x[4];
      for (double& c : x) c = rng.uniform01();
      const bool wall = std::abs(x[0] - 0.5) < 0.1 && x[1] > 0.3;
      g.addSample(x, !wall, true);
    }
    NeighbourFinder finder(g, p, {1.0, 0.5, 0.5, 0.5});
    finder.setNeighbourhood(10, 0);
    for (VertexId v = 0; v < g.sampleCount(); v += 7) {
      if (!g.isValidSample(v)) continue;
      std::vector<VertexId> out;
      trace::QueryEvent rec;
      finder.find(v, true, out, &rec, false);
      const auto& st = rec.steps;
      ASSERT_GE(st.size(), 2u);
      if (st[1].phi > st[0].phi) {
        ++fallbacks;
        ASSERT_EQ(st.size(), 3u);
        EXPECT_EQ(rec.chosen_step, 2u);
        continue;
      }
      EXPECT_EQ(rec.chosen_step + 1, st.size());
      EXPECT_LE(st.size(), 4u);  // the ball and max_steps = 3 refinements
      for (std::size_t j = 2; j < st.size(); ++j) EXPECT_LE(st[j - 1].phi, st[j - 2].phi);
      if (st.size() == 3 && st[2].phi > st[1].phi) ++later_rises;
      if (st.size() == 4) ++full;
    }
  }
  EXPECT_GT(fallbacks, 0u);
  EXPECT_GT(later_rises, 0u);
  EXPECT_GT(full, 0u);
}

// elliptical_k=always: with r-nearest neighbours the plain query takes the radius, the
// elliptical search still counts k.
TEST(NeighbourFinder, EllipticalKAlwaysCountsByKWhilePlainQueriesTakeTheRadius) {
  Mouth m;
  NeighbourParams p = fdit();
  p.elliptical_k = EllipticalCount::kAlways;
  p.force = false;
  NeighbourFinder finder(m.graph, p, {1.0, 0.0});
  finder.setNeighbourhood({12, 0.021, true});
  EXPECT_EQ(finder.k(), 12u);
  EXPECT_EQ(finder.radius(), 0.021);
  std::vector<VertexId> out;
  trace::QueryEvent rec;
  finder.find(m.query, false, out, &rec, false);
  EXPECT_EQ(out.size(), 2u);
  EXPECT_EQ(rec.k, 0u);
  finder.find(m.query, true, out, &rec, false);
  EXPECT_EQ(rec.k, 12u);
  EXPECT_EQ(rec.steps[0].negatives + rec.steps[0].positives, 12u);
  // The rule: by radius too.
  p.elliptical_k = EllipticalCount::kRule;
  NeighbourFinder by_rule(m.graph, p, {1.0, 0.0});
  by_rule.setNeighbourhood({12, 0.021, true});
  by_rule.find(m.query, true, out, &rec, false);
  EXPECT_EQ(rec.k, 0u);
  EXPECT_EQ(rec.steps[0].negatives + rec.steps[0].positives, 4u);  // 2 free, 2 wall samples
}

// charge_pool=all_drawn: samples the graph pruned stay charges (invalid ones are not pruned
// at all) but never become neighbours; the start and the goal are no charges.
TEST(NeighbourFinder, EveryDrawnSampleStaysAChargeButOnlyGraphSamplesAreNeighbours) {
  Mouth m;
  m.graph.keepEveryDrawnSample();
  for (VertexId id = 1; id < m.graph.sampleCount(); ++id) {
    if (m.graph.isValidSample(id)) m.graph.retainAsCharge(id);
  }
  m.graph.markStart(m.query);
  const double goal_at[2] = {0.16, 0.0};
  const VertexId goal = m.graph.addSample(goal_at, true, true);
  m.graph.markGoal(goal);
  const std::size_t invalid_before = m.graph.invalidIndex().size();
  const auto pruned = m.graph.prune(0.2);  // keeps a thin ellipse around the corridor's axis
  ASSERT_GT(pruned.samples.size(), 20u);
  EXPECT_EQ(m.graph.invalidIndex().size(), invalid_before);

  NeighbourParams p = fdit();
  p.charge_pool = ChargePool::kAllDrawn;
  p.force = false;
  NeighbourFinder finder(m.graph, p, {0.16, 0.0});
  finder.setNeighbourhood(30, 0);
  std::vector<VertexId> out;
  trace::QueryEvent rec;
  finder.find(m.query, true, out, &rec, true);
  std::size_t dead = 0;
  for (const auto& c : rec.steps[0].charges) {
    dead += m.graph.isAlive(c.id) ? 0 : 1;
    EXPECT_NE(c.id, goal);
  }
  EXPECT_GT(dead, 0u);
  ASSERT_FALSE(out.empty());
  for (VertexId n : out) EXPECT_TRUE(m.graph.isAlive(n)) << n;
}

// metric=planar_arm: the ball ranks by the arm's distance and the force falls off with it;
// ellipse=arm weighs link i by 1 / |F_i|. With p = 1 every contribution is
// (x_i - x) / d_arm(x, x_i)^2 up to one common factor.
TEST(NeighbourFinder, ThePlanarArmMetricRanksTheBallAndWeighsTheForce) {
  Mouth m(0.005);
  NeighbourParams p = fdit();
  p.metric = BaseMetric::kPlanarArm;
  p.ellipse = EllipseModel::kArm;
  p.falloff = 1;
  p.max_steps = 1;
  p.phi_max = 0;
  NeighbourFinder finder(m.graph, p, {1.0, 0.0});
  finder.setNeighbourhood(12, 0);
  std::vector<VertexId> out;
  trace::QueryEvent rec;
  finder.find(m.query, true, out, &rec, true);
  const nn::Metric arm = nn::Metric::planarArm(nullptr, 2);
  const auto all = scan(m.graph, m.query, arm, true);
  std::vector<VertexId> got;
  for (const auto& c : rec.steps[0].charges) got.push_back(c.id);
  EXPECT_EQ(got, ids(all, 12));
  EXPECT_EQ(rec.steps[0].ellipsoid.model, "arm");
  ASSERT_EQ(rec.steps.size(), 2u);
  EXPECT_EQ(rec.steps[1].ellipsoid.model, "arm");
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_DOUBLE_EQ(rec.steps[1].ellipsoid.v[i], std::abs(rec.steps[1].direction[i]));
  }
  // The shaped step ranks by sum_i |P_i(x) - P_i(y)| / v_i.
  std::vector<double> w{1 / rec.steps[1].ellipsoid.v[0], 1 / rec.steps[1].ellipsoid.v[1]};
  const auto shaped = scan(m.graph, m.query, nn::Metric::planarArm(w.data(), 2), true);
  got.clear();
  for (const auto& c : rec.steps[1].charges) got.push_back(c.id);
  EXPECT_EQ(got, ids(shaped, 12));
  // Contributions: |F_i| * d_i^2 / |x_i - x| is the same for every charge.
  const double* x = m.graph.coordinates(m.query);
  std::vector<double> ratio;
  for (const auto& c : rec.steps[0].charges) {
    const double d = arm.distance(m.graph.coordinates(c.id), x);
    ratio.push_back(std::hypot(c.force[0], c.force[1]) * d * d / c.distance);
  }
  for (double r : ratio) EXPECT_NEAR(r / ratio[0], 1.0, 1e-9);
}

// The whole reference on the mouth: its neighbours are a subset of the plain k - 1 nearest
// others (the widened query cut down to the plain k-NN).
TEST(NeighbourFinder, TheReferenceReturnsPartOfThePlainKnn) {
  for (double offset : {0.0, 0.005}) {
    Mouth m(offset);
    NeighbourParams p = fdit();
    CoreParams core;
    setVariant(Variant::kReference, core, p);
    p.charge_pool = ChargePool::kGraph;
    NeighbourFinder finder(m.graph, p, {1.0, 0.0});
    finder.setNeighbourhood({12, 0.05, true});
    std::vector<VertexId> out;
    trace::QueryEvent rec;
    finder.find(m.query, true, out, &rec, false);
    const auto plain = ids(scan(m.graph, m.query, nn::Metric::euclidean(2), false), 11);
    const std::set<VertexId> allowed(plain.begin(), plain.end());
    ASSERT_FALSE(out.empty());
    for (VertexId n : out) EXPECT_TRUE(allowed.count(n)) << "offset " << offset << ": " << n;
  }
}

}  // namespace
}  // namespace fdit::planners
