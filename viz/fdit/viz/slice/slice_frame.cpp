#include "fdit/viz/slice/slice_frame.h"

#include <cmath>
#include <stdexcept>
#include <unordered_set>

namespace fdit::viz {
namespace {

[[noreturn]] void fail(const std::string& message) {
  throw std::invalid_argument("slice frame: " + message);
}

void requirePoint(const std::vector<double>& x, std::size_t n, const std::string& what) {
  if (x.size() != n) {
    fail(what + " has " + std::to_string(x.size()) + " coordinates, expected " + std::to_string(n) +
         " (the frame's dimension)");
  }
  for (double c : x) {
    if (!std::isfinite(c)) fail(what + " has a coordinate that is not a finite number");
  }
}

void requireOrdered(const std::vector<double>& lower, const std::vector<double>& upper,
                    const std::string& what) {
  for (std::size_t i = 0; i < lower.size(); ++i) {
    if (!(lower[i] <= upper[i])) {
      fail(what + ": lower > upper on axis " + std::to_string(i));
    }
  }
}

}  // namespace

std::string stepName(std::size_t step, std::size_t count) {
  return "step " + std::to_string(step) + " of 0\u2013" + std::to_string(count > 0 ? count - 1 : 0);
}

void validateFrame(const SliceFrame& f) {
  const std::size_t n = f.dimension();
  if (n < 2) fail("the bounds have " + std::to_string(n) + " axes, expected at least 2");
  requirePoint(f.lower, n, "the lower bound");
  requirePoint(f.upper, n, "the upper bound");
  requireOrdered(f.lower, f.upper, "the bounds");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(f.lower[i] < f.upper[i])) fail("the bounds are empty along axis " + std::to_string(i));
  }
  for (std::size_t b = 0; b < f.obstacles.size(); ++b) {
    const std::string what = "obstacle " + std::to_string(b);
    requirePoint(f.obstacles[b].lower, n, what + " lower corner");
    requirePoint(f.obstacles[b].upper, n, what + " upper corner");
    requireOrdered(f.obstacles[b].lower, f.obstacles[b].upper, what);
  }
  requirePoint(f.start, n, "the start");
  requirePoint(f.goal, n, "the goal");
  if (!f.axis_names.empty() && f.axis_names.size() != n) {
    fail("axis_names has " + std::to_string(f.axis_names.size()) + " names, expected " +
         std::to_string(n));
  }

  std::unordered_set<trace::SampleId> ids;
  for (std::size_t s = 0; s < f.samples.size(); ++s) {
    requirePoint(f.samples[s].x, n, "sample " + std::to_string(f.samples[s].id));
    if (!ids.insert(f.samples[s].id).second) {
      fail("sample id " + std::to_string(f.samples[s].id) + " appears twice");
    }
  }
  auto requireId = [&ids](trace::SampleId id, const std::string& where) {
    if (ids.count(id) == 0) {
      fail(where + " names sample " + std::to_string(id) + ", which the frame's samples lack");
    }
  };
  for (std::size_t e = 0; e < f.tree.size(); ++e) {
    requireId(f.tree[e].parent, "tree edge " + std::to_string(e));
    requireId(f.tree[e].child, "tree edge " + std::to_string(e));
  }
  for (std::size_t i = 0; i < f.path.size(); ++i)
    requireId(f.path[i], "path entry " + std::to_string(i));
  if (!(f.best_cost > 0)) fail("best_cost must be positive (infinite while unsolved)");

  if (!f.query) return;
  const trace::QueryEvent& q = *f.query;
  requirePoint(q.centre, n, "the query's centre");
  if (f.step >= q.steps.size()) {
    fail("step " + std::to_string(f.step) + " is past the query's " +
         std::to_string(q.steps.size()) + " refinement steps");
  }
  // Every step, not only the shown one: a window may be fitted to all of them.
  for (std::size_t k = 0; k < q.steps.size(); ++k) {
    const trace::RefinementStep& step = q.steps[k];
    const std::string where =
        q.steps.size() > 1 ? "step " + std::to_string(k) + "'s " : "the step's ";
    if (!step.resultant.empty()) requirePoint(step.resultant, n, where + "resultant");
    for (std::size_t c = 0; c < step.charges.size(); ++c) {
      const trace::Charge& charge = step.charges[c];
      const std::string what = where + "charge " + std::to_string(c);
      requireId(charge.id, what);
      if (!charge.force.empty()) requirePoint(charge.force, n, what + "'s force");
      if (charge.sign != 1 && charge.sign != -1)
        fail(what + " has sign " + std::to_string(charge.sign) + ", expected +1 or -1");
    }
  }
}

}  // namespace fdit::viz
