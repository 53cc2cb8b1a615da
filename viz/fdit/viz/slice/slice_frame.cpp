#include "fdit/viz/slice/slice_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "fdit/trace/sample_slots.h"

namespace fdit::viz {
namespace {

[[noreturn]] void fail(const std::string& message) {
  throw std::invalid_argument("slice frame: " + message);
}

// What a check names, built only when the check fails (a frame at a big run's end has some
// 70,000 samples and tree edges to check): a text, or a function that makes one.
template <class What>
std::string nameOf(const What& what) {
  if constexpr (std::is_invocable_v<const What&>) {
    return what();
  } else {
    return std::string(what);
  }
}

// A vector or a PointView.
template <class Point, class What>
void requirePoint(const Point& x, std::size_t n, const What& what) {
  if (x.size() != n) {
    fail(nameOf(what) + " has " + std::to_string(x.size()) + " coordinates, expected " +
         std::to_string(n) + " (the frame's dimension)");
  }
  for (double c : x) {
    if (!std::isfinite(c)) fail(nameOf(what) + " has a coordinate that is not a finite number");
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

void SliceFrame::addSample(trace::SampleId id, const std::vector<double>& x, bool valid) {
  const std::size_t used = points ? points->size() : 0;
  if (!points || points.use_count() > 1 || used + x.size() > points->capacity()) {
    auto fresh = std::make_shared<std::vector<double>>();
    fresh->reserve(std::max<std::size_t>(2 * (used + x.size()), 64));
    if (points) fresh->assign(points->begin(), points->end());
    for (FrameSample& s : samples) {
      if (points && s.x.data() >= points->data() && s.x.end() <= points->data() + used) {
        s.x = {fresh->data() + (s.x.data() - points->data()), s.x.size()};
      }
    }
    points = std::move(fresh);
  }
  const std::size_t offset = points->size();
  points->insert(points->end(), x.begin(), x.end());
  samples.push_back({id, {points->data() + offset, x.size()}, valid});
}

std::string stepName(std::size_t step, std::size_t count) {
  return "step " + std::to_string(step) + " of 0\u2013" + std::to_string(count > 0 ? count - 1 : 0);
}

bool isBallStep(const trace::RefinementStep& step) {
  const trace::Ellipsoid& e = step.ellipsoid;
  if (e.model != "axis") return false;
  return std::all_of(e.v.begin(), e.v.end(), [](double v) { return v == 1.0; });
}

std::vector<std::string> momentCaption(const SliceFrame& f) {
  auto format = [](const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return std::string(text);
  };
  std::vector<std::string> lines;
  if (!f.title.empty()) lines.push_back(f.title);
  const std::string dot = " \u00B7 ";
  const std::string when = f.time ? " (t = " + format("%.3g", *f.time) + " s)" : "";
  if (const trace::RefinementStep* step = f.currentStep()) {
    const trace::QueryEvent& q = *f.query;
    std::string where = "batch " + std::to_string(f.batch) + when + dot + "query " +
                        std::to_string(q.query) + " at vertex " + std::to_string(q.vertex) + dot +
                        stepName(f.step, q.steps.size());
    if (isBallStep(*step)) where += " (ball)";
    if (q.steps.size() > 1 && f.step == q.chosen_step) where += " (chosen)";
    lines.push_back(where);
    const std::string gap = "    ";
    lines.push_back("k = " + std::to_string(q.k) + gap +
                    "negatives = " + std::to_string(step->negatives) + gap +
                    "positives = " + std::to_string(step->positives) + gap +
                    "\u03A6 = " + format("%.2f", step->phi));
  } else {
    const auto invalid = std::count_if(f.samples.begin(), f.samples.end(),
                                       [](const FrameSample& s) { return !s.valid; });
    lines.push_back("batch " + std::to_string(f.batch) + when + dot +
                    std::to_string(f.samples.size()) + " samples (" + std::to_string(invalid) +
                    " invalid)" + dot + std::to_string(f.tree.size()) + " tree edges");
    lines.push_back(std::isfinite(f.best_cost) ? "best cost " + format("%.4g", f.best_cost)
                                               : "no solution yet");
  }
  return lines;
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

  // The samples' ids, in a flat table (no node per sample to allocate).
  trace::SampleSlots ids;
  const double* first = f.points ? f.points->data() : nullptr;
  const double* last = f.points ? first + f.points->size() : nullptr;
  for (std::size_t s = 0; s < f.samples.size(); ++s) {
    const trace::PointView& x = f.samples[s].x;
    const auto sample = [&] { return "sample " + std::to_string(f.samples[s].id); };
    if (x.size() > 0 && !(first && x.begin() >= first && x.end() <= last)) {
      fail(sample() + "'s point lies outside the frame's points");
    }
    requirePoint(x, n, sample);
    if (ids.find(f.samples[s].id))
      fail("sample id " + std::to_string(f.samples[s].id) + " appears twice");
    ids.insert(f.samples[s].id, s);
  }
  auto requireId = [&ids](trace::SampleId id, const auto& where) {
    if (!ids.find(id)) {
      fail(nameOf(where) + " names sample " + std::to_string(id) +
           ", which the frame's samples lack");
    }
  };
  for (std::size_t e = 0; e < f.tree.size(); ++e) {
    const auto edge = [e] { return "tree edge " + std::to_string(e); };
    requireId(f.tree[e].parent, edge);
    requireId(f.tree[e].child, edge);
  }
  for (std::size_t i = 0; i < f.path.size(); ++i)
    requireId(f.path[i], [i] { return "path entry " + std::to_string(i); });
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
      const std::string what = where + "charge " + std::to_string(c);  // a step's few charges
      requireId(charge.id, what);
      if (!charge.force.empty()) requirePoint(charge.force, n, what + "'s force");
      if (charge.sign != 1 && charge.sign != -1)
        fail(what + " has sign " + std::to_string(charge.sign) + ", expected +1 or -1");
    }
  }
}

}  // namespace fdit::viz
