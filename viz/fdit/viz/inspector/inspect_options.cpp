#include "fdit/viz/inspector/inspect_options.h"

#include <chrono>
#include <stdexcept>

#include "fdit/common/usage_error.h"
#include "fdit/viz/inspector/inspector_session.h"
#include "fdit/viz/render/option_text.h"

namespace fdit::viz {

PageSize inspectSize(const InspectOptions& o) {
  const PageSize size = parsedOption("--size", o.size, parsePageSize);
  if (size.width < 320 || size.height < 320 || size.width > 8192 || size.height > 8192 ||
      size.width != static_cast<int>(size.width) || size.height != static_cast<int>(size.height)) {
    throw UsageError("--size " + o.size + ": the inspector needs whole pixels, 320 to 8192 a side");
  }
  return size;
}

InspectorState initialState(const InspectOptions& o, InspectorSession& session) {
  InspectorState state;
  if (!o.dims.empty()) state.dims = parsedOption("--dims", o.dims, parseAxes);
  if (!o.zoom.empty()) state.zoom = parsedOption("--zoom", o.zoom, parseZoom);
  if (!o.layers.empty()) {
    state.layers = parsedOption("--layers", o.layers, [](const std::string& t) {
      return parseLayers(t, InspectorState::inspectorLayers());
    });
  }
  // The moment as `fdit render` reads it, and checked by the same code.
  RenderRequest r;
  r.trace = session.frames().path();
  if (o.batch) {
    r.moment = Moment::Kind::kBatch;
    r.batch = *o.batch;
  } else if (o.query || !o.pick.empty() || o.step) {
    r.moment = Moment::Kind::kQuery;
  }
  r.query = o.query;
  if (!o.pick.empty()) r.pick = parsedOption("--pick", o.pick, parsePickRule);
  r.step = o.step;
  r.figure = figureOptions(state, {1200, 1200});
  const auto t0 = std::chrono::steady_clock::now();
  SliceFrame frame = requestedFrame(session.frames(), r);
  const double replay_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  switch (r.moment) {
    case Moment::Kind::kQuery:
      state.moment = Moment::atQuery(frame.query->query, frame.step);
      break;
    case Moment::Kind::kBatch:
      state.moment = Moment::afterBatch(r.batch);
      break;
    default:
      state.moment = Moment::final();
  }
  session.show(state.moment, std::move(frame),
               replay_ms);  // the first frame shows it, not replays it
  return state;
}

std::vector<std::string> inspectArguments(const InspectOptions& o) {
  std::vector<std::string> a{o.trace};
  // A value that starts with '-' would read as an option: join it to its flag.
  auto add = [&a](const char* flag, const std::string& value) {
    if (value.empty()) return;
    if (value[0] == '-') {
      a.push_back(std::string(flag) + "=" + value);
    } else {
      a.push_back(flag);
      a.push_back(value);
    }
  };
  if (o.query) add("--query", std::to_string(*o.query));
  if (o.step) add("--step", std::to_string(*o.step));
  if (o.batch) add("--batch", std::to_string(*o.batch));
  add("--pick", o.pick);
  add("--dims", o.dims);
  add("--layers", o.layers);
  add("--zoom", o.zoom);
  add("--size", o.size);
  add("--screenshot", o.screenshot);
  if (o.frames > 0) add("--frames", std::to_string(o.frames));
  return a;
}

}  // namespace fdit::viz
