// A request written back as its command line: what the gallery prints under a figure and the
// inspector offers as "the same figure as a file". A file of its own, apart from the drawing
// (render_request.cpp), so the web inspector has it without Cairo.

#include <cmath>
#include <string>
#include <vector>

#include "fdit/viz/render/option_text.h"
#include "fdit/viz/render/render_request.h"

namespace fdit::viz {

std::vector<std::string> renderArguments(const RenderRequest& r) {
  std::vector<std::string> a{r.trace};
  // A value that starts with '-' (-tree, -0.5) would read as an option: join it to its flag.
  auto add = [&a](const char* flag, const std::string& value) {
    if (!value.empty() && value[0] == '-') {
      a.push_back(std::string(flag) + "=" + value);
    } else {
      a.push_back(flag);
      a.push_back(value);
    }
  };
  switch (r.moment) {
    case Moment::Kind::kFinal:
      break;
    case Moment::Kind::kBatch:
      if (r.all_batches) {
        a.push_back("--all-batches");
      } else {
        add("--batch", std::to_string(r.batch));
      }
      break;
    case Moment::Kind::kTime:
      add("--time", formatNumber(r.time));
      break;
    case Moment::Kind::kQuery:
      if (r.pick) {
        add("--pick", pickRuleName(*r.pick));
      } else if (r.query) {
        add("--query", std::to_string(*r.query));
      }
      if (r.step) add("--step", std::to_string(*r.step));
      if (r.all_steps) a.push_back("--all-steps");
      if (r.row) a.push_back("--row");
      if (!r.steps.empty()) add("--steps", formatSteps(r.steps));
      break;
  }
  const FigureOptions& o = r.figure;
  const FigureOptions defaults;
  if (o.axes) add("--dims", std::to_string(o.axes->first) + "," + std::to_string(o.axes->second));
  if (o.through) add("--through", formatNumbers(*o.through));
  if (o.slab_half_width) add("--slab", formatNumber(*o.slab_half_width));
  if (o.off_slab != defaults.off_slab) add("--off-slab", offSlabName(o.off_slab));
  if (o.zoom != defaults.zoom) add("--zoom", zoomName(o.zoom));
  if (o.window) {
    add("--window", formatNumbers({o.window->lower.x, o.window->lower.y, o.window->upper.x,
                                   o.window->upper.y}));
  }
  if (o.arrow_scaling != defaults.arrow_scaling) add("--arrows", arrowScalingName(o.arrow_scaling));
  if (o.arrow_decades) add("--arrow-decades", formatNumber(*o.arrow_decades));
  const std::string layers = formatLayers(o.layers);
  if (!layers.empty()) add("--layers", layers);
  if (o.page.width != defaults.page.width || o.page.height != defaults.page.height) {
    // A page laid out in fractional units is drawn by the command at whole pixels.
    auto px = [](double side) { return std::to_string(std::lround(side)); };
    add("--size", px(o.page.width) + "x" + px(o.page.height));
  }
  if (o.font_scale != defaults.font_scale) add("--font-scale", formatNumber(o.font_scale));
  if (r.dpi != 96) add("--dpi", formatNumber(r.dpi));
  if (!r.title.empty()) add("--title", r.title);
  add("--out", r.out);
  return a;
}

}  // namespace fdit::viz
