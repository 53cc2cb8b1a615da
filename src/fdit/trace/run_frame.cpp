#include "fdit/trace/run_frame.h"

#include <cmath>

#include "fdit/common/value_text.h"

namespace fdit::trace {
namespace {

std::string interval(double lo, double hi) {
  return "[" + numberText(lo) + ", " + numberText(hi) + "]";
}

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d2 = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) d2 += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d2);
}

}  // namespace

RunFrame::RunFrame(const Header& header, const scene::Scene* embedded)
    : lower_(header.lower), upper_(header.upper) {
  if (embedded) {
    start_ = embedded->start;
    goal_ = embedded->goal;
    goal_tolerance_ = embedded->goal_tolerance;
  }
}

std::string RunFrame::sceneMismatch(const Header& header, const scene::Scene& embedded) {
  if (embedded.dimension != header.dimension) {
    return "the embedded scene is " + std::to_string(embedded.dimension) +
           "-D but the header says " + std::to_string(header.dimension) + "-D";
  }
  for (std::size_t a = 0; a < header.dimension; ++a) {
    if (embedded.lower[a] != header.lower[a] || embedded.upper[a] != header.upper[a]) {
      return "the embedded scene's bounds of axis " + std::to_string(a) + " are " +
             interval(embedded.lower[a], embedded.upper[a]) + " but the header's are " +
             interval(header.lower[a], header.upper[a]);
    }
  }
  return "";
}

std::string RunFrame::centreMismatch(const std::vector<double>& x) const {
  for (std::size_t a = 0; a < x.size() && a < lower_.size(); ++a) {
    if (!(x[a] >= lower_[a] && x[a] <= upper_[a])) {
      return "lies outside the header's bounds " + interval(lower_[a], upper_[a]) + " along axis " +
             std::to_string(a);
    }
  }
  return "";
}

std::string RunFrame::batchMismatch(const BatchEvent& b) const {
  const std::string not_this_run = "; the records are not of this header's run";
  for (std::size_t i = 0; i < b.added.size(); ++i) {
    const std::string out = centreMismatch(b.added[i].x);
    if (!out.empty()) {
      return "added[" + std::to_string(i) + "] (sample " + std::to_string(b.added[i].id) + ") " +
             pointText(b.added[i].x) + " " + out + not_this_run;
    }
  }
  if (b.batch != 0) return "";
  const Sample* start = nullptr;
  const Sample* goal = nullptr;
  for (const Sample& s : b.added) {
    if (s.id == 0) start = &s;
    if (s.id == 1) goal = &s;
  }
  if (!start || !goal) {
    return "batch 0 holds no sample " + std::string(start ? "1 (a goal)" : "0 (the start)") +
           "; it begins every run with the start and the goals";
  }
  if (start_ && start->x != *start_) {
    return "sample 0 " + pointText(start->x) + " is not the start " + pointText(*start_) +
           " of the embedded scene" + not_this_run;
  }
  if (goal_ && !(distance(goal->x, *goal_) <= goal_tolerance_)) {
    return "sample 1 " + pointText(goal->x) + " is not within the goal tolerance " +
           numberText(goal_tolerance_) + " of the embedded scene's goal " + pointText(*goal_) +
           not_this_run;
  }
  return "";
}

}  // namespace fdit::trace
