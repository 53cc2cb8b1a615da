#pragma once

#include "fdit/viz/inspector/inspect_options.h"

namespace CLI {
class App;
}

namespace fdit::cli {

// Registers the inspector's options on a (sub)command: `fdit inspect` and `fdit-inspect` take
// the same ones.
void addInspectOptions(CLI::App& app, viz::InspectOptions& options);

}  // namespace fdit::cli
