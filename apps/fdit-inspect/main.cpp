// fdit-inspect: the inspector in a window (GLFW and ImGui's prebuilt OpenGL 3 backend). A
// program of its own because it links libGL, which must stay out of `fdit` (docs/design.md,
// "Toolchain facts": with OSMesa in the same process, glvnd's libGL swallows every gl* call).

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

#include "fdit/common/input_error.h"
#include "fdit/common/usage_error.h"
#include "fdit/inspect_cli/inspect_cli.h"
#include "fdit/viz/common/rgb_image.h"
#include "fdit/viz/inspector/inspector_context.h"
#include "fdit/viz/inspector/inspector_session.h"
#include "fdit/viz/inspector/inspector_ui.h"

namespace fdit::viz {
namespace {

std::string glfw_error;

// The back buffer as drawn, rows top down.
RgbImage readBackBuffer(int width, int height) {
  RgbImage image;
  image.width = width;
  image.height = height;
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(width) * height * 3);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  image.rgb.resize(rows.size());
  const std::size_t stride = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::copy_n(rows.data() + static_cast<std::size_t>(height - 1 - y) * stride, stride,
                image.rgb.data() + static_cast<std::size_t>(y) * stride);
  }
  return image;
}

// GLFW and the window, undone in reverse.
struct Window {
  GLFWwindow* handle = nullptr;
  Window(int width, int height, const std::string& title) {
    glfwSetErrorCallback([](int, const char* message) { glfw_error = message; });
    if (!glfwInit()) {
      throw std::runtime_error("cannot open a window (" + glfw_error +
                               "); without a display, `fdit inspect TRACE --screenshot "
                               "OUT.png` draws the inspector offscreen");
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    handle = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (handle == nullptr) {
      glfwTerminate();
      throw std::runtime_error("cannot open an OpenGL 3.3 window: " + glfw_error);
    }
    glfwMakeContextCurrent(handle);
    glfwSwapInterval(1);
  }
  ~Window() {
    glfwDestroyWindow(handle);
    glfwTerminate();
  }
};

// ImGui's GLFW and OpenGL 3 backends on the inspector's context.
struct Backends {
  explicit Backends(GLFWwindow* window) {
    if (!ImGui_ImplGlfw_InitForOpenGL(window, true) ||
        !ImGui_ImplOpenGL3_Init("#version 330 core")) {
      throw std::runtime_error("ImGui's OpenGL 3 backend does not start on this window");
    }
  }
  ~Backends() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
  }
};

void run(const InspectOptions& o) {
  const PageSize size = inspectSize(o);
  // The trace and the moment are checked before a window opens.
  InspectorSession session(o.trace);
  InspectorState state = initialState(o, session);
  const std::string file = std::filesystem::path(o.trace).filename().string();
  Window window(static_cast<int>(size.width), static_cast<int>(size.height),
                "fdit inspect \xC2\xB7 " + file);
  InspectorContext context;
  Backends backends(window.handle);
  InspectorUi ui(context.fonts());
  cli::printInspectWarnings(std::cerr, "fdit-inspect", session.frames(), context.fonts());

  const int frames = o.frames > 0 ? o.frames : o.screenshot.empty() ? 0 : 3;
  int drawn = 0, settle = 2;
  while (!glfwWindowShouldClose(window.handle)) {
    // Draw only when something happened, and twice more after it: a click changes the state
    // in one frame and shows in the next. A fixed frame count draws without waiting.
    if (frames > 0 || settle > 0) {
      glfwPollEvents();
      if (settle > 0) --settle;
    } else {
      glfwWaitEvents();
      settle = 2;
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ui.draw(session, state);
    ImGui::Render();
    int w = 0, h = 0;
    glfwGetFramebufferSize(window.handle, &w, &h);
    glViewport(0, 0, w, h);
    glClearColor(static_cast<float>(kPanelBackground.r), static_cast<float>(kPanelBackground.g),
                 static_cast<float>(kPanelBackground.b), 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (frames > 0 && ++drawn >= frames) {
      if (!o.screenshot.empty()) {
        writePng(readBackBuffer(w, h), o.screenshot);
        std::cout << "wrote " << o.screenshot << " (" << w << "x" << h << ")\n";
      }
      break;
    }
    glfwSwapBuffers(window.handle);
  }
}

}  // namespace
}  // namespace fdit::viz

int main(int argc, char** argv) {
  CLI::App app{"fdit-inspect: step through an fdit trace in a window (Dear ImGui)"};
  fdit::viz::InspectOptions options;
  fdit::cli::addInspectOptions(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // As `fdit`: --help exits 0, CLI11's parse errors (codes 100 and up) are usage errors.
    const int code = app.exit(e);
    return code >= 100 ? 2 : code;
  }
  try {
    fdit::viz::run(options);
  } catch (const fdit::InputError& e) {
    std::cerr << "fdit-inspect: error: " << e.what() << "\n";
    return 2;
  } catch (const fdit::UsageError& e) {
    std::cerr << "fdit-inspect: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fdit-inspect: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
