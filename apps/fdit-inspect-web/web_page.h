#pragma once

// What the web page shows and knows, apart from the window and GL (main.cpp): the trace open
// in the inspector, its state, the line the page shows above the canvas (a refusal, or what
// `fdit trace validate` says of a cut trace), the link that names the moment, and whether a
// frame is due. The page's script talks to it through the functions at the end of
// web_page.cpp (Module.ccall): open a file of the page's file system, follow a link, read the
// state as JSON.

#include <cstdint>
#include <memory>
#include <string>

#include "fdit/viz/inspector/inspector_context.h"
#include "fdit/viz/inspector/inspector_session.h"
#include "fdit/viz/inspector/inspector_state.h"
#include "fdit/viz/inspector/inspector_ui.h"

namespace fdit::viz::web {

// The largest trace file the page reads. WebAssembly gives a page at most 2 GiB; reading a
// trace keeps the file in the page's memory beside what the inspector builds from it.
inline constexpr std::uint64_t kMaxTraceBytes = 512ull << 20;

class Page {
 public:
  // The ImGui context and the fonts (after the GL context, before ImGui's backends).
  void start();
  // Tells the page's script the inspector can take traces (it opens the embedded one then).
  void ready();
  // Shows `why` in the page and draws nothing (no WebGL 2, ...).
  void refuseToStart(const std::string& why);
  // "copy" in the view panel writes to the browser's clipboard.
  void useBrowserClipboard();

  // Opens `file` (a path in the page's file system, named in messages as the user named it)
  // at the moment `link` asks for. A file that cannot be read leaves the trace shown before;
  // the reason is the page's line. Returns 0 opened, 1 opened with a note (a cut trace, a link
  // the trace cannot follow), 2 refused.
  int open(const std::string& file, const std::string& link);
  // Moves to what `link` names (the address's fragment changed); 0 moved, 2 refused.
  int follow(const std::string& link);
  // {"open": ..., "trace": ..., "kind": "query"|"batch"|"final", "batch", "query", "step",
  //  "steps", "link", "frames", "message", "decoded_bytes", ...}
  std::string stateJson() const;

  void wake(int frames = 3) { due_ = std::max(due_, frames); }
  bool wantsFrame() const { return due_ > 0; }
  void beginFrame() { --due_; }
  void draw();
  // Whether the view has the 3D picture beside the slice (a robot trace).
  bool shows3d() const;
  // After the frame is drawn (the UI built in `ui_ms`, handed to WebGL in `gl_ms`): the
  // page's script hears of a new moment (the address follows) and of the frame's times.
  void endFrame(double ui_ms, double gl_ms);

 private:
  void say(const std::string& message, const char* kind);

  std::unique_ptr<InspectorContext> context_;
  std::unique_ptr<InspectorUi> ui_;
  std::unique_ptr<InspectorSession> session_;
  InspectorState state_;
  std::string file_;          // as the user named it
  std::string message_;       // the page's line; empty: none
  std::string message_kind_;  // "error" | "note"
  std::string link_;          // the link of the moment last drawn
  std::uint64_t frames_ = 0;
  int due_ = 3;
};

Page& page();

}  // namespace fdit::viz::web
