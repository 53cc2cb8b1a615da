#include "support/known_trace.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "fdit/scene/scene_file.h"
#include "fdit/trace/header.h"
#include "fdit/trace/trace_writer.h"
#include "support/known_frames.h"

namespace fdit::viz::test {
namespace {

double distance(trace::PointView a, trace::PointView b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

trace::PointView at(const SliceFrame& f, trace::SampleId id) {
  for (const auto& s : f.samples) {
    if (s.id == id) return s.x;
  }
  throw std::logic_error("no sample " + std::to_string(id));
}

// A frame's samples as a batch records them.
std::vector<trace::Sample> recorded(std::vector<FrameSample>::const_iterator first,
                                    std::vector<FrameSample>::const_iterator last) {
  std::vector<trace::Sample> out;
  for (; first != last; ++first) out.push_back({first->id, first->x.vector(), first->valid});
  return out;
}

}  // namespace

std::string outputPath(const std::string& name) {
  const char* dir = std::getenv("FDIT_TEST_OUTPUT_DIR");
  const std::filesystem::path base = dir != nullptr ? dir : ::testing::TempDir();
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string owner = test != nullptr
                          ? std::string(test->test_suite_name()) + "-" + test->name() + "-"
                          : std::string();
  for (char& c : owner) c = std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  return (base / ("fdit-viz-" + owner + name)).string();
}

std::uint64_t writeKnownTrace(const std::string& path, std::uint32_t batch_limit) {
  SliceFrame f = knownCorridor();
  const scene::Scene scene = scene::loadSceneFile("scenes/corridor-2d.yaml");
  trace::TraceWriter w(path, trace::makeHeader(scene, {"fdit", {}, 1, 1.0, batch_limit}));

  trace::BatchEvent b0;
  b0.added = recorded(f.samples.begin(), f.samples.begin() + 2);
  w.onBatch(b0);
  trace::BatchEvent b1;
  b1.iteration = 1;
  b1.batch = 1;
  b1.k = f.query->k;
  b1.wall_time = 0.01;
  b1.added = recorded(f.samples.begin() + 2, f.samples.end());
  w.onBatch(b1);

  trace::QueryEvent q = *f.query;
  q.iteration = 2;
  q.steps[0].step = 0;
  for (const auto& c : q.steps[0].charges) {
    if (c.sign > 0) q.neighbours.push_back(c.id);
  }
  w.onQuery(q);
  double cost_to_come = 0;
  for (const TreeEdge& e : f.tree) {
    trace::TreeEvent t;
    t.iteration = 3;
    t.batch = 1;
    t.parent = e.parent;
    t.child = e.child;
    t.edge_cost = distance(at(f, e.parent), at(f, e.child));
    t.cost_to_come = cost_to_come += t.edge_cost;  // only the path's edges chain, close enough
    w.onTree(t);
  }
  trace::SolutionEvent s;
  s.iteration = 4;
  s.batch = 1;
  s.wall_time = 0.03;
  s.first = true;
  s.path = f.path;
  for (std::size_t i = 0; i + 1 < f.path.size(); ++i) {
    s.cost += distance(at(f, f.path[i]), at(f, f.path[i + 1]));
  }
  w.onSolution(s);

  trace::BatchEvent b2;
  b2.iteration = 5;
  b2.batch = 2;
  b2.best_cost = s.cost;
  b2.k = f.query->k;
  b2.wall_time = 0.05;
  b2.pruned = {kPrunedInBatch2};
  b2.added = {{kAddedInBatch2, {0.8, 0.2}, true}};
  w.onBatch(b2);

  // Query 6 at vertex 23 (in the corridor): a ball of its four nearest, then an ellipse.
  f.query->centre = at(f, 23).vector();
  trace::QueryEvent later;
  later.iteration = 6;
  later.batch = 2;
  later.query = kLaterQuery;
  later.vertex = 23;
  later.centre = at(f, 23).vector();
  later.k = 3;
  later.elliptical = true;
  for (std::uint32_t step = 0; step < 2; ++step) {
    trace::RefinementStep r;
    r.step = step;
    r.direction = step == 0 ? std::vector<double>{1, 1} : std::vector<double>{1, 0.2};
    r.ellipsoid.v = step == 0 ? std::vector<double>{1, 1} : std::vector<double>{2.2, 1 / 2.2};
    r.ellipsoid.radius = step == 0 ? 0.21 : 0.12;
    if (step == 0) {
      r.charges = {{21, -1, 0, 0, {}}, {16, -1, 0, 0, {}}, {2, 1, 0, 0, {}}};
    } else {
      r.charges = {{16, -1, 0, 0, {}}, {2, 1, 0, 0, {}}, {14, 1, 0, 0, {}}};
    }
    fillForces(f, r);
    later.steps.push_back(r);
  }
  later.chosen_step = 1;
  later.neighbours = {2, 14};
  w.onQuery(later);

  trace::EndEvent end;
  end.iteration = 7;
  end.batch = 2;
  end.reason = "batch limit";
  end.wall_time = 0.06;
  end.best_cost = s.cost;
  w.onEnd(end);
  w.close();
  return w.events();
}

}  // namespace fdit::viz::test
