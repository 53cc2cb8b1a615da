#include "fdit/viz/replay/trace_frames.h"

#include <algorithm>
#include <cmath>

#include "fdit/common/input_error.h"
#include "fdit/common/populate_pages.h"
#include "fdit/common/usage_error.h"
#include "fdit/robot/robot_task.h"
#include "fdit/scene/scene_file.h"
#include "fdit/trace/replay.h"

namespace fdit::viz {
namespace {

scene::Scene rebuildScene(const std::string& path, const trace::Header& h) {
  if (h.scene_yaml.empty()) {
    throw InputError({path},
                     "the trace embeds no scene (its header's scene_yaml is empty), so "
                     "there is nothing to draw its samples against");
  }
  scene::Scene scene;
  try {
    scene = scene::loadSceneText(h.scene_yaml, path + " (embedded scene)");
  } catch (const InputError& e) {
    throw InputError({path},
                     "the scene embedded in the trace cannot be rebuilt: " + std::string(e.what()));
  }
  if (scene.dimension != h.dimension) {
    throw InputError({path}, "the embedded scene is " + std::to_string(scene.dimension) +
                                 "-D but the trace's header says " + std::to_string(h.dimension) +
                                 "-D");
  }
  if (scene.dimension < 2) {
    throw InputError({path}, "the run is 1-D; a slice figure needs at least 2 dimensions");
  }
  return scene;
}

// Where a query sits in the trace, in words for "it has no query N" messages.
std::string queryRange(const trace::TraceIndex& index) {
  const auto numbers = index.queryNumbers();
  if (numbers.empty()) return "it has no queries";
  return "its queries are " + std::to_string(numbers.front()) + ".." +
         std::to_string(numbers.back());
}

}  // namespace

TraceFrames::TraceFrames(const std::string& path, trace::IndexCache cache,
                         trace::ReplayCheckpoints::Keep keep)
    : path_(path),
      trace_(path, cache),
      checkpoints_(trace_.index(), path, keep),
      scene_(rebuildScene(path, trace_.header())) {
  if (trace_.index().truncated()) {
    warn(path + " is truncated after byte " + std::to_string(trace_.index().truncatedAt()) +
         (trace_.reader().compressed() ? " of the decompressed data" : "") + " (" +
         std::to_string(trace_.index().records()) +
         " whole records): drawing what those records describe");
  }
}

std::optional<double> TraceFrames::clock(const trace::ReplayState& state) const {
  if (header().batch_limit > 0) return std::nullopt;  // the same run on any machine: no clock
  return state.wallTime();
}

void TraceFrames::warn(const std::string& message) {
  if (std::find(warnings_.begin(), warnings_.end(), message) == warnings_.end()) {
    warnings_.push_back(message);
  }
}

trace::QueryEvent TraceFrames::query(std::uint64_t n) {
  if (!trace_.index().query(n)) {
    throw UsageError(path_ + " has no query " + std::to_string(n) + "; " +
                     queryRange(trace_.index()) +
                     (trace_.index().truncated() ? " (the trace is truncated)" : ""));
  }
  return trace_.readQuery(n);
}

SliceFrame TraceFrames::frame(const Moment& m) {
  trace::ReplayState state;
  try {
    SliceFrame f = frameAt(m, state);
    // The frame shares the state's points and copied the rest: the state becomes the
    // checkpoint at this moment, so the next query or batch replays from here, uncopied.
    checkpoints_.keepMoment(std::move(state));
    return f;
  } catch (const trace::ReplayError& e) {
    throw InputError({path_}, "record " + std::to_string(state.records()) +
                                  " contradicts the records before it: " + e.what());
  }
}

SliceFrame TraceFrames::frameAt(const Moment& m, trace::ReplayState& state) {
  const trace::TraceIndex& index = trace_.index();
  const std::string tail = index.truncated() ? " (the trace is truncated)" : "";
  switch (m.kind) {
    case Moment::Kind::kFinal: {
      state = checkpoints_.before(index.records());
      SliceFrame f = frameOf(state);
      f.time = clock(state);
      return f;
    }
    case Moment::Kind::kBatch: {
      const auto& batches = index.batchEntries();
      if (batches.empty() || m.batch > batches.back().batch) {
        throw UsageError(path_ + " has no batch " + std::to_string(m.batch) + "; " +
                         (batches.empty()
                              ? std::string("it has no records")
                              : "its batches are 0.." + std::to_string(batches.back().batch)) +
                         tail);
      }
      if (index.truncated() && m.batch == batches.back().batch) {
        warn("batch " + std::to_string(m.batch) +
             " is the last in the truncated trace; its events may be cut short");
      }
      // Every record up to the first of a later batch.
      const auto later = std::find_if(batches.begin(), batches.end(),
                                      [&](const auto& b) { return b.batch > m.batch; });
      state = checkpoints_.before(later == batches.end() ? index.records() : later->seq);
      SliceFrame f = frameOf(state);
      f.time = clock(state);
      return f;
    }
    case Moment::Kind::kTime: {
      if (!(m.time >= 0)) {
        throw UsageError("the time must be 0 or more seconds, got " + std::to_string(m.time));
      }
      // Records without a time (queries, tree changes) belong to the last timed one before.
      state = checkpoints_.before(checkpoints_.firstTimedAfter(m.time));
      SliceFrame f = frameOf(state);
      f.time = m.time;
      return f;
    }
    case Moment::Kind::kQuery: {
      const auto at = index.query(m.query);
      if (!at) {
        throw UsageError(path_ + " has no query " + std::to_string(m.query) + "; " +
                         queryRange(index) + tail);
      }
      state = checkpoints_.before(at->seq);
      trace::QueryEvent q = trace_.readQuery(m.query);
      if (m.step >= q.steps.size()) {
        throw UsageError("query " + std::to_string(m.query) + " of " + path_ + " has " +
                         std::to_string(q.steps.size()) + " refinement steps (0.." +
                         std::to_string(q.steps.size() - 1) + "), so no step " +
                         std::to_string(m.step));
      }
      SliceFrame f = frameOf(state);
      f.batch = q.batch;
      f.query = std::move(q);
      f.step = m.step;
      if (trace_.header().detail == "summary") {
        warn(path_ + " is a summary trace: its queries record no charges, so no charge arrows");
      }
      return f;
    }
  }
  return {};
}

SliceFrame TraceFrames::frameOf(const trace::ReplayState& state) {
  SliceFrame f;
  f.lower = scene_.lower;
  f.upper = scene_.upper;
  f.start = scene_.start;
  f.goal = scene_.goal;
  if (scene_.robot) {
    // Joint space has no boxes to draw; the axes are the joints.
    const auto& model = scene_.robot->model;
    for (int j : model.variables()) {
      f.axis_names.push_back(model.joints()[static_cast<std::size_t>(j)].name);
    }
  } else {
    f.obstacles = scene_.obstacles;
  }
  f.batch = state.batch();

  // Whether a sample is drawn, from the state's own id table (no set of 70,000 ids to build).
  const auto alive = [&state](trace::SampleId id) {
    const trace::SampleState* s = state.sample(id);
    return s != nullptr && s->alive;
  };
  // The points stay where the replay put them: the frame shares the state's array (pruned
  // samples' points too, which no sample views) instead of copying each live one.
  f.points = state.points();
  f.samples.reserve(state.aliveCount());
  populateRoom(f.samples, state.aliveCount());  // one call, not a page fault every 4 KiB
  for (const trace::SampleState& s : state.samples()) {
    if (s.alive) f.samples.push_back({s.id, state.point(s), s.valid});
  }
  std::size_t dropped = 0;
  for (const auto& [parent, child] : state.treeEdges()) {
    if (!alive(parent)) {
      ++dropped;
      continue;
    }
    f.tree.push_back({parent, child});
  }
  if (dropped > 0) {
    warn(std::to_string(dropped) +
         " tree edges hang from pruned samples; they are left out of the figure");
  }
  if (const auto& best = state.best()) {
    const bool whole = std::all_of(best->path.begin(), best->path.end(),
                                   [&alive](trace::SampleId id) { return alive(id); });
    if (whole) {
      f.path = best->path;
    } else {
      warn("the best solution's path names pruned samples; the path is left out");
    }
    f.best_cost = best->cost;
  }
  return f;
}

}  // namespace fdit::viz
