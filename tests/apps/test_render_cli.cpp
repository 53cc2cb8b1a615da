// `fdit render` as a user runs it: a real planner trace drawn at each kind of moment, and bad
// input (no such query, a step out of range, dims outside the dimension, a scene that cannot
// be rebuilt, a bad option) as one message and exit code 2; a truncated trace still draws,
// with a warning.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "support/known_trace.h"
#include "support/png_pixels.h"
#include "support/read_file.h"
#include "support/run_command.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;

class RenderCli : public ::testing::Test {
 protected:
  // One small FDIT* run on the corridor, planned once for the suite.
  static void SetUpTestSuite() {
    // Per process: ctest runs each test in its own process, side by side.
    trace_ = new std::string(
        viz::test::outputPath("render-cli-corridor-" + std::to_string(getpid()) + ".jsonl"));
    const auto r = runCommand(fditCommand(
        "plan --scene scenes/corridor-2d.yaml --planner fdit --seed 3 --batches 2 --time 30 "
        "--set samples_per_batch=60 --trace " +
        *trace_));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove(*trace_);
    delete trace_;
  }
  static CommandResult render(const std::string& args) {
    return runCommand(fditCommand("render " + *trace_ + " " + args));
  }
  static std::string out(const std::string& name) { return viz::test::outputPath(name); }

  static std::string* trace_;
};
std::string* RenderCli::trace_ = nullptr;

// The --all-steps files of one query (and a stepper's frames, drawn by the same code) share one
// log arrow scale, the widest any of its steps needs, as a row's panels do. Fig. 3's query,
// whose steps alone span 1, 1 and 2 decades.
TEST_F(RenderCli, TheStepsOfAQueryShareOneArrowScale) {
  const std::string trace = out("fig3-run.fdtrace");
  auto r = runCommand(fditCommand(
      "plan --scene scenes/corridor-2d.yaml --planner fdit --seed 14 --batches 3 --time 60 "
      "--set samples_per_batch=50 --trace " +
      trace));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto decades = [](const std::string& svg) {
    const auto at = svg.find("|F|, ");
    return at == std::string::npos ? std::string() : svg.substr(at, svg.find(')', at) - at);
  };
  std::vector<std::string> alone;
  for (int s = 0; s < 3; ++s) {
    const std::string file = out("alone.svg");
    r = runCommand(fditCommand("render " + trace + " --query 65 --step " + std::to_string(s) +
                               " --out " + file));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    alone.push_back(decades(slurp(file)));
  }
  ASSERT_EQ(alone, (std::vector<std::string>{"|F|, 1 decade", "|F|, 1 decade", "|F|, 2 decades"}));
  r = runCommand(fditCommand("render " + trace + " --query 65 --all-steps --out " + out("s.svg")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(decades(slurp(out("s-step" + std::to_string(s) + ".svg"))), "|F|, 2 decades");
  }
}

TEST_F(RenderCli, DrawsEveryKindOfMomentAndPrintsThePaths) {
  for (const std::string moment :
       {"--final", "--batch 1", "--time 0.001", "--pick first-refined", "--query 0 --step 0"}) {
    const std::string file = out("moment.png");
    fs::remove(file);
    const auto r = render(moment + " --size 400x420 --out " + file);
    EXPECT_EQ(r.exit_code, 0) << moment << ": " << r.output;
    EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
    const viz::test::PngPixels image(file);
    EXPECT_EQ(image.width(), 400);
    EXPECT_EQ(image.height(), 420);
  }
}

TEST_F(RenderCli, AllStepsWritesAFilePerStep) {
  const auto r = render("--pick most-steps --all-steps --size 300x320 --out " + out("s.svg"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(out("s-step0.svg")), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(out("s-step1.svg")), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out("s-step1.svg")));
}

TEST_F(RenderCli, PdfIsAnOutputAsPngAndSvgAre) {
  auto r = render("--pick most-steps --row --size 300x320 --out " + out("row.pdf"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(slurp(out("row.pdf")).rfind("%PDF-", 0), 0u);
  r = render("--batch 1 --out " + out("b1.pdf"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(slurp(out("b1.pdf")).rfind("%PDF-", 0), 0u);
}

TEST_F(RenderCli, RowWritesOneFileWithEveryStep) {
  const auto r = render("--pick most-steps --row --size 300x320 --out " + out("row.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(out("row.png")), std::string::npos) << r.output;
  const viz::test::PngPixels image(out("row.png"));
  EXPECT_EQ(image.width() % 300, 0);  // a panel of 300 px per step, at least two
  EXPECT_GE(image.width(), 600);
  EXPECT_GT(image.height(), 320);  // and the legend strip under them
}

TEST_F(RenderCli, BadRequestsAreOneMessageAndExitCodeTwo) {
  struct Case {
    std::string args, says;
  };
  const std::vector<Case> cases = {
      {"--query 999999 --out " + out("x.png"), "has no query 999999; its queries are 0.."},
      {"--query 0 --step 40 --out " + out("x.png"), "so no step 40"},
      {"--final --dims 0,2 --out " + out("x.png"),
       "--dims 0,2 does not fit the run: it is 2-D, so the axes are 0..1"},
      {"--final --dims 1 --out " + out("x.png"), "--dims 1: expected two axis indices"},
      {"--final --layers=-trees --out " + out("x.png"), "unknown layer 'trees'"},
      {"--batch 99 --out " + out("x.png"), "has no batch 99; its batches are 0..2"},
      {"--final --out " + out("x.jpg"), "must end in .png, .svg, .pdf or .html"},
      {"--batch 1 --step 2 --out " + out("x.png"), "belong to a query moment"},
      {"--query 0 --row --steps 0,0 --out " + out("x.png"), "step 0 is listed twice"},
      {"--query 0 --row --steps 1,x --out " + out("x.png"), "expected a step number"},
      {"--query 0 --row --all-steps --out " + out("x.png"), "exclude each other"},
  };
  for (const Case& c : cases) {
    const auto r = render(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << ": " << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(out("x.png")));
}

TEST_F(RenderCli, ATruncatedTraceDrawsWhatItHoldsAndWarns) {
  const std::string bytes = slurp(*trace_);
  const std::string cut = out("cut.jsonl");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() * 2 / 3);
  const std::string file = out("cut.png");
  const auto r = runCommand(fditCommand("render " + cut + " --final --out " + file));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: " + cut + " is truncated after byte"), std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::is_regular_file(file));
}

TEST_F(RenderCli, ATraceWhoseSceneCannotBeRebuiltIsAClearError) {
  std::string bytes = slurp(*trace_);
  const auto at = bytes.find("start: [");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 8, "start: [0.5, 0.2, ");  // four coordinates in a 2-D scene
  const std::string bad = out("bad-scene.jsonl");
  std::ofstream(bad, std::ios::binary) << bytes;
  const auto r = runCommand(fditCommand("render " + bad + " --final --out " + out("b.png")));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the scene embedded in the trace cannot be rebuilt"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("start"), std::string::npos) << r.output;
}

TEST_F(RenderCli, ANonTraceIsAClearError) {
  const std::string junk = out("junk.jsonl");
  std::ofstream(junk) << "not a trace\n";
  const auto r = runCommand(fditCommand("render " + junk + " --final --out " + out("j.png")));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(junk), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fdit
