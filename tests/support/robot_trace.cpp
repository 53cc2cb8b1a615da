#include "support/robot_trace.h"

#include <cmath>

#include "fdit/trace/header.h"
#include "fdit/trace/trace_writer.h"
#include "support/robot_fixture.h"

namespace fdit::robot::testing {

const Joints kValidMid = {-0.1, 1.0, 0.5, 0, -2.0, 0, 2.6, 0};
const Joints kFoldedWrist = {0, 0, 0, 0, -1.5, 0, 0.02, 0};
const Joints kIntoContainer = {0.1, 0.3, 0.2, 0, -2.3, 0, 2.5, -0.5};
const Joints kOtherMid = {-0.15, 0.9, 0.6, 0, -2.1, 0, 2.7, 0.2};

namespace {

double length(const std::vector<Joints>& path) {
  double total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    double d = 0;
    for (std::size_t k = 0; k < path[i].size(); ++k) {
      d += (path[i][k] - path[i - 1][k]) * (path[i][k] - path[i - 1][k]);
    }
    total += std::sqrt(d);
  }
  return total;
}

trace::SolutionEvent solution(std::uint32_t batch, double time, bool first,
                              std::vector<trace::SampleId> ids, const std::vector<Joints>& path) {
  trace::SolutionEvent s;
  s.iteration = batch + 1;
  s.batch = batch;
  s.wall_time = time;
  s.first = first;
  s.path = std::move(ids);
  s.cost = length(path);
  return s;
}

}  // namespace

std::uint64_t writeShelfTrace(const std::string& path) {
  const scene::Scene& scene = shelfScene();
  trace::TraceWriter w(path, trace::makeHeader(scene, {"fdit", {}, 7, 1.0, 2}),
                       {trace::TraceDetail::kSummary});
  trace::BatchEvent b0;
  b0.added = {{0, scene.start, true}, {1, scene.goal, true}};
  w.onBatch(b0);
  trace::BatchEvent b1;
  b1.iteration = 1;
  b1.batch = 1;
  b1.wall_time = 0.01;
  b1.added = {{2, kValidMid, true}, {3, kFoldedWrist, false}, {4, kIntoContainer, false}};
  w.onBatch(b1);
  w.onSolution(solution(1, 0.02, true, {0, 2, 1}, {scene.start, kValidMid, scene.goal}));
  trace::BatchEvent b2;
  b2.iteration = 3;
  b2.batch = 2;
  b2.wall_time = 0.03;
  b2.added = {{5, kOtherMid, true}};
  w.onBatch(b2);
  w.onSolution(solution(2, 0.04, false, {0, 5, 1}, {scene.start, kOtherMid, scene.goal}));
  trace::EndEvent end;
  end.iteration = 5;
  end.batch = 2;
  end.reason = "batch limit";
  end.wall_time = 0.05;
  w.onEnd(end);
  w.close();
  return w.events();
}

void writeBoxWorldTrace(const std::string& path) {
  const scene::Scene scene = scene::loadSceneFile("scenes/corridor-2d.yaml");
  trace::TraceWriter w(path, trace::makeHeader(scene, {"fdit", {}, 1, 1.0, 1}));
  trace::BatchEvent b0;
  b0.added = {{0, scene.start, true}, {1, scene.goal, true}};
  w.onBatch(b0);
  w.close();
}

}  // namespace fdit::robot::testing
