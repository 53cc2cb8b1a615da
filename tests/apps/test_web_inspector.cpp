// The web inspector (scripts/web.sh builds build-web/fdit-inspect.html) in a real headless
// Chromium with WebGL 2 on SwiftShader, opened from file:// as a reviewer opens a CI artifact
// (tests/browser/check_inspector.py drives it over the DevTools protocol): a page with a trace
// embedded opens on it and draws; the keys move the moment and the address follows; a link
// opens its moment, which looks as `fdit inspect --screenshot` draws it; copy puts the
// `fdit render` line on the clipboard; every encoding opens through the file picker, a file
// past the page's limit is refused unread; a cut and a damaged trace show the line that
// `fdit trace validate` prints; a robot trace's view, the 3D picture beside the slice, looks as
// the screenshot's. Skipped where the page or Chromium is missing, except in CI
// (scripts/test.sh builds the page; scripts/deps.sh --tests installs emscripten and chromium).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fdit/viz/replay/query_pick.h"
#include "fdit/viz/replay/trace_frames.h"
#include "support/known_trace.h"
#include "support/run_command.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;

constexpr int kNoBrowser = 77;  // check_inspector.py's exit code when it finds no Chromium

// `s` as one word of a shell command.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The first line of `text`, without its end.
std::string firstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

TEST(WebInspector, OpensItsTraceMovesLinksMatchesTheScreenshotAndShowsValidateLines) {
  const std::string page = FDIT_WEB_PAGE;
  if (!fs::exists(page)) {
    if (std::getenv("CI")) FAIL() << "CI must build the web inspector (scripts/web.sh): " << page;
    GTEST_SKIP() << page << " is not built (bash scripts/web.sh)";
  }
  const std::string dir = viz::test::outputPath("web");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scene = std::string(FDIT_SOURCE_DIR) + "/scenes/corridor-2d.yaml";
  const std::string in_dir = "cd " + quoted(dir) + " && ";
  auto r = runCommand(in_dir + fditCommand("plan --scene " + scene +
                                           " --planner fdit --seed 1 --batches 3 --time 60 "
                                           "--trace corridor.fdtrace.zst"));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  // The moment to link: the query refined the most, at its fourth step (or its last).
  std::uint64_t query = 0;
  std::size_t step = 0;
  {
    viz::TraceFrames frames(dir + "/corridor.fdtrace.zst");
    const auto picked = viz::pickQuery(frames.trace(), viz::PickRule::kMostSteps);
    ASSERT_TRUE(picked);
    query = *picked;
    const viz::SliceFrame f = frames.frame(viz::Moment::atQuery(query, 0));
    step = std::min<std::size_t>(3, f.query->steps.size() - 1);
  }
  const std::string moment = "query=" + std::to_string(query) + "&step=" + std::to_string(step);
  r = runCommand(in_dir + fditCommand("inspect corridor.fdtrace.zst --query " +
                                      std::to_string(query) + " --step " + std::to_string(step) +
                                      " --size 1280x800 --screenshot reference.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  // A robot trace: its view shows the query step in 3D beside the slice.
  r = runCommand(in_dir + fditCommand("plan --scene " + std::string(FDIT_SOURCE_DIR) +
                                      "/scenes/darko-shelf.yaml --planner fdit --seed 4 "
                                      "--batches 2 --trace darko.fdtrace.zst"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::uint64_t robot_query = 0;
  {
    viz::TraceFrames frames(dir + "/darko.fdtrace.zst");
    const auto picked = viz::pickQuery(frames.trace(), viz::PickRule::kMostSteps);
    ASSERT_TRUE(picked);
    robot_query = *picked;
  }
  r = runCommand(in_dir +
                 fditCommand("inspect darko.fdtrace.zst --query " + std::to_string(robot_query) +
                             " --size 1280x800 --screenshot darko-reference.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  // Every encoding, for the file picker.
  std::vector<std::string> traces;
  for (const char* name : {"every.jsonl", "every.jsonl.zst", "every.fdtrace"}) {
    r = runCommand(in_dir + fditCommand(std::string("trace convert corridor.fdtrace.zst ") + name));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    traces.push_back(dir + "/" + name);
  }
  traces.push_back(dir + "/corridor.fdtrace.zst");

  // A cut trace (the first 60 % of the binary one) and a damaged one (bytes flipped inside a
  // record), with what validate says of each.
  std::string bytes;
  {
    std::ifstream in(dir + "/every.fdtrace", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(bytes.size(), 10000u);
  std::ofstream(dir + "/cut.fdtrace", std::ios::binary) << bytes.substr(0, bytes.size() * 6 / 10);
  std::string damaged = bytes;
  for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 8; ++i) damaged[i] ^= 0x5a;
  std::ofstream(dir + "/damaged.fdtrace", std::ios::binary) << damaged;
  r = runCommand(in_dir + fditCommand("trace validate cut.fdtrace"));
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const std::string cut_line = firstLine(r.output);
  r = runCommand(in_dir + fditCommand("trace validate damaged.fdtrace"));
  ASSERT_EQ(r.exit_code, 2) << r.output;
  const std::string prefix = "fdit: error: ";
  ASSERT_EQ(r.output.rfind(prefix, 0), 0u) << r.output;
  const std::string damaged_line = firstLine(r.output.substr(prefix.size()));

  // A file past the page's limit (512 MiB; sparse, nothing is written).
  std::ofstream(dir + "/big.fdtrace").close();
  fs::resize_file(dir + "/big.fdtrace", (512ull << 20) + 1);

  const std::string web =
      "bash " + quoted(std::string(FDIT_SOURCE_DIR) + "/scripts/web.sh") + " --embed ";
  for (const char* name :
       {"corridor.fdtrace.zst", "cut.fdtrace", "damaged.fdtrace", "darko.fdtrace.zst"}) {
    const std::string html = fs::path(name).stem().stem().string() + ".html";
    r = runCommand(web + quoted(dir + "/" + name) + " " + quoted(dir + "/" + html));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }

  std::string command =
      "python3 " + quoted(std::string(FDIT_SOURCE_DIR) + "/tests/browser/check_inspector.py") +
      " --page " + quoted(dir + "/corridor.html") + " --moment " + quoted(moment) +
      " --reference " + quoted(dir + "/reference.png") + " --cut " + quoted(dir + "/cut.html") +
      " --cut-message " + quoted(cut_line) + " --damaged " + quoted(dir + "/damaged.html") +
      " --damaged-message " + quoted(damaged_line) + " --oversized " +
      quoted(dir + "/big.fdtrace") + " --match " + quoted(dir + "/darko.html") +
      " query=" + std::to_string(robot_query) + " " + quoted(dir + "/darko-reference.png") +
      " --traces";
  for (const std::string& t : traces) command += " " + quoted(t);
  if (const char* shots = std::getenv("FDIT_TEST_OUTPUT_DIR")) {
    command += " --screenshots " + quoted(std::string(shots) + "/web");
  }
  r = runCommand(command);
  if (r.exit_code == kNoBrowser) {
    if (std::getenv("CI")) FAIL() << "CI must run the browser test: " << r.output;
    GTEST_SKIP() << r.output;
  }
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(" 0 failed"), std::string::npos) << r.output;
  fs::remove(dir + "/big.fdtrace");

  // The checker can fail: the picture of another moment is not the moment's, a line that is
  // not validate's is not taken for it. Another query, not another step: a step apart at this
  // query changes about 1 % of the pixels, the threshold itself, so that negative passed or
  // failed from run to run (the state check above tells the steps apart).
  const std::uint64_t other_query = query == 0 ? 1 : 0;
  r = runCommand(in_dir +
                 fditCommand("inspect corridor.fdtrace.zst --query " + std::to_string(other_query) +
                             " --size 1280x800 --screenshot other-moment.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = runCommand("python3 " +
                 quoted(std::string(FDIT_SOURCE_DIR) + "/tests/browser/check_inspector.py") +
                 " --page " + quoted(dir + "/corridor.html") + " --moment " + quoted(moment) +
                 " --reference " + quoted(dir + "/other-moment.png") + " --cut " +
                 quoted(dir + "/cut.html") + " --cut-message 'cut.fdtrace: valid'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL: the picture matches"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("FAIL: the cut trace shows validate's line"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace fdit
