#include "web_page.h"

#include <emscripten.h>
#include <emscripten/heap.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <malloc.h>

#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "fdit/trace/trace_verdict.h"
#include "fdit/viz/inspector/inspect_options.h"
#include "fdit/viz/inspector/inspector_link.h"

// The page's script (shell.html: Module.fdit), called from here.
EM_JS(void, js_ready, (), { Module.fdit.ready(); });
EM_JS(void, js_copy, (const char* text), { Module.fdit.copy(UTF8ToString(text)); });
EM_JS(void, js_say, (const char* text, const char* kind),
      { Module.fdit.say(UTF8ToString(text), UTF8ToString(kind)); });
EM_JS(void, js_moved, (const char* link, double at),
      { Module.fdit.moved(UTF8ToString(link), at); });
EM_JS(void, js_drawn, (double frames, double at, double ui_ms, double gl_ms),
      { Module.fdit.drawn(frames, at, ui_ms, gl_ms); });

namespace fdit::viz::web {
namespace {

std::string clipboard;  // what "copy" last wrote, for ImGui's own paste

const char* momentKind(Moment::Kind kind) {
  switch (kind) {
    case Moment::Kind::kQuery:
      return "query";
    case Moment::Kind::kBatch:
      return "batch";
    case Moment::Kind::kTime:
      return "time";
    case Moment::Kind::kFinal:
      break;
  }
  return "final";
}

// The state `link` asks for in `session`; UsageError as `fdit inspect`'s options word it.
InspectorState stateFor(const std::string& link, const std::string& file,
                        InspectorSession& session) {
  InspectOptions options = parseInspectorLink(link);
  options.trace = file;
  InspectorState state = initialState(options, session);
  session.frame(state);  // a step the query does not have shows here
  return state;
}

}  // namespace

Page& page() {
  static Page the_page;
  return the_page;
}

void Page::start() {
  context_ = std::make_unique<InspectorContext>();
  // The atlas (built on the first frame) as tall as its glyphs need, not the next power of
  // two: WebGL 2 takes any size, and the page's memory keeps its high-water mark.
  ImGui::GetIO().Fonts->Flags |= ImFontAtlasFlags_NoPowerOfTwoHeight;
  ui_ = std::make_unique<InspectorUi>(context_->fonts());
  if (!context_->fonts().warning.empty()) say(context_->fonts().warning, "error");
}

void Page::ready() {
  js_ready();
}

void Page::refuseToStart(const std::string& why) {
  say("fdit inspect cannot start here: " + why, "error");
}

void Page::useBrowserClipboard() {
  ImGuiIO& io = ImGui::GetIO();
  io.SetClipboardTextFn = [](void*, const char* text) {
    clipboard = text;
    js_copy(text);
  };
  io.GetClipboardTextFn = [](void*) { return clipboard.c_str(); };
}

void Page::say(const std::string& message, const char* kind) {
  message_ = message;
  message_kind_ = message.empty() ? "" : kind;
  js_say(message_.c_str(), message_kind_.c_str());
}

int Page::open(const std::string& file, const std::string& link) {
  wake();
  std::unique_ptr<InspectorSession> session;
  try {
    session = std::make_unique<InspectorSession>(file);
  } catch (const std::exception& e) {
    // The reader's own line, as `fdit trace validate FILE` prints it after "fdit: error: ".
    say(e.what(), "error");
    if (file != file_) std::filesystem::remove(file);
    return 2;
  }
  std::string note;
  InspectorState state;
  try {
    state = stateFor(link, file, *session);
  } catch (const std::exception& e) {
    note = "#" + link + ": " + e.what() + "; showing the end of the run";
    state = InspectorState{};
  }
  trace::IndexedTrace& trace = session->frames().trace();
  // A cut trace opens on what it holds, with what `fdit trace validate` says of it.
  if (trace.index().truncated()) {
    const std::string verdict = traceVerdict(file, trace.reader(), trace.index());
    note = note.empty() ? verdict : verdict + ". " + note;
  }
  const std::string previous = file_;
  session_ = std::move(session);
  state_ = state;
  file_ = file;
  link_.clear();
  if (!previous.empty() && previous != file) std::filesystem::remove(previous);
  say(note, "note");
  return note.empty() ? 0 : 1;
}

int Page::follow(const std::string& link) {
  if (!session_) return 2;
  wake();
  try {
    state_ = stateFor(link, file_, *session_);
  } catch (const std::exception& e) {
    say("#" + link + ": " + e.what(), "error");
    return 2;
  }
  trace::IndexedTrace& trace = session_->frames().trace();
  say(trace.index().truncated() ? traceVerdict(file_, trace.reader(), trace.index()) : "", "note");
  return 0;
}

std::string Page::stateJson() const {
  nlohmann::json j;
  j["open"] = session_ != nullptr;
  j["frames"] = frames_;
  j["message"] = message_;
  j["message_kind"] = message_kind_;
  // The page's memory: what WebAssembly has (it only grows) and what malloc hands out now.
  j["heap_bytes"] = emscripten_get_heap_size();
  j["heap_in_use"] = mallinfo().uordblks;
  const ImGuiIO& io = ImGui::GetIO();
  j["atlas"] = {io.Fonts->TexWidth, io.Fonts->TexHeight};
  j["vertices"] = io.MetricsRenderVertices;  // of the last frame
  j["indices"] = io.MetricsRenderIndices;
  if (session_) {
    const trace::IndexedTrace& trace = session_->frames().trace();
    const Moment& m = state_.moment;
    j["trace"] = file_;
    j["kind"] = momentKind(m.kind);
    j["link"] = inspectorLink(state_);
    j["file_bytes"] = session_->run().file_bytes;
    j["decoded_bytes"] = trace.index().truncatedAt();
    j["queries"] = trace.index().queries();
    j["batches"] = trace.index().batches();
    j["truncated"] = trace.index().truncated();
    if (m.kind == Moment::Kind::kQuery) {
      j["query"] = m.query;
      j["step"] = m.step;
    }
    if (m.kind == Moment::Kind::kBatch) j["batch"] = m.batch;
    if (state_.dims) j["dims"] = {state_.dims->first, state_.dims->second};
    const Rect& copy = ui_->copyButton();
    j["copy_button"] = {copy.x, copy.y, copy.width, copy.height};
  }
  return j.dump();
}

void Page::draw() {
  if (!session_) return;  // the page's own welcome shows over the empty canvas
  try {
    ui_->draw(*session_, state_);
  } catch (const std::exception& e) {
    // The UI refuses bad moves itself; what escapes it is shown, and the frame closed cleanly.
    ImGui::ErrorCheckEndFrameRecover(nullptr);
    say(e.what(), "error");
  }
}

bool Page::shows3d() const {
  return session_ && state_.view3d && session_->frames().scene().robot != nullptr;
}

void Page::endFrame(double ui_ms, double gl_ms) {
  ++frames_;
  const double now = emscripten_get_now();
  if (session_) {
    const std::string link = inspectorLink(state_);
    if (link != link_) {
      link_ = link;
      js_moved(link_.c_str(), now);
    }
  }
  js_drawn(static_cast<double>(frames_), now, ui_ms, gl_ms);
}

}  // namespace fdit::viz::web

// What the page's script calls (Module.ccall); strings are UTF-8, answers valid until the next
// call.
extern "C" {

EMSCRIPTEN_KEEPALIVE int fdit_open(const char* file, const char* link) {
  return fdit::viz::web::page().open(file, link);
}

EMSCRIPTEN_KEEPALIVE int fdit_follow(const char* link) {
  return fdit::viz::web::page().follow(link);
}

EMSCRIPTEN_KEEPALIVE const char* fdit_state() {
  static std::string json;
  json = fdit::viz::web::page().stateJson();
  return json.c_str();
}

EMSCRIPTEN_KEEPALIVE double fdit_max_trace_bytes() {
  return static_cast<double>(fdit::viz::web::kMaxTraceBytes);
}

EMSCRIPTEN_KEEPALIVE void fdit_wake() {
  fdit::viz::web::page().wake();
}

}  // extern "C"
