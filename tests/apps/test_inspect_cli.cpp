// `fdit inspect --screenshot` and `fdit-inspect` as a user runs them: a PNG of the inspector
// at the moment asked for, timings printed; bad input (no trace, a query or step the trace
// does not have, a bad option value) is one message and exit code 2. The window runs under
// xvfb-run when both it and GLFW are there, and the test says it was skipped otherwise.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "fdit/viz/inspector/inspector_context.h"
#include "fdit/viz/inspector/inspector_ui.h"
#include "support/colour_share.h"
#include "support/known_trace.h"
#include "support/png_pixels.h"
#include "support/run_command.h"

#ifndef FDIT_INSPECT_BINARY
#define FDIT_INSPECT_BINARY ""
#endif

namespace fdit {
namespace {

namespace fs = std::filesystem;

// The share of the panel column (as the inspector lays out a window of the image's size) in
// the panels' background colour.
double panelShare(const viz::test::PngPixels& image) {
  const auto layout = viz::inspectorLayout(image.width(), image.height());
  return viz::test::colourShare(layout.side, viz::kPanelBackground, [&image](int x, int y) {
    return image.at({x + 0.5, y + 0.5});
  });
}

std::size_t lines(const std::string& output) {
  return static_cast<std::size_t>(std::count(output.begin(), output.end(), '\n'));
}

class InspectCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    trace_ = new std::string(
        viz::test::outputPath("inspect-cli-corridor-" + std::to_string(getpid()) + ".fdtrace"));
    const auto r = runCommand(fditCommand(
        "plan --scene scenes/corridor-2d.yaml --planner fdit --seed 4 --batches 2 --time 30 "
        "--set samples_per_batch=60 --trace " +
        *trace_));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove(*trace_);
    delete trace_;
  }
  static CommandResult inspect(const std::string& args) {
    return runCommand(fditCommand("inspect " + *trace_ + " " + args));
  }
  static std::string out(const std::string& name) { return viz::test::outputPath(name); }
  static std::string* trace_;
};
std::string* InspectCli::trace_ = nullptr;

TEST_F(InspectCli, WritesTheScreenshotAtEachKindOfMomentAndSaysHowLongItTook) {
  for (const std::string moment :
       {"", "--batch 1", "--pick first-refined", "--query 3", "--query 2 --step 0"}) {
    const std::string file = out("shot.png");
    fs::remove(file);
    const auto r = inspect(moment + " --size 900x600 --screenshot " + file);
    ASSERT_EQ(r.exit_code, 0) << moment << ": " << r.output;
    EXPECT_NE(r.output.find("wrote " + file + " (900x600)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("ms a frame"), std::string::npos) << r.output;
    const viz::test::PngPixels image(file);
    EXPECT_EQ(image.width(), 900);
    EXPECT_EQ(image.height(), 600);
    // The panel column on the right, mostly in the panels' colour.
    EXPECT_GT(panelShare(image), 0.4) << moment;
  }
}

TEST_F(InspectCli, BadInputIsOneMessageAndExitCodeTwo) {
  struct Case {
    std::string args, says;
  };
  const std::string png = out("never.png");
  const std::vector<Case> cases = {
      {"--query 999999 --screenshot " + png, "has no query 999999; its queries are 0.."},
      {"--query 0 --step 40 --screenshot " + png, "so no step 40"},
      {"--batch 99 --screenshot " + png, "has no batch 99"},
      {"--dims 0,2 --screenshot " + png, "--dims 0,2 does not fit the run"},
      {"--layers=-trees --screenshot " + png, "unknown layer 'trees'"},
      {"--zoom closer --screenshot " + png, "--zoom closer"},
      {"--size 100x100 --screenshot " + png, "320 to 8192"},
      {"--step 1 --screenshot " + png, "needs --query N or --pick RULE"},
      {"--screenshot " + out("never.jpg"), "must be a .png file"},
      {"--query 1 --batch 1 --screenshot " + png, "excludes"},
  };
  for (const Case& c : cases) {
    const auto r = inspect(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << ": " << r.output;
    // One message (CLI11 adds a line pointing to --help).
    EXPECT_LE(lines(r.output), 2u) << c.args << ": " << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(png));
  const auto missing =
      runCommand(fditCommand("inspect " + out("no-such.jsonl") + " --screenshot " + png));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("no-such.jsonl: cannot read the trace"), std::string::npos)
      << missing.output;
  EXPECT_EQ(lines(missing.output), 1u) << missing.output;
}

bool onPath(const std::string& program) {
  return runCommand("command -v " + program).exit_code == 0;
}

TEST_F(InspectCli, TheWindowStartsDrawsAndExitsUnderXvfb) {
  if (std::string(FDIT_INSPECT_BINARY).empty()) GTEST_SKIP() << "fdit-inspect not built (no GLFW)";
  if (!onPath("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian: xvfb)";
  const std::string file = out("window.png");
  fs::remove(file);
  const auto r = runCommand("xvfb-run -a -s '-screen 0 1280x1024x24' '" +
                            std::string(FDIT_INSPECT_BINARY) + "' " + *trace_ +
                            " --pick most-steps --size 1000x700 --frames 3 --screenshot " + file);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const viz::test::PngPixels image(file);
  ASSERT_EQ(image.width(), 1000);
  ASSERT_EQ(image.height(), 700);
  // The slice's white page on the left, the panels' colour in the column on the right.
  EXPECT_TRUE(viz::test::near(image.at({6, 300}), {1, 1, 1}, 3.0 / 255))
      << viz::test::describe(image.at({6, 300}));
  EXPECT_GT(panelShare(image), 0.4);
}

TEST_F(InspectCli, TheWindowSaysSoWhenThereIsNoDisplay) {
  if (std::string(FDIT_INSPECT_BINARY).empty()) GTEST_SKIP() << "fdit-inspect not built (no GLFW)";
  const auto r = runCommand("env -u DISPLAY -u WAYLAND_DISPLAY '" +
                            std::string(FDIT_INSPECT_BINARY) + "' " + *trace_ + " --frames 1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--screenshot OUT.png` draws the inspector offscreen"), std::string::npos)
      << r.output;
}

TEST_F(InspectCli, TheWindowChecksItsInputBeforeOpening) {
  if (std::string(FDIT_INSPECT_BINARY).empty()) GTEST_SKIP() << "fdit-inspect not built (no GLFW)";
  const auto r = runCommand("env -u DISPLAY '" + std::string(FDIT_INSPECT_BINARY) + "' " + *trace_ +
                            " --query 999999");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("has no query 999999"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fdit
