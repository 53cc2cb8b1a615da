#include "fdit/inspect_cli/inspect_cli.h"

#include <CLI/CLI.hpp>

#include "fdit/cli/number_checks.h"
#include "fdit/viz/render/option_text.h"
#include "fdit/viz/replay/query_pick.h"

namespace fdit::cli {

void printInspectWarnings(std::ostream& out, const std::string& program,
                          const viz::TraceFrames& frames, const viz::InspectorFonts& fonts) {
  for (const std::string& w : frames.warnings()) {
    out << program << ": warning: " << w << "\n";
  }
  if (!fonts.warning.empty()) out << program << ": warning: " << fonts.warning << "\n";
}

void addInspectOptions(CLI::App& app, viz::InspectOptions& o) {
  app.add_option("trace", o.trace, "Trace file (.jsonl, .jsonl.zst, .fdtrace, .fdtrace.zst)")
      ->required();
  auto* moments = app.add_option_group("moment", "Where to start (default: the end of the run)");
  auto* query =
      moments->add_option("--query", o.query, "Query N, at its chosen step")->check(wholeNumber(0));
  auto* pick =
      moments->add_option("--pick", o.pick, "The query a rule finds: " + viz::pickRuleNames());
  moments->add_option("--step", o.step, "Refinement step S of the query, 0-based")
      ->check(wholeNumber(0, std::numeric_limits<std::uint32_t>::max()));
  auto* batch = moments->add_option("--batch", o.batch, "The state once batch B is done")
                    ->check(wholeNumber(0, std::numeric_limits<std::uint32_t>::max()));
  query->excludes(pick)->excludes(batch);
  pick->excludes(batch);

  auto* look = app.add_option_group("view", "What the slice shows");
  look->add_option("--dims", o.dims,
                   "The slice's two axes, i,j (default: where the ellipse reaches furthest)");
  std::string names;
  for (const std::string& n : viz::layerNames()) names += (names.empty() ? "" : ", ") + n;
  look->add_option("--layers", o.layers,
                   "-name,+name switch layers off/on from the inspector's (all but caption, "
                   "bars and measures); write --layers=-name,... Layers: " +
                       names);
  look->add_option("--zoom", o.zoom, "bounds (default), query or steps");
  look->add_option("--size", o.size, "Window or screenshot WIDTHxHEIGHT in px")
      ->capture_default_str();
  app.add_option("--screenshot", o.screenshot, "Write what the inspector shows to this PNG");
  app.add_option("--frames", o.frames,
                 "Frames to draw before the screenshot or exit (default: 3 for a screenshot; "
                 "a window runs until closed)")
      ->check(wholeNumber(1, 100000));
}

}  // namespace fdit::cli
