// The HTML pages fdit writes, opened in a real headless Chromium and used as a person would
// (tests/browser/check_pages.py drives it over the DevTools protocol): a stepper through one
// query's refinement steps, one through a run's batches, and a gallery's index. The checker
// presses keys, clicks the buttons and the slider, and checks which frame shows, that the
// frame and its label fit the window, and that no page logs an error or asks the network for
// anything. Skipped, with the reason, where no Chromium is installed, except in CI
// (scripts/deps.sh --tests installs Debian's chromium).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/known_trace.h"
#include "support/run_command.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;

constexpr int kNoBrowser = 77;  // check_pages.py's exit code when it finds no Chromium

std::string checker() {
  return std::string("python3 '") + FDIT_SOURCE_DIR + "/tests/browser/check_pages.py'";
}

TEST(BrowserPages, SteppersAndTheGalleryIndexWorkInChromium) {
  const std::string dir = viz::test::outputPath("browser");
  fs::remove_all(dir);
  fs::create_directories(dir + "/recipes");
  const std::string scene = std::string(FDIT_SOURCE_DIR) + "/scenes/corridor-2d.yaml";
  const std::string trace = dir + "/corridor.fdtrace";
  auto r = runCommand(fditCommand(
      "plan --scene " + scene + " --planner fdit --seed 1 --batches 3 --time 60 --trace " + trace));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = runCommand(fditCommand("render " + trace +
                             " --pick most-steps --all-steps --zoom steps --out " + dir +
                             "/steps.html"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = runCommand(fditCommand("render " + trace + " --all-batches --out " + dir + "/batches.html"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ofstream(dir + "/recipes/demo.yaml") << "figure: demo\ntitle: A demo\ncaption: Two panels.\n"
                                               "run: {scene: "
                                            << scene
                                            << ", planner: fdit, seed: 2, batches: 2}\n"
                                               "defaults: {size: 400x420}\npanels:\n"
                                               "  - name: start\n    batch: 0\n"
                                               "  - name: query\n    pick: most-steps\n";
  r = runCommand(fditCommand("gallery " + dir + "/recipes --out " + dir + "/gallery -j 2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const char* shots = std::getenv("FDIT_TEST_OUTPUT_DIR");
  r = runCommand(checker() + " " + dir + "/steps.html " + dir + "/batches.html " + dir +
                 "/gallery/index.html" +
                 (shots ? std::string(" --screenshots ") + shots + "/browser" : ""));
  if (r.exit_code == kNoBrowser) {
    if (std::getenv("CI")) FAIL() << "CI must run the browser test: " << r.output;
    GTEST_SKIP() << r.output;
  }
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("check_pages: 3 of 3 pages passed"), std::string::npos) << r.output;
}

// The checker must be able to fail: a stepper whose frame does not fit, that logs an error and
// asks the network for something, fails with each of those named.
TEST(BrowserPages, TheCheckerFailsAPageThatDoesNotFitOrErrs) {
  const std::string dir = viz::test::outputPath("browser-bad");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string trace = dir + "/known.jsonl";
  viz::test::writeKnownTrace(trace);
  auto r = runCommand(fditCommand("render " + trace + " --query " +
                                  std::to_string(viz::test::kLaterQuery) + " --all-steps --out " +
                                  dir + "/good.html"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir + "/good.html");
  std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"main { flex: 1 1 0; min-height: 0;", "main { flex: none; height: 1600px;"},
           {"show(0);",
            "show(0); console.error('broken'); new Image().src = 'http://127.0.0.1:9/x';"}}) {
    const auto at = page.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    page.replace(at, from.size(), to);
  }
  std::ofstream(dir + "/bad.html") << page;
  r = runCommand(checker() + " " + dir + "/bad.html");
  if (r.exit_code == kNoBrowser) {
    if (std::getenv("CI")) FAIL() << "CI must run the browser test: " << r.output;
    GTEST_SKIP() << r.output;
  }
  EXPECT_EQ(r.exit_code, 1) << r.output;
  for (const char* said : {"does not fit the window", "the page needs a scroll",
                           "console.error: broken", "must ask for nothing: http://127.0.0.1:9/x"}) {
    EXPECT_NE(r.output.find(said), std::string::npos) << said << "\n" << r.output;
  }
}

}  // namespace
}  // namespace fdit
