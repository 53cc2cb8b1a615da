#include "fdit/viz/inspector/inspector_session.h"

#include <chrono>

#include "fdit/viz/render/option_text.h"

namespace fdit::viz {
namespace {

RunSummary summarise(trace::IndexedTrace& trace) {
  const trace::TraceIndex& index = trace.index();
  RunSummary run;
  run.encoding = trace.reader().encoding() == trace::Encoding::kBinary ? "binary" : "JSON Lines";
  if (trace.reader().compressed()) run.encoding += " + zstd";
  run.file_bytes = trace.reader().fileSize();
  run.records = index.records();
  run.batches = index.count(trace::EventType::kBatch);
  run.queries = index.count(trace::EventType::kQuery);
  run.tree_events = index.count(trace::EventType::kTree);
  run.solutions = index.count(trace::EventType::kSolution);
  const auto& solutions = index.solutionSeqs();
  if (!solutions.empty()) {
    run.first_solution = std::get<trace::SolutionEvent>(trace.readSeq(solutions.front()).event);
    run.last_solution = std::get<trace::SolutionEvent>(trace.readSeq(solutions.back()).event);
  }
  if (index.records() > 0 && index.count(trace::EventType::kEnd) > 0) {
    trace::Record last = trace.readSeq(index.records() - 1);
    if (auto* end = std::get_if<trace::EndEvent>(&last.event)) run.end = *end;
  }
  return run;
}

bool sameMomentBesidesStep(const Moment& a, const Moment& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case Moment::Kind::kFinal:
      return true;
    case Moment::Kind::kBatch:
      return a.batch == b.batch;
    case Moment::Kind::kTime:
      return a.time == b.time;
    case Moment::Kind::kQuery:
      return a.query == b.query;
  }
  return false;
}

}  // namespace

bool InspectorSession::FigureKey::operator==(const FigureKey& o) const {
  const FigureOptions &a = options, &b = o.options;
  return frame == o.frame && step == o.step && a.page.width == b.page.width &&
         a.page.height == b.page.height && a.axes == b.axes && a.zoom == b.zoom &&
         a.window.has_value() == b.window.has_value() &&
         (!a.window ||
          (a.window->lower.x == b.window->lower.x && a.window->lower.y == b.window->lower.y &&
           a.window->upper.x == b.window->upper.x && a.window->upper.y == b.window->upper.y)) &&
         a.font_scale == b.font_scale && formatLayers(a.layers) == formatLayers(b.layers);
}

InspectorSession::InspectorSession(const std::string& trace_path,
                                   trace::ReplayCheckpoints::Keep keep)
    : frames_(trace_path, trace::IndexCache::kBesideTrace, keep),
      navigator_(frames_),
      run_(summarise(frames_.trace())) {}

InspectorSession::~InspectorSession() = default;

const SliceFrame& InspectorSession::frame(const InspectorState& state) {
  const Moment& m = state.moment;
  // Another step of the query already replayed needs no replay, only a step in range.
  const bool reuse =
      frame_moment_ && sameMomentBesidesStep(*frame_moment_, m) &&
      (m.kind != Moment::Kind::kQuery || (frame_.query && m.step < frame_.query->steps.size()));
  if (!reuse) {
    const auto t0 = std::chrono::steady_clock::now();
    SliceFrame replayed = frames_.frame(m);  // throws before anything here changes
    replay_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    figure_.reset();  // it points into frame_
    frame_ = std::move(replayed);
    frame_moment_ = m;
    ++frame_generation_;
  }
  if (m.kind == Moment::Kind::kQuery) frame_.step = m.step;
  return frame_;
}

void InspectorSession::show(const Moment& m, SliceFrame frame, double replay_ms) {
  replay_ms_ = replay_ms;
  figure_.reset();  // it points into frame_
  frame_ = std::move(frame);
  frame_moment_ = m;
  ++frame_generation_;
}

const SliceFigure& InspectorSession::figure(const InspectorState& state, PageSize page) {
  const SliceFrame& f = frame(state);
  FigureKey key{frame_generation_, f.step, figureOptions(state, page)};
  if (!figure_ || !(key == figure_key_)) {
    figure_.reset();
    figure_ = std::make_unique<SliceFigure>(f, key.options);
    figure_key_ = std::move(key);
  }
  return *figure_;
}

RenderRequest InspectorSession::renderRequest(const InspectorState& state, PageSize page,
                                              const std::string& out) const {
  RenderRequest r;
  r.trace = frames_.path();
  r.out = out;
  r.moment = state.moment.kind;
  r.batch = state.moment.batch;
  r.time = state.moment.time;
  if (state.moment.kind == Moment::Kind::kQuery) {
    r.query = state.moment.query;
    r.step = state.moment.step;
  }
  r.figure = figureOptions(state, page);
  return r;
}

}  // namespace fdit::viz
