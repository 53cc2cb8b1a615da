#include <CLI/CLI.hpp>
#include <iostream>
#include <stdexcept>

#include "commands.h"
#include "fdit/cli/number_checks.h"
#include "fdit/common/usage_error.h"
#include "fdit/viz/render/option_text.h"
#include "fdit/viz/render/render_request.h"
#include "programs.h"

namespace fdit::cli {
namespace {

using namespace fdit::viz;

// The option values as typed; turned into a RenderRequest once CLI11 has them all.
struct RenderOptions {
  std::string trace, out;
  std::optional<std::uint64_t> query;
  std::optional<std::size_t> step;
  std::optional<std::uint32_t> batch;
  std::optional<double> time;
  bool final = false, all_steps = false, row = false, all_batches = false;
  std::string steps, pick, dims, through, off_slab, zoom, window, arrows, layers, size, title;
  std::optional<double> slab, arrow_decades, font_scale, dpi;
};

RenderRequest requestOf(const RenderOptions& o) {
  RenderRequest r;
  r.trace = o.trace;
  r.out = o.out;
  if (o.batch || o.all_batches) {
    r.moment = Moment::Kind::kBatch;
    r.batch = o.batch.value_or(0);
    r.all_batches = o.all_batches;
  } else if (o.time) {
    r.moment = Moment::Kind::kTime;
    r.time = *o.time;
  } else if (o.query || !o.pick.empty() || o.step || o.all_steps || o.row || !o.steps.empty()) {
    r.moment = Moment::Kind::kQuery;
  }
  r.query = o.query;
  if (!o.pick.empty()) r.pick = parsedOption("--pick", o.pick, parsePickRule);
  r.step = o.step;
  r.all_steps = o.all_steps;
  r.row = o.row;
  if (!o.steps.empty()) r.steps = parsedOption("--steps", o.steps, parseSteps);

  FigureOptions& f = r.figure;
  if (!o.dims.empty()) f.axes = parsedOption("--dims", o.dims, parseAxes);
  if (!o.through.empty()) f.through = parsedOption("--through", o.through, parseNumbers);
  f.slab_half_width = o.slab;
  if (!o.off_slab.empty()) f.off_slab = parsedOption("--off-slab", o.off_slab, parseOffSlab);
  if (!o.zoom.empty()) f.zoom = parsedOption("--zoom", o.zoom, parseZoom);
  if (!o.window.empty()) f.window = parsedOption("--window", o.window, parseWindow);
  if (!o.arrows.empty()) f.arrow_scaling = parsedOption("--arrows", o.arrows, parseArrowScaling);
  f.arrow_decades = o.arrow_decades;
  if (!o.layers.empty()) {
    f.layers =
        parsedOption("--layers", o.layers, [](const std::string& t) { return parseLayers(t); });
  }
  if (!o.size.empty()) f.page = parsedOption("--size", o.size, parsePageSize);
  if (o.font_scale) f.font_scale = *o.font_scale;
  if (o.dpi) r.dpi = *o.dpi;
  r.title = o.title;
  return r;
}

void runRender(const RenderOptions& o) {
  const RenderResult result = renderTrace(requestOf(o));
  for (const std::string& w : result.warnings) std::cerr << "fdit: warning: " << w << "\n";
  for (const std::string& file : result.files) std::cout << file << "\n";
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = addCommand(app, "render");
  cmd->add_option("trace", o->trace, "Trace file (.jsonl, .jsonl.zst, .fdtrace, .fdtrace.zst)")
      ->required();
  cmd->add_option("--out", o->out,
                  "Image to write: FILE.png, FILE.svg or FILE.pdf (vector, for a paper); "
                  "FILE.html: one page that steps through the frames (--all-steps, --all-batches)")
      ->required();

  auto* moments = cmd->add_option_group("moment", "Which moment (default: --final)");
  auto* query = moments->add_option("--query", o->query, "Query N, with one of its steps")
                    ->check(cli::wholeNumber(0));
  auto* pick =
      moments->add_option("--pick", o->pick, "Find the query by a rule: " + pickRuleNames());
  moments
      ->add_option("--step", o->step,
                   "Refinement step S of the query, 0-based (default: "
                   "the chosen step, whose charges became the neighbours)")
      ->check(cli::wholeNumber(0, std::numeric_limits<std::uint32_t>::max()));
  moments->add_flag("--all-steps", o->all_steps,
                    "One image per step of the query: FILE-step0.png, FILE-step1.png, ...");
  moments->add_flag("--row", o->row,
                    "The query's steps side by side in one image over one legend, on one arrow "
                    "scale (the paper's Fig. 3); --size is each panel's");
  moments->add_option("--steps", o->steps,
                      "With --row or --all-steps: these steps only, e.g. 0,2,4 (default: all)");
  auto* batch = moments->add_option("--batch", o->batch, "The state once batch B is done")
                    ->check(cli::wholeNumber(0, std::numeric_limits<std::uint32_t>::max()));
  auto* all_batches =
      moments->add_flag("--all-batches", o->all_batches,
                        "The state after every batch: FILE-batch1.png, ... (or one .html page)");
  auto* time =
      moments->add_option("--time", o->time, "The state at T seconds (batch and solution times)")
          ->check(cli::realNumber(RealRange::atLeast(0).orInfinity()));
  auto* final = moments->add_flag("--final", o->final, "The state at the end of the trace");
  query->excludes(pick);
  for (CLI::Option* a : {query, pick}) a->excludes(batch)->excludes(time)->excludes(final);
  batch->excludes(time)->excludes(final)->excludes(all_batches);
  for (CLI::Option* a : {query, pick, time, final}) a->excludes(all_batches);
  time->excludes(final);

  auto* look = cmd->add_option_group("figure", "What the figure shows and how");
  look->add_option("--dims", o->dims,
                   "The slice's two axes, i,j (default: where the ellipse "
                   "reaches furthest)");
  look->add_option("--through", o->through,
                   "The slice's point, n comma-separated numbers (default: the query vertex, "
                   "else the start)");
  look->add_option("--slab", o->slab,
                   "Half-width of the slab drawn in full (default: 5 % of "
                   "the mean extent)")
      ->check(cli::realNumber(RealRange::atLeast(0)));
  look->add_option("--off-slab", o->off_slab, "fade or hide samples off the slab");
  look->add_option("--zoom", o->zoom,
                   "bounds (default), query (the step's ellipse and charges) or steps (those of "
                   "every step: one window for a progression)");
  look->add_option("--window", o->window,
                   "Plot window x0,y0,x1,y1 in plane coordinates (--window=-1,... for a "
                   "negative first number)");
  look->add_option("--arrows", o->arrows, "Charge arrow lengths: log (default) or linear");
  look->add_option("--arrow-decades", o->arrow_decades, "Decades the log arrow scale spans")
      ->check(cli::realNumber({0, 300, true, false}));
  std::string names;
  for (const std::string& n : layerNames()) names += (names.empty() ? "" : ", ") + n;
  look->add_option("--layers", o->layers,
                   "-name,+name switch layers off/on (write --layers=-name,... so the list is "
                   "not read as an option); names alone switch on exactly those. Layers: " +
                       names + " (measures is off by default)");
  look->add_option("--size", o->size, "Page WIDTHxHEIGHT in px (default 1200x1200)");
  look->add_option("--font-scale", o->font_scale, "Text size factor (default 1)")
      ->check(cli::realNumber({0, 100, true, false}));
  look->add_option("--dpi", o->dpi, "PNG resolution: 96 is one pixel a px (default)")
      ->check(cli::realNumber({10, 2400}));
  look->add_option("--title", o->title, "A first caption line");
  cmd->callback([o] { runRender(*o); });
}

}  // namespace fdit::cli
