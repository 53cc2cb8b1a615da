#include "fdit/viz/arm3d/trace_configurations.h"

#include <algorithm>

#include "fdit/common/input_error.h"
#include "fdit/common/usage_error.h"
#include "fdit/viz/replay/trace_frames.h"

namespace fdit::viz {
namespace {

std::string describeBoxWorld(const scene::Scene& scene) {
  return "'" + scene.name + "' (an R^" + std::to_string(scene.dimension) + " box world)";
}

}  // namespace

TraceConfigurations::TraceConfigurations(const std::string& path) : path_(path) {
  // TraceFrames opens and indexes the trace and rebuilds its scene, with the messages every
  // renderer gives; the run's final state then comes from the index's replay log, without
  // reading the trace's queries.
  TraceFrames frames(path);
  header_ = frames.header();
  scene_ = frames.scene();
  warnings_ = frames.warnings();
  truncated_ = frames.index().truncated();
  if (!scene_.robot) {
    throw InputError({path}, "the trace records a run on " + describeBoxWorld(scene_) +
                                 ", not a robot scene; render3d draws robot scenes (fdit render "
                                 "draws box worlds)");
  }
  trace::ReplayCheckpoints checkpoints(frames.index(), path);
  state_ = checkpoints.before(frames.index().records());
}

std::string TraceConfigurations::cutNote() const {
  return truncated_ ? " (the trace is truncated: only its first " +
                          std::to_string(state_.records()) + " records are whole)"
                    : "";
}

TraceSolution TraceConfigurations::solution(std::size_t number) const {
  const auto& all = state_.solutions();
  if (all.empty()) {
    throw UsageError(path_ + " holds no solution" +
                     (truncated_ ? cutNote() : " (the run found none)") +
                     ", so there is no path to draw");
  }
  if (number > all.size()) {
    throw UsageError(path_ + " holds " + std::to_string(all.size()) + " solutions (1.." +
                     std::to_string(all.size()) + "), so no solution " + std::to_string(number) +
                     cutNote());
  }
  const std::size_t n = number == 0 ? all.size() : number;
  const trace::SolutionEvent& e = all[n - 1];
  TraceSolution s;
  s.number = n;
  s.of = all.size();
  s.wall_time = e.wall_time;
  s.cost = e.cost;
  s.batch = e.batch;
  s.ids = e.path;
  for (trace::SampleId id : e.path) {
    // ReplayState accepted the solution, so every id names a sample a batch added.
    s.path.push_back(state_.point(*state_.sample(id)).vector());
  }
  return s;
}

std::size_t TraceConfigurations::invalidCount() const {
  const auto& all = state_.samples();
  return static_cast<std::size_t>(
      std::count_if(all.begin(), all.end(), [](const trace::SampleState& s) { return !s.valid; }));
}

TraceSample TraceConfigurations::sample(trace::SampleId id) const {
  const trace::SampleState* s = state_.sample(id);
  if (!s) {
    trace::SampleId largest = 0;
    for (const trace::SampleState& x : state_.samples()) largest = std::max(largest, x.id);
    throw UsageError(path_ + " has no sample " + std::to_string(id) + "; " +
                     (state_.samples().empty()
                          ? std::string("it records none")
                          : "its " + std::to_string(state_.samples().size()) +
                                " samples have ids 0.." + std::to_string(largest)) +
                     cutNote());
  }
  return {s->id, state_.point(*s).vector(), s->valid, s->batch_added};
}

}  // namespace fdit::viz
