#pragma once

// `fdit inspect` and `fdit-inspect` take the same options; this is what they mean. The values
// stay text until the trace is open, so every mistake is reported in the option's words.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fdit/viz/inspector/inspector_state.h"
#include "fdit/viz/slice/canvas.h"

namespace fdit::viz {

class InspectorSession;

struct InspectOptions {
  std::string trace;
  std::optional<std::uint64_t> query;
  std::optional<std::size_t> step;
  std::optional<std::uint32_t> batch;
  std::string pick, dims, layers, zoom;
  std::string size = "1600x1000";
  std::string screenshot;  // a PNG to write; headless unless a window is asked for
  int frames = 0;          // frames to run before the screenshot / exit; 0: the default
};

// The state the options ask for, checked against the trace: UsageError naming the option for
// a bad value and for a moment the trace does not have (no such query, step or batch, axes
// outside its dimension), as `fdit render` words them. The frame replayed to check the moment
// becomes the session's (InspectorSession::show), so the first frame does not replay it again.
InspectorState initialState(const InspectOptions& options, InspectorSession& session);
// The window or screenshot size: UsageError unless WIDTHxHEIGHT, each 320..8192.
PageSize inspectSize(const InspectOptions& options);
// The options as arguments after the command name (for handing them on to fdit-inspect).
std::vector<std::string> inspectArguments(const InspectOptions& options);

}  // namespace fdit::viz
