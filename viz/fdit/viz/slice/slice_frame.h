#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdit/scene/scene.h"
#include "fdit/trace/point_view.h"
#include "fdit/trace/records/events.h"

namespace fdit::viz {

// A live sample of a frame: its point a view of the frame's one array of coordinates
// (SliceFrame::points), so a frame of 70,000 samples holds two arrays, not an allocation a
// sample, and a replay hands its state's array over instead of copying each point.
struct FrameSample {
  trace::SampleId id = trace::kNoSample;
  trace::PointView x;  // into SliceFrame::points
  bool valid = true;
};

struct TreeEdge {
  trace::SampleId parent = trace::kNoSample;
  trace::SampleId child = trace::kNoSample;
};

// One moment of a run, as the slice figure draws it: the problem, the planner's state, and
// optionally one query and one of its refinement steps. Its fields are the trace's own
// records, so a replay fills it from them: samples from the batches (less those pruned), tree
// edges from tree events, the path from the last solution, the query as recorded. Everything
// refers to samples by id; `samples` must hold every id used (the start is id 0 and the goal
// id 1, both in batch 0).
struct SliceFrame {
  // The problem: bounds and obstacles of the scene, start and goal.
  std::vector<double> lower, upper;
  std::vector<validity::Box> obstacles;
  std::vector<double> start, goal;
  std::vector<std::string> axis_names;  // empty: x0, x1, ... (a robot scene: joint names)

  // The planner's state.
  std::uint32_t batch = 0;
  std::vector<FrameSample> samples;  // every live sample, valid and invalid
  // The coordinates the samples' points view (every sample's x lies in it), shared by the
  // copies of a frame (a row's panels) and never changed once another frame shares it.
  std::shared_ptr<std::vector<double>> points;
  std::vector<TreeEdge> tree;         // the forward tree
  std::vector<trace::SampleId> path;  // current solution, start to goal; empty: none yet
  double best_cost = std::numeric_limits<double>::infinity();  // informed set when finite

  // The query this moment shows, and which of its steps (an index into query->steps).
  std::optional<trace::QueryEvent> query;
  std::size_t step = 0;

  std::string title;  // optional first line of the caption
  // Seconds since the run began, shown in the caption when set. A replay leaves it out for a
  // run with a batch limit (the deterministic mode), whose figures must not differ by machine.
  std::optional<double> time;

  // Appends a sample whose point is a copy of `x` (a frame made by hand; a replay fills samples
  // and points at once). The points move to a fresh array when this one is shared or full, and
  // every sample's view follows them.
  void addSample(trace::SampleId id, const std::vector<double>& x, bool valid = true);

  std::size_t dimension() const { return lower.size(); }
  // The shown refinement step, or nullptr without a query.
  const trace::RefinementStep* currentStep() const { return query ? &query->steps[step] : nullptr; }
};

// Throws std::invalid_argument with one message naming the field and what was expected: a
// length that is not the dimension, a bound or box with lower > upper, a repeated sample id, an
// id the samples do not hold, a sample's point outside the frame's points, a step index past
// the query's steps.
void validateFrame(const SliceFrame& frame);

// How every figure, page and caption names a refinement step: counted from 0 as the trace,
// --step, file names and the inspector count them, "step 1 of 0–2" (of a query with three).
std::string stepName(std::size_t step, std::size_t count);

// The lines every figure of a moment starts its caption with (the 2D slices, the 3D view, the
// inspector): the title if any; for a query "batch B · query N at vertex V · step i of 0–n"
// (with "(ball)" and "(chosen)") and "k = …  negatives = …  positives = …  Φ = …"; else the
// batch with its sample and edge counts and the best cost.
std::vector<std::string> momentCaption(const SliceFrame& frame);
// Whether a step's search shape is the plain ball (step 0, or a force of zero).
bool isBallStep(const trace::RefinementStep& step);

}  // namespace fdit::viz
