#pragma once

#include <ostream>
#include <string>

#include "fdit/viz/inspector/inspect_options.h"
#include "fdit/viz/inspector/inspector_fonts.h"
#include "fdit/viz/replay/trace_frames.h"

namespace CLI {
class App;
}

namespace fdit::cli {

// Registers the inspector's options on a (sub)command: `fdit inspect` and `fdit-inspect` take
// the same ones.
void addInspectOptions(CLI::App& app, viz::InspectOptions& options);

// What reading the trace and finding the fonts warned of, a line each: "PROGRAM: warning: ...".
void printInspectWarnings(std::ostream& out, const std::string& program,
                          const viz::TraceFrames& frames, const viz::InspectorFonts& fonts);

}  // namespace fdit::cli
