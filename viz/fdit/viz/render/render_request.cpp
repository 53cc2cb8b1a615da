#include "fdit/viz/render/render_request.h"

#include <algorithm>
#include <sstream>

#include "fdit/common/usage_error.h"
#include "fdit/viz/render/option_text.h"
#include "fdit/viz/replay/trace_frames.h"
#include "fdit/viz/slice/slice_figure.h"

namespace fdit::viz {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// "(a)", "(b)", ... as the paper letters its panels (numbers past "(z)").
std::string panelLabel(std::size_t i) {
  return "(" + (i < 26 ? std::string(1, static_cast<char>('a' + i)) : std::to_string(i + 1)) + ")";
}

// The most a --window may magnify the run's bounds: beyond it the bounds and samples lie so
// many pixels away that Cairo's fixed-point coordinates overflow ("invalid matrix") or its
// dashed strokes take minutes.
constexpr double kMaxZoom = 1e9;

}  // namespace

void checkFits(const FigureOptions& o, const scene::Scene& scene) {
  const std::size_t n = scene.dimension;
  if (o.window) {
    double extent = 0;
    for (std::size_t a = 0; a < n; ++a) extent = std::max(extent, scene.upper[a] - scene.lower[a]);
    const double span =
        std::min(o.window->upper.x - o.window->lower.x, o.window->upper.y - o.window->lower.y);
    if (!(span * kMaxZoom >= extent)) {
      std::ostringstream m;
      m.precision(6);
      m << "--window spans " << span << ", less than 1/" << kMaxZoom << " of the run's bounds ("
        << extent << " along their widest axis): a plot that "
        << "magnified draws nothing it could show; widen the window";
      throw UsageError(m.str());
    }
  }
  if (o.axes && (o.axes->first >= n || o.axes->second >= n)) {
    throw UsageError("--dims " + std::to_string(o.axes->first) + "," +
                     std::to_string(o.axes->second) + " does not fit the run: it is " +
                     std::to_string(n) + "-D, so the axes are 0.." + std::to_string(n - 1));
  }
  if (o.through && o.through->size() != n) {
    throw UsageError("--through has " + std::to_string(o.through->size()) +
                     " coordinates; the run is " + std::to_string(n) + "-D");
  }
}

ImageFormat imageFormatOf(const std::string& path) {
  if (endsWith(path, ".png")) return ImageFormat::kPng;
  if (endsWith(path, ".svg")) return ImageFormat::kSvg;
  if (endsWith(path, ".pdf")) return ImageFormat::kPdf;
  if (endsWith(path, ".html")) return ImageFormat::kHtml;
  throw UsageError("the output " + (path.empty() ? std::string("(none given)") : path) +
                   " must end in .png, .svg, .pdf or .html");
}

namespace {

std::string numberedFileName(const std::string& out, const char* what, std::uint64_t n) {
  const auto dot = out.rfind('.');
  return out.substr(0, dot) + "-" + what + std::to_string(n) + out.substr(dot);
}

}  // namespace

std::string stepFileName(const std::string& out, std::size_t step) {
  return numberedFileName(out, "step", step);
}

std::string batchFileName(const std::string& out, std::uint32_t batch) {
  return numberedFileName(out, "batch", batch);
}

std::vector<std::size_t> stepsToDraw(const SliceFrame& frame, const RenderRequest& r) {
  const std::size_t count = frame.query->steps.size();
  std::vector<std::size_t> steps = r.steps;
  if (steps.empty()) {
    for (std::size_t s = 0; s < count; ++s) steps.push_back(s);
  }
  for (std::size_t s : steps) {
    if (s >= count) {
      throw UsageError("query " + std::to_string(frame.query->query) + " of " + r.trace + " has " +
                       std::to_string(count) + " refinement steps (0.." +
                       std::to_string(count - 1) + "), so --steps cannot draw step " +
                       std::to_string(s));
    }
  }
  return steps;
}

std::vector<SliceFrame> rowFrames(const SliceFrame& frame, const RenderRequest& r) {
  std::vector<SliceFrame> panels;
  for (std::size_t s : stepsToDraw(frame, r)) {
    panels.push_back(frame);
    panels.back().step = s;
    const std::string label = panelLabel(panels.size() - 1);
    panels.back().title = r.title.empty() ? label : label + " " + r.title;
  }
  return panels;
}

SliceFrame requestedFrame(TraceFrames& frames, const RenderRequest& r) {
  if (r.moment != Moment::Kind::kQuery &&
      (r.pick || r.query || r.step || r.all_steps || r.row || !r.steps.empty())) {
    throw UsageError(
        "--step, --steps, --all-steps, --row and --pick belong to a query moment, not to --" +
        std::string(r.moment == Moment::Kind::kBatch  ? "batch"
                    : r.moment == Moment::Kind::kTime ? "time"
                                                      : "final"));
  }
  if (r.all_steps && r.step) throw UsageError("--all-steps draws every step; drop --step");
  if (r.row && r.step) {
    throw UsageError(
        "--row draws the query's steps side by side; choose them with --steps, "
        "not --step");
  }
  if (r.row && r.all_steps) {
    throw UsageError("--row (one file) and --all-steps (a file a step) exclude each other");
  }
  if (!r.steps.empty() && !r.row && !r.all_steps) {
    throw UsageError("--steps chooses the steps that --row or --all-steps draws; give one");
  }
  checkFits(r.figure, frames.scene());
  Moment moment;
  moment.kind = r.moment;
  moment.batch = r.batch;
  moment.time = r.time;
  if (r.moment == Moment::Kind::kQuery) {
    if (r.pick) {
      const auto picked = pickQuery(frames.trace(), *r.pick);
      if (!picked) {
        throw UsageError(r.trace + " has no query that --pick " + pickRuleName(*r.pick) +
                         " accepts (none was refined past its first step)");
      }
      moment.query = *picked;
    } else if (r.query) {
      moment.query = *r.query;
    } else {
      throw UsageError("a query moment needs --query N or --pick RULE");
    }
    moment.step = r.step.value_or(0);
  }
  SliceFrame frame = frames.frame(moment);
  frame.title = r.title;
  if (frame.query && !r.step) frame.step = frame.query->chosen_step;
  return frame;
}

}  // namespace fdit::viz
