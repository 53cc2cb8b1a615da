#pragma once

// The figure options as text, one reading for the command line (`fdit render`) and the
// gallery's recipes, and the inverse that writes a request back as that text. Each parser
// throws std::invalid_argument with a message saying what was expected; callers add where.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fdit/common/usage_error.h"
#include "fdit/common/value_text.h"
#include "fdit/viz/slice/figure_options.h"

namespace fdit::viz {

// Layer names, in Layers' order: obstacles, valid, invalid, tree, path, informed, ellipse,
// charges, resultant, start_goal, axes, legend, caption, bars, measures.
std::vector<std::string> layerNames();
// The Layers field a name stands for (the inspector's layer toggles); std::invalid_argument
// for an unknown name.
bool Layers::*layerField(const std::string& name);
// "-tree,-path,+measures" changes `base`; "obstacles,start_goal" (no signs) switches on
// exactly those. Mixing the two forms, or an unknown name, is an error.
Layers parseLayers(const std::string& text, const Layers& base = {});
// What parseLayers needs to get from the defaults to `layers` ("" when they are the defaults).
std::string formatLayers(const Layers& layers);

// "0,1": two different axis indices.
std::pair<std::size_t, std::size_t> parseAxes(const std::string& text);
// "0,2,4": refinement step numbers, each once, in the order to draw them.
std::vector<std::size_t> parseSteps(const std::string& text);
std::string formatSteps(const std::vector<std::size_t>& steps);
// "1200x800": the page in px.
PageSize parsePageSize(const std::string& text);
// "0.3,0.35,0.7,0.65": x0, y0, x1, y1 in plane coordinates, x0 < x1 and y0 < y1.
PlaneBox parseWindow(const std::string& text);
// Comma-separated finite numbers (at least one).
std::vector<double> parseNumbers(const std::string& text);

Zoom parseZoom(const std::string& text);  // bounds | query | steps
const char* zoomName(Zoom zoom);
ArrowScaling parseArrowScaling(const std::string& text);  // log | linear
const char* arrowScalingName(ArrowScaling scaling);
OffSlab parseOffSlab(const std::string& text);  // fade | hide
const char* offSlabName(OffSlab off_slab);

// Runs one of the parsers above on an option's text; its std::invalid_argument becomes a
// UsageError naming the option and the text ("--size 12: ..."; a long text cut short).
template <class F>
auto parsedOption(const char* option, const std::string& text, F parse) {
  try {
    return parse(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(option) + " " + shortenedInput(text) + ": " + e.what());
  }
}

// Numbers written so they read back exactly (shortest round-trip form).
std::string formatNumber(double value);
std::string formatNumbers(const std::vector<double>& values);

}  // namespace fdit::viz
