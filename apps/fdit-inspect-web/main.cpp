// fdit-inspect-web: the inspector in a browser tab — the same library as the window and the
// screenshot (fdit::viz_inspector), on Emscripten's GLFW (ImGui's GLFW backend for input) and
// WebGL2, drawn by the screenshot's own renderer (gl3_renderer.h says why not ImGui's). The page
// around it (shell.html) brings traces in (an embedded one, a dropped or chosen file) and keeps the
// address's fragment on the moment shown; this side opens them, draws when something happened and
// answers the page's questions (web_api.h).

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <emscripten.h>
#include <emscripten/html5.h>
#include <imgui.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "fdit/viz/inspector/gl3_renderer.h"
#include "web_page.h"

namespace fdit::viz::web {

GLFWwindow* window = nullptr;
std::unique_ptr<Gl3Renderer> renderer;

namespace {

// ImGui 1.86 keeps a key as down or up, read once a frame: a press and its release that
// arrive between two frames (a quick tap, a test's key press) would never show. Key events
// wait here and are handed on one change of each key per frame.
struct KeyEvent {
  int key, scancode, action, mods;
};
std::vector<KeyEvent> keys;

void feedKeys() {
  std::vector<int> changed;
  std::size_t i = 0;
  for (; i < keys.size(); ++i) {
    const KeyEvent& k = keys[i];
    if (std::find(changed.begin(), changed.end(), k.key) != changed.end()) break;
    changed.push_back(k.key);
    ImGui_ImplGlfw_KeyCallback(window, k.key, k.scancode, k.action, k.mods);
  }
  keys.erase(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(i));
  if (!keys.empty()) page().wake();
}

void frame();

// A press is drawn at once, in the key's own event, rather than at the next animation frame:
// a step or query change then reaches the screen one animation frame sooner (the browser
// shows a canvas drawn outside an animation frame at its next one). Releases and repeats of
// a key still held wait for the loop, one change a frame.
void onKey(GLFWwindow*, int key, int scancode, int action, int mods) {
  keys.push_back({key, scancode, action, mods});
  page().wake();
  if (action == GLFW_PRESS && keys.size() == 1) frame();
}
void onChar(GLFWwindow* w, unsigned int c) {
  ImGui_ImplGlfw_CharCallback(w, c);
  page().wake();
}
void onMouseButton(GLFWwindow* w, int button, int action, int mods) {
  ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods);
  page().wake();
}
void onCursor(GLFWwindow*, double, double) {
  page().wake();
}
void onEnter(GLFWwindow* w, int entered) {
  ImGui_ImplGlfw_CursorEnterCallback(w, entered);
  page().wake();
}
void onFocus(GLFWwindow* w, int focused) {
  ImGui_ImplGlfw_WindowFocusCallback(w, focused);
  page().wake();
}

}  // namespace

// The canvas fills what the page leaves it (CSS); its drawing buffer follows in CSS pixels.
void fitCanvas() {
  double w = 0, h = 0;
  emscripten_get_element_css_size("#canvas", &w, &h);
  const int width = std::max(1, static_cast<int>(w)), height = std::max(1, static_cast<int>(h));
  int now_w = 0, now_h = 0;
  glfwGetWindowSize(window, &now_w, &now_h);
  if (width != now_w || height != now_h) glfwSetWindowSize(window, width, height);
  page().wake();
}

namespace {

EM_BOOL onResize(int, const EmscriptenUiEvent*, void*) {
  fitCanvas();
  return EM_FALSE;
}

// What a frame's draw data would put on the canvas, as one number: its lists' vertices,
// indices and commands, and the canvas size.
std::size_t pictureHash(const ImDrawData& data, int width, int height) {
  std::size_t h = std::hash<int>()(width) * 31 + std::hash<int>()(height);
  auto mix = [&h](const void* bytes, std::size_t size) {
    h = h * 1099511628211u ^
        std::hash<std::string_view>()(std::string_view(static_cast<const char*>(bytes), size));
  };
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList* list = data.CmdLists[n];
    mix(list->VtxBuffer.Data, static_cast<std::size_t>(list->VtxBuffer.Size) * sizeof(ImDrawVert));
    mix(list->IdxBuffer.Data, static_cast<std::size_t>(list->IdxBuffer.Size) * sizeof(ImDrawIdx));
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      const std::uintptr_t fields[] = {reinterpret_cast<std::uintptr_t>(cmd.GetTexID()),
                                       cmd.ElemCount,
                                       cmd.IdxOffset,
                                       cmd.VtxOffset,
                                       static_cast<std::uintptr_t>(cmd.ClipRect.x),
                                       static_cast<std::uintptr_t>(cmd.ClipRect.y),
                                       static_cast<std::uintptr_t>(cmd.ClipRect.z),
                                       static_cast<std::uintptr_t>(cmd.ClipRect.w)};
      mix(fields, sizeof fields);
    }
  }
  return h;
}

std::optional<std::size_t> shown_picture;  // the hash of what the canvas shows

void frame() {
  Page& p = page();
  if (!p.wantsFrame() && keys.empty()) return;
  p.beginFrame();
  const double start = emscripten_get_now();
  feedKeys();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  p.draw();
  ImGui::Render();
  const double built = emscripten_get_now();
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  // A frame that would draw what the canvas already shows is not drawn: SwiftShader (a browser
  // without a GPU) spends tens of ms on each, and the frames ImGui needs to settle after an
  // input mostly repeat the one before. The 3D view's picture is a texture the draw data does
  // not show, so with it every frame is drawn.
  const std::size_t picture = pictureHash(*ImGui::GetDrawData(), w, h);
  if (!p.shows3d() && shown_picture == picture) {
    p.endFrame(built - start, 0);
    return;
  }
  shown_picture = picture;
  glViewport(0, 0, w, h);
  glClearColor(static_cast<float>(kPanelBackground.r), static_cast<float>(kPanelBackground.g),
               static_cast<float>(kPanelBackground.b), 1);
  glClear(GL_COLOR_BUFFER_BIT);
  renderer->render(*ImGui::GetDrawData(), w, h);
  p.endFrame(built - start, emscripten_get_now() - built);
}

}  // namespace
}  // namespace fdit::viz::web

// The page's script: the canvas changed size (the line above it came or went).
extern "C" EMSCRIPTEN_KEEPALIVE void fdit_resized() {
  fdit::viz::web::fitCanvas();
}

// The page's script: the wheel turned, in steps up and right (positive), as native GLFW
// counts them. (Emscripten 3.1.6's GLFW hands on the browser's pixels, downwards, which
// scrolls the wrong way and a hundred times too far; the page takes the wheel itself.)
extern "C" EMSCRIPTEN_KEEPALIVE void fdit_wheel(double right, double up) {
  ImGui_ImplGlfw_ScrollCallback(fdit::viz::web::window, right, up);
  fdit::viz::web::page().wake();
}

int main() {
  using namespace fdit::viz::web;
  if (!glfwInit()) {
    std::fprintf(stderr, "fdit-inspect-web: GLFW does not start\n");
    return 1;
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  window = glfwCreateWindow(1280, 720, "fdit inspect", nullptr, nullptr);
  if (window == nullptr) {
    page().refuseToStart("this browser gives the page no WebGL 2 context");
    return 1;
  }
  glfwMakeContextCurrent(window);
  // Traces are files of the page's memory file system, named as the user's were.
  std::filesystem::create_directory("/traces");
  if (chdir("/traces") != 0) return 1;
  page().start();  // the ImGui context and its fonts, before the backends
  glfwSetKeyCallback(window, onKey);
  glfwSetCharCallback(window, onChar);
  glfwSetMouseButtonCallback(window, onMouseButton);
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetCursorEnterCallback(window, onEnter);
  glfwSetWindowFocusCallback(window, onFocus);
  if (!ImGui_ImplGlfw_InitForOpenGL(window, false)) {
    page().refuseToStart("ImGui's GLFW backend does not start on this canvas");
    return 1;
  }
  try {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Build();
    renderer = std::make_unique<fdit::viz::Gl3Renderer>(fdit::viz::GlslDialect::kGlslEs300);
    // The atlas is on the GPU now; its pixels (megabytes at the sizes the figure uses) need
    // not stay in the page's memory too.
    io.Fonts->ClearTexData();
  } catch (const std::exception& e) {
    page().refuseToStart(e.what());
    return 1;
  }
  page().useBrowserClipboard();
  emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_FALSE, onResize);
  fitCanvas();
  page().ready();
  emscripten_set_main_loop(frame, 0, false);  // a frame per animation frame, drawn on demand
  return 0;
}
