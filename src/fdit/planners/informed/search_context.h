#pragma once

#include <vector>

#include "fdit/planners/informed/vertex.h"

namespace fdit::planners {

// What the search needs from the world around it: collision checking, informed sampling, the
// goal region, the clock and where solutions go. The OMPL planner provides it; tests can fake
// it. Keeping OMPL out of the search keeps the search small and cheap to rebuild.
class SearchContext {
 public:
  virtual ~SearchContext() = default;
  virtual bool isStateValid(const double* x) = 0;
  // The full check of a straight motion (a is known valid).
  virtual bool isMotionValid(const double* a, const double* b) = 0;
  // Draws a sample from the informed set of `max_cost` (the whole space while it is
  // infinite); false when the sampler gives up.
  virtual bool sampleInformed(double* x, double max_cost) = 0;
  virtual double informedMeasure(double max_cost) = 0;
  virtual bool isInGoalRegion(const double* x) = 0;
  // The length of one effort unit: a motion of length d costs ceil(d / segmentLength()) checks.
  virtual double segmentLength() const = 0;
  virtual bool shouldStop() = 0;
  virtual double wallTime() = 0;  // seconds since the run began
  // A new best solution: vertex ids from a start to a goal, and its cost.
  virtual void onSolution(const std::vector<VertexId>& path, double cost,
                          const class SearchGraph& graph) = 0;
};

}  // namespace fdit::planners
