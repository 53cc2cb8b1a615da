#pragma once

// One self-contained HTML page that steps through a sequence of figures — the refinement steps
// of a query, or a run batch by batch — one at a time, with buttons, a slider and the arrow
// keys. Every frame is an SVG embedded in the page as a data URI (so the frames' clip ids
// cannot clash) and the script is inline: a CI artifact that opens in any browser, offline,
// and asks for nothing over the network.
//
// The page fills the window: a header with the title, the controls and the shown frame's label
// (its k, negatives and Φ, or its batch's counts) stays at the top, and the frame below is
// scaled to the space left, so no step needs a scroll. `document.body.dataset.frame` holds the
// index of the frame shown (for tests and scripts).

#include <string>
#include <vector>

namespace fdit::viz {

struct StepperFrame {
  std::string label;  // shown above the frame, e.g. "query 6 · step 1 of 0–2 (chosen) · k = 12 …"
  std::string svg;  // a whole SVG document
};

struct StepperPage {
  std::string title;     // <title> and heading: which run and what, e.g. its scene and seed
  std::string subtitle;  // a smaller line under the heading (where it came from); may be empty
  std::vector<StepperFrame> frames;
};

// The page; std::invalid_argument for no frames.
std::string htmlStepper(const StepperPage& page);
// Written through OutputFile: it appears only complete.
void writeHtmlStepper(const std::string& path, const StepperPage& page);

}  // namespace fdit::viz
