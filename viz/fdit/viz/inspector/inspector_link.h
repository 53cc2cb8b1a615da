#pragma once

// A moment of a trace as a link names it: the web inspector's URL fragment,
// "query=10&step=3&dims=0,1". The keys are `fdit inspect`'s options, with their meaning and
// their checks: query, step, batch, pick, dims, layers and zoom. The page reads the fragment
// when it opens a trace and writes it again whenever the state moves, so a reviewer can copy
// the address of what they look at.

#include <string>

#include "fdit/viz/inspector/inspect_options.h"
#include "fdit/viz/inspector/inspector_state.h"

namespace fdit::viz {

// The options a fragment asks for (a leading '#' is allowed; "" asks for nothing). UsageError
// for an unknown key, a key given twice, a missing '=' or a number that is not one, naming
// the key as the option it stands for.
InspectOptions parseInspectorLink(const std::string& fragment);

// The fragment that names `state`: its moment ("" for the final one), then dims, zoom and
// layers where they differ from what the inspector starts with.
std::string inspectorLink(const InspectorState& state);

}  // namespace fdit::viz
