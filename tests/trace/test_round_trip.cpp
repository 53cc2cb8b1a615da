// Writer -> reader for every encoding: each field of each record type comes back exactly,
// including doubles that are hard to print (denormals, -0, infinities, NaN, 17-digit values).

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "support/trace_fixture.h"

namespace fdit::trace {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Doubles compare by bits, so -0 and 0 differ; any NaN matches any NaN (JSON keeps no payload).
::testing::AssertionResult sameDouble(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return ::testing::AssertionSuccess();
  if (std::memcmp(&a, &b, sizeof a) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " != " << b;
}

void expectSame(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(sameDouble(a[i], b[i])) << what << i;
}

// Hand-written, field by field, so that a field the codecs forget fails here.
void expectSame(const Header& a, const Header& b) {
  EXPECT_EQ(a.schema, b.schema);
  EXPECT_EQ(a.tool_version, b.tool_version);
  EXPECT_EQ(a.git_commit, b.git_commit);
  EXPECT_EQ(a.scene_path, b.scene_path);
  EXPECT_EQ(a.scene_hash, b.scene_hash);
  EXPECT_EQ(a.scene_yaml, b.scene_yaml);
  EXPECT_EQ(a.scene_instance, b.scene_instance);
  EXPECT_EQ(a.planner, b.planner);
  EXPECT_EQ(a.parameters, b.parameters);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.dimension, b.dimension);
  expectSame(a.lower, b.lower, "lower");
  expectSame(a.upper, b.upper, "upper");
  EXPECT_EQ(a.detail, b.detail);
  EXPECT_TRUE(sameDouble(a.time_limit, b.time_limit));
  EXPECT_EQ(a.batch_limit, b.batch_limit);
  EXPECT_EQ(a.start_time, b.start_time);
}

void expectSame(const BatchEvent& a, const BatchEvent& b) {
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(a.batch, b.batch);
  EXPECT_TRUE(sameDouble(a.informed_measure, b.informed_measure));
  EXPECT_TRUE(sameDouble(a.best_cost, b.best_cost));
  EXPECT_EQ(a.k, b.k);
  EXPECT_TRUE(sameDouble(a.radius, b.radius));
  EXPECT_EQ(a.pruned, b.pruned);
  ASSERT_EQ(a.added.size(), b.added.size());
  for (std::size_t i = 0; i < a.added.size(); ++i) {
    EXPECT_EQ(a.added[i].id, b.added[i].id);
    expectSame(a.added[i].x, b.added[i].x, "x");
    EXPECT_EQ(a.added[i].valid, b.added[i].valid);
  }
  EXPECT_TRUE(sameDouble(a.wall_time, b.wall_time));
}

void expectSame(const RefinementStep& a, const RefinementStep& b) {
  EXPECT_EQ(a.step, b.step);
  expectSame(a.direction, b.direction, "direction");
  EXPECT_EQ(a.ellipsoid.model, b.ellipsoid.model);
  expectSame(a.ellipsoid.v, b.ellipsoid.v, "v");
  expectSame(a.ellipsoid.axis_direction, b.ellipsoid.axis_direction, "axis_direction");
  EXPECT_TRUE(sameDouble(a.ellipsoid.along_scale, b.ellipsoid.along_scale));
  EXPECT_TRUE(sameDouble(a.ellipsoid.across_scale, b.ellipsoid.across_scale));
  EXPECT_TRUE(sameDouble(a.ellipsoid.radius, b.ellipsoid.radius));
  ASSERT_EQ(a.charges.size(), b.charges.size());
  for (std::size_t i = 0; i < a.charges.size(); ++i) {
    EXPECT_EQ(a.charges[i].id, b.charges[i].id);
    EXPECT_EQ(a.charges[i].sign, b.charges[i].sign);
    EXPECT_TRUE(sameDouble(a.charges[i].distance, b.charges[i].distance));
    EXPECT_TRUE(sameDouble(a.charges[i].metric_distance, b.charges[i].metric_distance));
    expectSame(a.charges[i].force, b.charges[i].force, "force");
  }
  expectSame(a.resultant, b.resultant, "resultant");
  EXPECT_EQ(a.negatives, b.negatives);
  EXPECT_EQ(a.positives, b.positives);
  EXPECT_TRUE(sameDouble(a.phi, b.phi));
}

void expectSame(const QueryEvent& a, const QueryEvent& b) {
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(a.batch, b.batch);
  EXPECT_EQ(a.query, b.query);
  EXPECT_EQ(a.vertex, b.vertex);
  expectSame(a.centre, b.centre, "centre");
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.elliptical, b.elliptical);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) expectSame(a.steps[i], b.steps[i]);
  EXPECT_EQ(a.chosen_step, b.chosen_step);
  EXPECT_EQ(a.neighbours, b.neighbours);
}

void expectSame(const TreeEvent& a, const TreeEvent& b) {
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(a.batch, b.batch);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.parent, b.parent);
  EXPECT_EQ(a.child, b.child);
  EXPECT_EQ(a.old_parent, b.old_parent);
  EXPECT_TRUE(sameDouble(a.edge_cost, b.edge_cost));
  EXPECT_TRUE(sameDouble(a.cost_to_come, b.cost_to_come));
}

void expectSame(const SolutionEvent& a, const SolutionEvent& b) {
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(a.batch, b.batch);
  EXPECT_TRUE(sameDouble(a.wall_time, b.wall_time));
  EXPECT_TRUE(sameDouble(a.cost, b.cost));
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.path, b.path);
}

void expectSame(const EndEvent& a, const EndEvent& b) {
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(a.batch, b.batch);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_TRUE(sameDouble(a.wall_time, b.wall_time));
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.invalid_samples, b.invalid_samples);
  EXPECT_EQ(a.queries, b.queries);
  EXPECT_EQ(a.refinement_steps, b.refinement_steps);
  EXPECT_EQ(a.state_checks, b.state_checks);
  EXPECT_EQ(a.edge_checks, b.edge_checks);
  EXPECT_TRUE(sameDouble(a.best_cost, b.best_cost));
}

Header fullHeader() {
  Header h;
  h.tool_version = "9.8.7";
  h.git_commit = "0123456789abcdef0123456789abcdef01234567";
  // Strings carry quotes, control characters and UTF-8; scene_yaml must also read back as a
  // scene of the header's dimension (the reader checks it).
  h.scene_path = "scenes/narrow \"corridor\".yaml \t\\end \x01 caf\xc3\xa9 \xe2\x82\xac";
  h.scene_hash = "00ff00ff00ff00ff";
  h.scene_yaml =
      "name: \"x \\t \\\\end caf\xc3\xa9 \xe2\x82\xac\"\ndimension: 2\nbounds: {lower: [-1.5, 0], "
      "upper: "
      "[1e30, 0.1]}\nstart: [0, 0.05]\ngoal: {state: [1, 0.05]}\nresolution: 1e25\n";
  h.scene_instance = -7;
  h.planner = "fdit";
  h.parameters = {{"rewire_factor", "1.001"}, {"batch_size", "200"}, {"a_first", "x y"}};
  h.seed = 4294967295u;
  h.dimension = 2;
  h.lower = {-1.5, 0};
  h.upper = {1e30, 0.1};
  h.detail = "full";
  h.time_limit = 0.3;
  h.batch_limit = 12;
  h.start_time = "2026-01-02T03:04:05Z";
  return h;
}

std::vector<Event> fullEvents() {
  BatchEvent b;
  b.iteration = 1;
  b.batch = 0;
  b.informed_measure = 4.000000000000001;
  b.best_cost = kInf;
  b.k = 12;
  b.radius = 5e-324;  // the smallest denormal
  b.pruned = {};
  // Samples 0 and 1 are the embedded scene's start and goal, and every sample lies within the
  // header's bounds (the reader checks both); the others hold doubles that are hard to write.
  b.added = {{0, {0, 0.05}, true},
             {1, {1, 0.05}, true},
             {2, {2.5e-8, 5e-324}, false},
             {3, {123456789012345678.0, 1.0 / 30.0}, true},
             {4, {-0.0, 0.1}, true}};
  b.wall_time = 0.00123;

  QueryEvent q;
  q.iteration = 2;
  q.batch = 0;
  q.query = 0;
  q.vertex = 3;
  q.centre = {123456789012345678.0, 1.0 / 30.0};
  q.k = 3;
  q.elliptical = true;
  RefinementStep s0;
  s0.step = 0;
  s0.direction = {1, 1};
  s0.ellipsoid.v = {1, 1};
  s0.ellipsoid.radius = 0.25;
  s0.charges = {{0, 1, 0.5, 0.5, {0.1, -0.2}}, {2, -1, 0.25, 0.3, {-1e-300, 7}}};
  s0.resultant = {0.3, -0.4};
  s0.negatives = 1;
  s0.positives = 1;
  s0.phi = 0.5;
  RefinementStep s1;
  s1.step = 1;
  s1.direction = {0.3, -0.4};
  s1.ellipsoid.model = "oriented";
  s1.ellipsoid.v = {2, 0.5};
  s1.ellipsoid.axis_direction = {0.6, -0.8};
  s1.ellipsoid.along_scale = 2;
  s1.ellipsoid.across_scale = 0.5;
  s1.ellipsoid.radius = std::numeric_limits<double>::max();
  s1.charges = {{1, 1, 0.1, 0.2, {}}};
  s1.resultant = {-kInf, std::numeric_limits<double>::quiet_NaN()};
  s1.negatives = 0;
  s1.positives = 1;
  s1.phi = 0;
  RefinementStep s2;  // the planar arm's distance, scaled per link
  s2.step = 2;
  s2.direction = {0.6, -0.8};
  s2.ellipsoid.model = "arm";
  s2.ellipsoid.v = {0.6, 0.8};
  s2.ellipsoid.radius = 1.5;
  s2.negatives = 2;
  s2.positives = 3;
  s2.phi = 2.0 / 3.0;
  q.steps = {s0, s1, s2};
  q.chosen_step = 1;
  q.neighbours = {0, 1};

  TreeEvent add{2, 0, TreeEvent::Kind::kAdd, 0, 3, kNoSample, 0.75, 0.75};
  TreeEvent rewire{3, 0, TreeEvent::Kind::kRewire, 1, 3, 0, 0.5, 0.625};
  TreeEvent bad{3, 0, TreeEvent::Kind::kInvalidEdge, 3, 2, kNoSample, -1, -kInf};
  TreeEvent prune{4, 1, TreeEvent::Kind::kPrune, 1, 3, kNoSample, 0, 0};

  SolutionEvent sol{3, 0, 0.0021, 1.125, true, {0, 3, 1}};
  EndEvent end;
  end.iteration = 5;
  end.batch = 1;
  end.reason = "batch limit";
  end.wall_time = 0.5;
  end.samples = 5;
  end.invalid_samples = 1;
  end.queries = 1;
  end.refinement_steps = 2;
  end.state_checks = 18446744073709551615ull;
  end.edge_checks = 9;
  end.best_cost = 1.125;
  std::vector<Event> out;
  out.reserve(8);
  out.emplace_back(std::move(b));
  out.emplace_back(std::move(q));
  for (const TreeEvent& t : {add, rewire, bad}) out.emplace_back(t);
  out.emplace_back(std::move(sol));
  out.emplace_back(prune);
  out.emplace_back(std::move(end));
  return out;
}

class RoundTrip : public TraceTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(RoundTrip, EveryFieldComesBackExactly) {
  const std::string path = file("run" + GetParam());
  const Header h = fullHeader();
  const std::vector<Event> events = fullEvents();
  {
    TraceWriter w(path, h);
    for (const auto& e : events) w.write(e);
  }
  TraceReader reader(path);
  expectSame(h, reader.header());
  Record r;
  for (std::size_t i = 0; i < events.size(); ++i) {
    ASSERT_TRUE(reader.next(r)) << "record " << i;
    EXPECT_EQ(r.seq, i);
    ASSERT_EQ(r.event.index(), events[i].index());
    std::visit(
        [&](const auto& want) {
          using E = std::decay_t<decltype(want)>;
          expectSame(want, std::get<E>(r.event));
        },
        events[i]);
  }
  EXPECT_FALSE(reader.next(r));
  EXPECT_FALSE(reader.truncated());
}

TEST_P(RoundTrip, SummaryKeepsCountsAndShapesButNoCharges) {
  const std::string path = file("summary" + GetParam());
  {
    TraceWriter w(path, fullHeader(), {TraceDetail::kSummary});
    EXPECT_FALSE(w.wantsCharges());
    for (const auto& e : fullEvents()) w.write(e);
  }
  TraceReader reader(path);
  EXPECT_EQ(reader.header().detail, "summary");
  Record r;
  ASSERT_TRUE(reader.next(r));
  ASSERT_TRUE(reader.next(r));
  const auto& q = std::get<QueryEvent>(r.event);
  const std::vector<Event> events = fullEvents();
  const auto& want = std::get<QueryEvent>(events[1]);
  ASSERT_EQ(q.steps.size(), want.steps.size());
  for (std::size_t i = 0; i < q.steps.size(); ++i) {
    EXPECT_EQ(q.steps[i].ellipsoid.model, want.steps[i].ellipsoid.model);
    EXPECT_TRUE(q.steps[i].charges.empty());
    EXPECT_EQ(q.steps[i].negatives, want.steps[i].negatives);
    EXPECT_EQ(q.steps[i].positives, want.steps[i].positives);
    EXPECT_TRUE(sameDouble(q.steps[i].phi, want.steps[i].phi));
    expectSame(q.steps[i].resultant, want.steps[i].resultant, "resultant");
    expectSame(q.steps[i].ellipsoid.v, want.steps[i].ellipsoid.v, "v");
  }
  EXPECT_EQ(q.neighbours, want.neighbours);
}

INSTANTIATE_TEST_SUITE_P(Encodings, RoundTrip, ::testing::ValuesIn(allExtensions()), extensionName);

TEST_F(TraceTest, ConvertingBetweenEncodingsKeepsJsonBytes) {
  // JSON -> binary -> JSON gives the very same bytes: doubles are printed shortest-exact and
  // the key order is fixed, so the encodings hold the same information.
  const auto reported = writeSynthetic("a.jsonl", smallSpec());
  for (const std::string ext : {".fdtrace", ".fdtrace.zst", ".jsonl.zst"}) {
    {
      TraceReader in(file("a.jsonl"));
      TraceWriter out(file("b" + ext), in.header());
      Record r;
      while (in.next(r)) out.write(r.event);
    }
    {
      TraceReader in(file("b" + ext));
      TraceWriter out(file("c.jsonl"), in.header());
      Record r;
      while (in.next(r)) out.write(r.event);
    }
    EXPECT_EQ(slurp(file("a.jsonl")), slurp(file("c.jsonl"))) << ext;
  }
  EXPECT_GT(reported.size(), 20u);
}

TEST_F(TraceTest, SameRecordsGiveSameBytes) {
  for (const auto& ext : allExtensions()) {
    writeSynthetic("one" + ext, smallSpec());
    writeSynthetic("two" + ext, smallSpec());
    EXPECT_EQ(slurp(file("one" + ext)), slurp(file("two" + ext))) << ext;
  }
}

TEST_F(TraceTest, WallClockValuesLiveOnlyInFieldsNamedTime) {
  // Two runs alike but for their clocks differ only in fields whose names contain "time".
  auto spec = smallSpec();
  std::vector<Record> a, b;
  {
    Recorder rec;
    emitSyntheticRun(spec, rec);
    a = rec.records;
    b = rec.records;
  }
  for (auto& r : b) {
    std::visit(
        [](auto& e) {
          if constexpr (std::is_same_v<std::decay_t<decltype(e)>, BatchEvent> ||
                        std::is_same_v<std::decay_t<decltype(e)>, SolutionEvent> ||
                        std::is_same_v<std::decay_t<decltype(e)>, EndEvent>) {
            e.wall_time += 12.345;
          }
        },
        r.event);
  }
  int differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto ja = nlohmann::json::parse(canonical(a[i]));
    auto jb = nlohmann::json::parse(canonical(b[i]));
    differing += ja != jb;
    for (auto* j : {&ja, &jb}) {
      for (auto it = j->begin(); it != j->end();) {
        it = it.key().find("time") != std::string::npos ? j->erase(it) : std::next(it);
      }
    }
    EXPECT_EQ(ja, jb) << canonical(a[i]);
  }
  EXPECT_GT(differing, 3);
}

}  // namespace
}  // namespace fdit::trace
