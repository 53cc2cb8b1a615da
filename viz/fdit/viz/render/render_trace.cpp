// Drawing a request into its files (PNG, SVG, PDF, an HTML stepper): `fdit render` and the
// gallery. Apart from the request itself (render_request.cpp), which the web inspector shares
// without the file writers and Cairo.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "fdit/common/output_file.h"
#include "fdit/common/usage_error.h"
#include "fdit/viz/render/html_stepper.h"
#include "fdit/viz/render/option_text.h"
#include "fdit/viz/render/render_request.h"
#include "fdit/viz/replay/trace_frames.h"
#include "fdit/viz/slice/cairo_output.h"
#include "fdit/viz/slice/slice_figure.h"
#include "fdit/viz/slice/slice_row.h"
#include "fdit/viz/slice/svg_canvas.h"

namespace fdit::viz {
namespace {

// A drawing's own refusal (a page too small for its text, ...) said about the file.
template <class Draw>
void write(const std::string& path, Draw draw) {
  try {
    draw(imageFormatOf(path));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("cannot draw ") + path + ": " + e.what());
  }
}

void write(const SliceFrame& frame, const RenderRequest& r, const std::string& path) {
  refuseOutputsOverInputs({{"--out", path}}, {{"the input trace", r.trace}});  // FILE-step0.png too
  write(path, [&](ImageFormat format) {
    if (format == ImageFormat::kPng) return writeSlicePng(frame, r.figure, path, r.dpi);
    if (format == ImageFormat::kPdf) return writeSlicePdf(frame, r.figure, path);
    writeSliceSvg(frame, r.figure, path);
  });
}

std::string format(const char* pattern, double v) {
  char text[48];
  std::snprintf(text, sizeof text, pattern, v);
  return text;
}

const char* const kDot = " \u00B7 ";

// What the stepper says above a frame: a query step with its k, negatives, positives and Φ, or
// a moment (`head`, e.g. "after batch 3") with the run's counts then.
std::string frameLabel(const SliceFrame& f, const std::string& head) {
  if (const trace::RefinementStep* s = f.currentStep()) {
    const trace::QueryEvent& q = *f.query;
    return "query " + std::to_string(q.query) + kDot + stepName(f.step, q.steps.size()) +
           (f.step == q.chosen_step ? " (chosen)" : "") + kDot + "k = " + std::to_string(q.k) +
           kDot + "negatives " + std::to_string(s->negatives) + kDot + "positives " +
           std::to_string(s->positives) + kDot + "\u03A6 = " + format("%.2f", s->phi);
  }
  std::size_t invalid = 0;
  for (const FrameSample& x : f.samples) invalid += x.valid ? 0 : 1;
  return head + kDot + std::to_string(f.samples.size()) + " samples (" + std::to_string(invalid) +
         " invalid)" + kDot + std::to_string(f.tree.size()) + " tree edges" + kDot +
         (std::isfinite(f.best_cost) ? "best cost " + format("%.4g", f.best_cost)
                                     : std::string("no solution yet"));
}

// The run a page shows, by what names it: "corridor-2d · fdit · seed 1".
std::string runName(const TraceFrames& frames) {
  const trace::Header& h = frames.header();
  const std::string scene = frames.scene().name.empty() ? h.scene_path : frames.scene().name;
  return scene + kDot + h.planner + kDot + "seed " + std::to_string(h.seed);
}

// The frames as one stepper page: each drawn to SVG text, labelled; titled by the run and what
// the page steps through (`what`), after the request's own title when it has one.
void writeStepper(const std::vector<std::pair<std::string, SliceFrame>>& frames,
                  const RenderRequest& r, const TraceFrames& trace, const std::string& what) {
  StepperPage page;
  page.title = runName(trace) + what;
  if (!r.title.empty()) page.title = r.title + " (" + page.title + ")";
  page.subtitle = "fdit render " + r.trace +
                  ": \u2190 \u2192, the buttons or the slider step through the frames; Home and "
                  "End go to the first and the last";
  write(r.out, [&](ImageFormat) {
    for (const auto& [label, frame] : frames) {
      const SliceFigure figure(frame, r.figure);
      std::ostringstream svg;
      writeSvg(svg, figure.page(), [&figure](Canvas& c) { figure.draw(c); });
      page.frames.push_back({label, svg.str()});
    }
  });
  writeHtmlStepper(r.out, page);
}

// A moment that is not a query's, in words: "after batch 3", "the end (batch 6)", "t = 0.2 s".
std::string momentName(const RenderRequest& r, const SliceFrame& f) {
  switch (r.moment) {
    case Moment::Kind::kBatch:
      return "after batch " + std::to_string(r.batch);
    case Moment::Kind::kTime:
      return "t = " + formatNumber(r.time) + " s (batch " + std::to_string(f.batch) + ")";
    default:
      return "the end (batch " + std::to_string(f.batch) + ")";
  }
}

// The frames of one query's steps drawn one by one (a stepper's frames, --all-steps files) share
// the widest log arrow scale any of them needs, as a row's panels do, so a force draws at one
// length in every frame. A request that names its decades keeps them.
RenderRequest withSharedArrowScale(const SliceFrame& frame, const std::vector<std::size_t>& steps,
                                   const RenderRequest& r) {
  RenderRequest shared = r;
  if (r.figure.arrow_decades) return shared;
  double decades = 0;
  SliceFrame f = frame;
  for (std::size_t s : steps) {
    f.step = s;
    decades = std::max(decades, SliceFigure(f, r.figure).arrowDecades());
  }
  if (decades > 0) shared.figure.arrow_decades = decades;
  return shared;
}

}  // namespace

RenderResult renderTrace(const RenderRequest& r) {
  const ImageFormat format = imageFormatOf(r.out);  // before the trace is read
  refuseOutputsOverInputs({{"--out", r.out}}, {{"the input trace", r.trace}});
  if (format == ImageFormat::kPng) {
    // What one panel costs; a --row's width is known, and checked, once its steps are.
    try {
      checkRasterSize(r.figure.page, r.dpi);
    } catch (const std::invalid_argument& e) {
      throw UsageError("--size " + formatNumber(r.figure.page.width) + "x" +
                       formatNumber(r.figure.page.height) + " at --dpi " + formatNumber(r.dpi) +
                       ": " + e.what());
    }
  }
  if (format == ImageFormat::kHtml && r.row) {
    throw UsageError(
        "--row draws one image; write it as .png or .svg (an .html page steps "
        "through --all-steps instead)");
  }
  // Every request but --all-batches draws one moment: no replay checkpoints to keep.
  TraceFrames frames(r.trace, trace::IndexCache::kBesideTrace,
                     r.all_batches ? trace::ReplayCheckpoints::Keep::kCheckpoints
                                   : trace::ReplayCheckpoints::Keep::kNone);
  RenderResult result;
  if (r.all_batches) {
    if (r.moment != Moment::Kind::kBatch || r.row || r.all_steps || r.step || !r.steps.empty() ||
        r.pick || r.query) {
      throw UsageError(
          "--all-batches draws the state after every batch; it takes no --query, "
          "--pick, --step(s), --time, --final, --row or --all-steps");
    }
    checkFits(r.figure, frames.scene());
    std::vector<std::pair<std::string, SliceFrame>> batches;
    for (std::uint32_t b : frames.index().batchNumbers()) {
      Moment m;
      m.kind = Moment::Kind::kBatch;
      m.batch = b;
      SliceFrame f = frames.frame(m);
      f.title = r.title;
      const std::string label = frameLabel(f, "after batch " + std::to_string(b));
      batches.emplace_back(label, std::move(f));
    }
    if (format == ImageFormat::kHtml) {
      const auto numbers = frames.index().batchNumbers();
      writeStepper(batches, r, frames,
                   ": the run batch by batch, " + std::to_string(numbers.front()) + "\u2013" +
                       std::to_string(numbers.back()));
      result.files.push_back(r.out);
    } else {
      for (std::size_t i = 0; i < batches.size(); ++i) {
        result.files.push_back(batchFileName(r.out, batches[i].second.batch));
        write(batches[i].second, r, result.files.back());
      }
    }
    result.warnings = frames.warnings();
    return result;
  }
  SliceFrame frame = requestedFrame(frames, r);
  if (frame.query) result.query = frame.query->query;
  if (format == ImageFormat::kHtml) {
    std::vector<std::pair<std::string, SliceFrame>> pages;
    RenderRequest drawn = r;
    if (r.all_steps) {
      const std::vector<std::size_t> steps = stepsToDraw(frame, r);
      drawn = withSharedArrowScale(frame, steps, r);
      for (std::size_t s : steps) {
        frame.step = s;
        pages.emplace_back(frameLabel(frame, ""), frame);
      }
    } else {
      pages.emplace_back(frameLabel(frame, momentName(r, frame)), frame);
    }
    const std::string what = frame.query ? kDot + std::string("query ") +
                                               std::to_string(frame.query->query) +
                                               (r.all_steps ? ": its refinement steps" : "")
                                         : ": " + momentName(r, frame);
    writeStepper(pages, drawn, frames, what);
    result.files.push_back(r.out);
  } else if (r.row) {
    const std::vector<SliceFrame> panels = rowFrames(frame, r);
    write(r.out, [&](ImageFormat f) {
      if (f == ImageFormat::kPng) return writeSliceRowPng(panels, r.figure, r.out, r.dpi);
      if (f == ImageFormat::kPdf) return writeSliceRowPdf(panels, r.figure, r.out);
      writeSliceRowSvg(panels, r.figure, r.out);
    });
    result.files.push_back(r.out);
  } else if (r.all_steps) {
    const std::vector<std::size_t> steps = stepsToDraw(frame, r);
    const RenderRequest drawn = withSharedArrowScale(frame, steps, r);
    for (std::size_t s : steps) {
      frame.step = s;
      result.files.push_back(stepFileName(r.out, s));
      write(frame, drawn, result.files.back());
    }
  } else {
    result.files.push_back(r.out);
    write(frame, r, r.out);
  }
  result.warnings = frames.warnings();
  return result;
}

}  // namespace fdit::viz
