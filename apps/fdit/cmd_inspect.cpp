#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "fdit/common/output_file.h"
#include "fdit/common/usage_error.h"
#include "fdit/inspect_cli/inspect_cli.h"
#include "fdit/process/self_executable.h"
#include "fdit/viz/common/rgb_image.h"
#include "fdit/viz/inspector/inspector_fonts.h"
#include "fdit/viz/inspector/inspector_session.h"
#include "fdit/viz/inspector/offscreen_inspector.h"
#include "programs.h"

namespace fdit::cli {
namespace {

using namespace fdit::viz;

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// `fdit` links OSMesa and so must never link libGL (docs/design.md, "Toolchain facts"); the window
// is the separate fdit-inspect beside it. Without --screenshot, hand over to it.
[[noreturn]] void openWindow(const InspectOptions& o) {
  const auto program =
      std::filesystem::path(process::selfExecutable()).parent_path() / "fdit-inspect";
  if (!std::filesystem::is_regular_file(program)) {
    throw UsageError(
        "fdit inspect draws offscreen and needs --screenshot OUT.png; the interactive window "
        "is the fdit-inspect program, which this build does not have (it needs GLFW: "
        "libglfw3-dev)");
  }
  std::vector<std::string> words = inspectArguments(o);
  words.insert(words.begin(), program.string());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  throw std::runtime_error("cannot start " + program.string() + ": " + std::strerror(errno));
}

void runInspect(const InspectOptions& o) {
  if (o.screenshot.empty()) openWindow(o);
  if (!endsWith(o.screenshot, ".png")) {
    throw UsageError("--screenshot " + o.screenshot + ": the screenshot must be a .png file");
  }
  refuseOutputsOverInputs({{"--screenshot", o.screenshot}}, {{"the input trace", o.trace}});
  const PageSize size = inspectSize(o);
  // One moment is shown and the process ends: no checkpoints for jumps that never come.
  InspectorSession session(o.trace, trace::ReplayCheckpoints::Keep::kNone);
  InspectorState state = initialState(o, session);
  OffscreenInspector inspector(static_cast<int>(size.width), static_cast<int>(size.height));
  const InspectorScreenshot shot = inspector.capture(session, state, o.frames > 0 ? o.frames : 3);
  writePng(shot.image, o.screenshot);
  printInspectWarnings(std::cerr, "fdit", session.frames(), inspector.fonts());
  std::cout << "wrote " << o.screenshot << " (" << shot.image.width << "x" << shot.image.height
            << "): set-up " << static_cast<long>(shot.setup_ms) << " ms, first frame "
            << static_cast<long>(shot.first_frame_ms) << " ms, then " << shot.frame_ms
            << " ms a frame\n";
}

}  // namespace

void addInspectCommand(CLI::App& app) {
  auto o = std::make_shared<InspectOptions>();
  CLI::App* cmd = addCommand(app, "inspect");
  addInspectOptions(*cmd, *o);
  cmd->callback([o] { runInspect(*o); });
}

}  // namespace fdit::cli
