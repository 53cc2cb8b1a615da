#pragma once

// One self-contained HTML page that steps through a sequence of figures — the refinement steps
// of a query, or a run batch by batch — one at a time, with buttons, a slider and the arrow
// keys. Every frame is an SVG embedded in the page as a data URI (so the frames' clip ids
// cannot clash) and the script is inline: a CI artifact that opens in any browser, offline.

#include <string>
#include <vector>

namespace fdit::viz {

struct StepperFrame {
  std::string label;  // shown above the frame, e.g. "query 6, step 1 of 0–2 (chosen)"
  std::string svg;    // a whole SVG document
};

// The page; std::invalid_argument for no frames.
std::string htmlStepper(const std::string& title, const std::vector<StepperFrame>& frames);
// Written through OutputFile: it appears only complete.
void writeHtmlStepper(const std::string& path, const std::string& title,
                      const std::vector<StepperFrame>& frames);

}  // namespace fdit::viz
