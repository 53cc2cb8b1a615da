// fdit-inspect-web: the inspector in a browser tab — the same library as the window and the
// screenshot (fdit::viz_inspector), on Emscripten's GLFW and ImGui's OpenGL 3 backend over
// WebGL2. The page around it (shell.html) brings traces in (an embedded one, a dropped or
// chosen file) and keeps the address's fragment on the moment shown; this side opens them,
// draws when something happened and answers the page's questions (web_api.h).

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <emscripten.h>
#include <emscripten/html5.h>
#include <imgui.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "web_page.h"

namespace fdit::viz::web {

GLFWwindow* window = nullptr;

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

void onKey(GLFWwindow*, int key, int scancode, int action, int mods) {
  keys.push_back({key, scancode, action, mods});
  page().wake();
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

void frame() {
  Page& p = page();
  if (!p.wantsFrame() && keys.empty()) return;
  p.beginFrame();
  const double start = emscripten_get_now();
  feedKeys();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  p.draw();
  ImGui::Render();
  const double built = emscripten_get_now();
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  glViewport(0, 0, w, h);
  glClearColor(static_cast<float>(kPanelBackground.r), static_cast<float>(kPanelBackground.g),
               static_cast<float>(kPanelBackground.b), 1);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  // The font atlas is on the GPU after the first frame; its pixels (megabytes at the sizes
  // the figure uses) need not stay in the page's memory too.
  ImGuiIO& io = ImGui::GetIO();
  if (io.Fonts->TexPixelsAlpha8 != nullptr || io.Fonts->TexPixelsRGBA32 != nullptr) {
    io.Fonts->ClearTexData();
  }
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
  if (!ImGui_ImplGlfw_InitForOpenGL(window, false) || !ImGui_ImplOpenGL3_Init("#version 300 es")) {
    page().refuseToStart("ImGui's OpenGL ES 3 backend does not start on this canvas");
    return 1;
  }
  page().useBrowserClipboard();
  emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_FALSE, onResize);
  fitCanvas();
  page().ready();
  emscripten_set_main_loop(frame, 0, false);  // a frame per animation frame, drawn on demand
  return 0;
}
