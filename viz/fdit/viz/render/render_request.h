#pragma once

// What `fdit render` draws, as one value: which trace, which moment (or a rule that picks the
// query), the figure's options and the output file. The command line and the gallery's recipes
// both fill it; renderArguments() writes it back as the command line that asks for it, so a
// gallery can print the exact command behind every figure.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fdit/viz/replay/moment.h"
#include "fdit/viz/replay/query_pick.h"
#include "fdit/viz/slice/figure_options.h"
#include "fdit/viz/slice/slice_frame.h"

namespace fdit::viz {

struct RenderRequest {
  std::string trace;
  // FILE.png, FILE.svg or FILE.pdf; with all_steps, FILE-stepS.png for each step S (with row, one
  // FILE: figure.page is then each panel's size). FILE.html: one page that steps through the frames
  // (all_steps, all_batches, or the one moment).
  std::string out;

  Moment::Kind moment = Moment::Kind::kFinal;
  std::uint32_t batch = 0;             // kBatch
  double time = 0;                     // kTime
  std::optional<std::uint64_t> query;  // kQuery: the number, or
  std::optional<PickRule> pick;        // kQuery: a rule that finds it
  std::optional<std::size_t> step;     // kQuery: default the chosen step
  bool all_steps = false;              // kQuery: one file per refinement step
  bool row = false;  // kQuery: the steps side by side in one file, one legend (Fig. 3's layout)
  bool all_batches = false;  // kBatch: the state after every batch, one file each (FILE-batchB)
  std::vector<std::size_t> steps;  // all_steps or row: these steps, in this order (default: all)

  FigureOptions figure;
  double dpi = 96;    // PNG only: pixels = px * dpi / 96 (a PDF is 72 pt per 96 px)
  std::string title;  // first caption line
};

// Output formats by the file's extension.
enum class ImageFormat { kPng, kSvg, kPdf, kHtml };
// UsageError unless `path` ends in .png, .svg, .pdf or .html.
ImageFormat imageFormatOf(const std::string& path);
// FILE.png -> FILE-step2.png, FILE-batch3.png.
std::string stepFileName(const std::string& out, std::size_t step);
std::string batchFileName(const std::string& out, std::uint32_t batch);

struct RenderResult {
  std::vector<std::string> files;      // written, in order
  std::vector<std::string> warnings;   // truncated trace, parts left out, ...
  std::optional<std::uint64_t> query;  // the query drawn (picked or given)
};

class TraceFrames;

// UsageError, in the command line's words, unless the figure's axes and slice point fit the
// run's scene and its --window magnifies the scene's bounds no more than a plot can draw.
void checkFits(const FigureOptions& options, const scene::Scene& scene);

// The frame the request names: its query found by the pick rule when it has one, the step
// the chosen one when none is given, the title set. Errors as renderTrace's.
SliceFrame requestedFrame(TraceFrames& frames, const RenderRequest& request);

// The steps --all-steps or --row draws from `frame`'s query: those the request lists (else
// every one), each checked against the query (UsageError).
std::vector<std::size_t> stepsToDraw(const SliceFrame& frame, const RenderRequest& request);
// The panels --row draws: `frame` at each of those steps, titled "(a)", "(b)", ... (before
// the request's title).
std::vector<SliceFrame> rowFrames(const SliceFrame& frame, const RenderRequest& request);

// Draws what the request asks for. UsageError for a request the trace cannot satisfy (no such
// query, step or batch; axes or a slice point that do not fit its dimension), InputError for a
// bad trace; a truncated trace draws what it holds and warns.
RenderResult renderTrace(const RenderRequest& request);

// The arguments after `fdit render` that make the same request, options left at their
// defaults omitted, in a fixed order.
std::vector<std::string> renderArguments(const RenderRequest& request);

}  // namespace fdit::viz
