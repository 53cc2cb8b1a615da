#include "fdit/viz/gallery/slice_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "fdit/viz/render/option_text.h"
#include "fdit/viz/render/render_request.h"
#include "fdit/viz/replay/trace_frames.h"
#include "fdit/viz/slice/slice_figure.h"

namespace fdit::viz::gallery {
namespace {

const std::vector<std::string> kSettings = {
    "query",  "step",    "steps",      "row",      "pick",  "batch",  "time",   "final",
    "dims",   "through", "slab",       "off_slab", "zoom",  "window", "arrows", "arrow_decades",
    "layers", "size",    "font_scale", "dpi",      "title", "format"};

std::string format(const char* pattern, double v) {
  char text[48];
  std::snprintf(text, sizeof text, pattern, v);
  return text;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : " \u2192 ") + item;
  return text;
}

class SlicePanel final : public Panel {
 public:
  SlicePanel(std::string stem, RenderRequest request, std::vector<std::string> extensions)
      : stem_(std::move(stem)), request_(std::move(request)), extensions_(std::move(extensions)) {}

  std::vector<std::vector<std::string>> commands(const RunFiles& run, const std::string& dir,
                                                 const FigureScale& scale) const override {
    std::vector<std::vector<std::string>> out;
    for (const std::string& ext : extensions_) {
      RenderRequest r = request_;
      r.trace = run.trace;
      if (!r.figure.arrow_decades && scale.arrow_decades && drawsChargeArrows()) {
        r.figure.arrow_decades = scale.arrow_decades;
      }
      r.out = (std::filesystem::path(dir) / (stem_ + ext)).string();
      std::vector<std::string> args = renderArguments(r);
      args.insert(args.begin(), "render");
      out.push_back(std::move(args));
    }
    return out;
  }

  std::vector<std::string> files(const std::string& dir) const override {
    std::vector<std::string> out;
    for (const std::string& ext : extensions_) {
      out.push_back((std::filesystem::path(dir) / (stem_ + ext)).string());
    }
    return out;
  }

  std::optional<double> arrowDecades(const RunFiles& run) const override {
    if (request_.figure.arrow_decades || !drawsChargeArrows()) return std::nullopt;
    RenderRequest r = request_;
    r.trace = run.trace;
    TraceFrames frames(run.trace);
    const SliceFrame f = requestedFrame(frames, r);
    if (!f.query) return std::nullopt;
    // What `fdit render` would pick by itself: the step's span, or a row's widest.
    double decades = 0;
    const std::vector<SliceFrame> panels = r.row ? rowFrames(f, r) : std::vector<SliceFrame>{f};
    for (const SliceFrame& p : panels) {
      decades = std::max(decades, SliceFigure(p, r.figure).arrowDecades());
    }
    if (decades > 0) return decades;
    return std::nullopt;
  }

  std::vector<std::string> placeholders() const override {
    std::vector<std::string> names = {"batch", "samples", "invalid", "edges", "cost"};
    if (request_.moment == Moment::Kind::kQuery) {
      names.insert(names.end(), {"query", "vertex", "k", "negatives", "positives", "phi", "step",
                                 "steps", "last_step"});
    }
    return names;
  }

  std::map<std::string, std::string> captionValues(const RunFiles& run) const override {
    RenderRequest r = request_;
    r.trace = run.trace;
    TraceFrames frames(run.trace);
    const SliceFrame f = requestedFrame(frames, r);
    std::size_t invalid = 0;
    for (const FrameSample& s : f.samples) invalid += s.valid ? 0 : 1;
    std::map<std::string, std::string> v = {
        {"batch", std::to_string(f.batch)},
        {"samples", std::to_string(f.samples.size())},
        {"invalid", std::to_string(invalid)},
        {"edges", std::to_string(f.tree.size())},
        {"cost", std::isfinite(f.best_cost) ? format("%.4g", f.best_cost) : "none yet"}};
    if (request_.row && f.query) {
      // One value per panel, in the row's order: "8 → 5 → 1".
      std::vector<std::string> steps, negatives, positives, phi;
      for (std::size_t s : stepsToDraw(f, r)) {
        const trace::RefinementStep& step = f.query->steps[s];
        steps.push_back(std::to_string(s));
        negatives.push_back(std::to_string(step.negatives));
        positives.push_back(std::to_string(step.positives));
        phi.push_back(format("%.2f", step.phi));
      }
      v["query"] = std::to_string(f.query->query);
      v["vertex"] = std::to_string(f.query->vertex);
      v["k"] = std::to_string(f.query->k);
      v["step"] = joined(steps);
      v["negatives"] = joined(negatives);
      v["positives"] = joined(positives);
      v["phi"] = joined(phi);
      v["steps"] = std::to_string(f.query->steps.size());
      v["last_step"] = std::to_string(f.query->steps.size() - 1);
    } else if (const trace::RefinementStep* step = f.currentStep()) {
      v["query"] = std::to_string(f.query->query);
      v["vertex"] = std::to_string(f.query->vertex);
      v["k"] = std::to_string(f.query->k);
      v["negatives"] = std::to_string(step->negatives);
      v["positives"] = std::to_string(step->positives);
      v["phi"] = format("%.2f", step->phi);
      v["step"] = std::to_string(f.step);  // from 0, as the figure counts: "step 1 of 0–2"
      v["steps"] = std::to_string(f.query->steps.size());
      v["last_step"] = std::to_string(f.query->steps.size() - 1);
    }
    return v;
  }

 private:
  // A query moment with charge arrows on a log scale: what a shared scale is for.
  bool drawsChargeArrows() const {
    return request_.moment == Moment::Kind::kQuery && request_.figure.layers.charges &&
           request_.figure.arrow_scaling == ArrowScaling::kLogarithmic;
  }

  std::string stem_;
  RenderRequest request_;
  std::vector<std::string> extensions_;
};

// A scalar, or a list written as its items joined by commas ([0, 1] -> "0,1").
std::string listText(const YamlAccess& y, const YAML::Node& node, const std::string& what) {
  if (node.IsScalar()) return node.Scalar();
  if (!node.IsSequence() || node.size() == 0) {
    y.fail(node, "expected a value or a list for " + what);
  }
  std::string text;
  for (std::size_t i = 0; i < node.size(); ++i) {
    text += (i ? "," : "") + y.text(node[i], what + "[" + std::to_string(i) + "]");
  }
  return text;
}

// Runs one of option_text's parsers on a setting, its error placed at the node.
template <class F>
auto parsedSetting(const YamlAccess& y, const YAML::Node& node, const std::string& what, F parse) {
  const std::string text = listText(y, node, what);
  try {
    return parse(text);
  } catch (const std::invalid_argument& e) {
    y.fail(node, what + ": " + e.what());
  }
}

}  // namespace

std::unique_ptr<Panel> parseSlicePanel(const PanelSource& p) {
  p.checkKeys(kSettings, "slice");
  const YamlAccess& y = p.yaml;
  RenderRequest r;
  int moments = 0;
  auto count = [&](const char* key) {
    if (p.get(key)) ++moments;
  };
  for (const char* key : {"query", "pick", "batch", "time", "final"}) count(key);
  if (moments > 1 || (p.get("query") && p.get("pick"))) {
    y.fail(p.node, "panel " + p.stem +
                       " names more than one moment; give one of query (or pick), batch, time, "
                       "final");
  }
  if (const YAML::Node* n = p.get("batch")) {
    r.moment = Moment::Kind::kBatch;
    const long b = y.integer(*n, "batch");
    if (b < 0) y.fail(*n, "expected a batch number 0 or more");
    r.batch = static_cast<std::uint32_t>(b);
  }
  if (const YAML::Node* n = p.get("time")) {
    r.moment = Moment::Kind::kTime;
    r.time = y.nonNegative(*n, "time");
  }
  if (const YAML::Node* n = p.get("final")) {
    if (!y.boolean(*n, "final")) y.fail(*n, "final: false means nothing; leave it out");
  }
  if (const YAML::Node* n = p.get("query")) {
    const long q = y.integer(*n, "query");
    if (q < 0) y.fail(*n, "expected a query number 0 or more");
    r.query = static_cast<std::uint64_t>(q);
  }
  if (const YAML::Node* n = p.get("pick")) {
    r.pick = parsedSetting(y, *n, "pick", parsePickRule);
  }
  if (r.query || r.pick) r.moment = Moment::Kind::kQuery;
  if (const YAML::Node* n = p.get("row")) {
    if (r.moment != Moment::Kind::kQuery) y.fail(*n, "row needs a query (query: N or pick: RULE)");
    r.row = y.boolean(*n, "row");
  }
  if (const YAML::Node* n = p.get("steps")) {
    if (!r.row) y.fail(*n, "steps chooses the panels of a row; add row: true");
    r.steps = parsedSetting(y, *n, "steps", parseSteps);
  }
  if (const YAML::Node* n = p.get("step")) {
    if (r.row) y.fail(*n, "a row draws several steps; choose them with steps: [...], not step");
    if (r.moment != Moment::Kind::kQuery) y.fail(*n, "step needs a query (query: N or pick: RULE)");
    const long s = y.integer(*n, "step");
    if (s < 0) y.fail(*n, "expected a step number 0 or more");
    r.step = static_cast<std::size_t>(s);
  }

  FigureOptions& f = r.figure;
  if (const YAML::Node* n = p.get("dims")) f.axes = parsedSetting(y, *n, "dims", parseAxes);
  if (const YAML::Node* n = p.get("through")) {
    f.through = parsedSetting(y, *n, "through", parseNumbers);
  }
  if (const YAML::Node* n = p.get("slab")) f.slab_half_width = y.nonNegative(*n, "slab");
  if (const YAML::Node* n = p.get("off_slab")) {
    f.off_slab = parsedSetting(y, *n, "off_slab", parseOffSlab);
  }
  if (const YAML::Node* n = p.get("zoom")) f.zoom = parsedSetting(y, *n, "zoom", parseZoom);
  if (const YAML::Node* n = p.get("window")) f.window = parsedSetting(y, *n, "window", parseWindow);
  if (const YAML::Node* n = p.get("arrows")) {
    f.arrow_scaling = parsedSetting(y, *n, "arrows", parseArrowScaling);
  }
  if (const YAML::Node* n = p.get("arrow_decades")) {
    f.arrow_decades = y.positive(*n, "arrow_decades");
  }
  if (const YAML::Node* n = p.get("layers")) {
    f.layers = parsedSetting(y, *n, "layers", [](const std::string& t) { return parseLayers(t); });
  }
  if (const YAML::Node* n = p.get("size")) f.page = parsedSetting(y, *n, "size", parsePageSize);
  if (const YAML::Node* n = p.get("font_scale")) f.font_scale = y.positive(*n, "font_scale");
  if (const YAML::Node* n = p.get("dpi")) {
    r.dpi = y.positive(*n, "dpi");
    if (r.dpi < 10 || r.dpi > 2400) y.fail(*n, "expected a dpi from 10 to 2400");
  }
  if (const YAML::Node* n = p.get("title")) r.title = y.text(*n, "title");

  std::vector<std::string> extensions;
  if (const YAML::Node* n = p.get("format")) {
    std::stringstream items(listText(y, *n, "format"));
    std::string item;
    while (std::getline(items, item, ',')) {
      const std::string ext = "." + item;
      if ((ext != ".png" && ext != ".svg" && ext != ".pdf") ||
          std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) {
        y.fail(*n, "expected format png, svg, pdf or a list of them ([png, svg, pdf]), got '" +
                       item + "'");
      }
      extensions.push_back(ext);
    }
  } else {
    extensions = {".png"};
  }
  return std::make_unique<SlicePanel>(p.stem, std::move(r), std::move(extensions));
}

}  // namespace fdit::viz::gallery
