#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fdit/scene/scene.h"
#include "fdit/trace/records/events.h"

namespace fdit::viz {

struct TreeEdge {
  trace::SampleId parent = trace::kNoSample;
  trace::SampleId child = trace::kNoSample;
};

// One moment of a run, as the slice figure draws it: the problem, the planner's state, and
// optionally one query and one of its refinement steps. Its fields are the trace's own
// records, so a replay fills it by copying: samples from the batches (less those pruned), tree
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
  std::vector<trace::Sample> samples;  // every live sample, valid and invalid
  std::vector<TreeEdge> tree;          // the forward tree
  std::vector<trace::SampleId> path;   // current solution, start to goal; empty: none yet
  double best_cost = std::numeric_limits<double>::infinity();  // informed set when finite

  // The query this moment shows, and which of its steps (an index into query->steps).
  std::optional<trace::QueryEvent> query;
  std::size_t step = 0;

  std::string title;  // optional first line of the caption
  // Seconds since the run began, shown in the caption when set. A replay leaves it out for a
  // run with a batch limit (the deterministic mode), whose figures must not differ by machine.
  std::optional<double> time;

  std::size_t dimension() const { return lower.size(); }
  // The shown refinement step, or nullptr without a query.
  const trace::RefinementStep* currentStep() const { return query ? &query->steps[step] : nullptr; }
};

// Throws std::invalid_argument with one message naming the field and what was expected: a
// length that is not the dimension, a bound or box with lower > upper, a repeated sample id, an
// id the samples do not hold, a step index past the query's steps.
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
