// `fdit render3d TRACE` as a user runs it, with no display: the configurations come from the
// trace alone (its embedded scene, its samples, its solutions), they are drawn where forward
// kinematics puts them, and bad input is one message and exit code 2.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fdit/scene/scene_checkers.h"
#include "fdit/viz/arm3d/arm_figure.h"
#include "fdit/viz/arm3d/camera.h"
#include "fdit/viz/gl/draw_list.h"
#include "support/arm_pixels.h"
#include "support/png_pixels.h"
#include "support/read_file.h"
#include "support/robot_fixture.h"
#include "support/robot_trace.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;
using robot::testing::shelfScene;

constexpr int kWidth = 320, kHeight = 240;
// Eye and target in metres: the robot seen from the front right, all of it inside the image.
const std::string kLook = "look:0.6,-3.2,1.4,-0.1,0.1,0.6";

class Render3dTrace : public test::ScratchFolder {
 protected:
  void SetUp() override {
    ScratchFolder::SetUp();
    trace_ = file("run.jsonl");
    robot::testing::writeShelfTrace(trace_);
  }

  // render3d with no DISPLAY, from the test's folder: no scenes/ there, so nothing but the
  // trace can supply the scene.
  CommandResult render3d(const std::string& args) const {
    return runCommand("cd '" + dir_.string() + "' && env -u DISPLAY " +
                      fditCommand("render3d " + args));
  }
  // The robot alone at 320x240 through kLook, so every pixel is robot or background.
  CommandResult robotAlone(const std::string& args, const std::string& out) const {
    return render3d(trace_ + " " + args + " --no-world --no-grid --no-caption --camera " + kLook +
                    " --size 320x240 --out " + out);
  }
  void expectRobotAt(const std::string& png_file, const std::vector<double>& q,
                     const std::string& what) const {
    const viz::test::PngPixels png(png_file);
    ASSERT_EQ(png.width(), kWidth);
    ASSERT_EQ(png.height(), kHeight);
    const viz::Camera camera = viz::cameraFromSpec(kLook, {}, double(kWidth) / kHeight);
    const auto checker = scene::makeRobotChecker(shelfScene());
    const auto at = [&png](int x, int y) { return png.at({x + 0.5, y + 0.5}); };
    const auto checks = viz::test::expectRobotAloneAt(at, kWidth, kHeight, camera, checker, q,
                                                      viz::DrawList{}.background, what);
    EXPECT_GT(checks.centres, 20) << what;
    EXPECT_GT(checks.outside, 1000) << what;
  }
  int count(const std::string& png_file, bool (*is)(const viz::Rgba&)) const {
    const viz::test::PngPixels png(png_file);
    return viz::test::countPixels(
        [&png](int x, int y) {
          return png.at({x + 0.5, y + 0.5});
        },
        png.width(), png.height(), is);
  }

  std::string trace_;
};

TEST_F(Render3dTrace, DrawsTheTracesConfigurationsWhereForwardKinematicsPutsThem) {
  const scene::Scene& scene = shelfScene();
  struct Case {
    std::string args;
    std::vector<double> q;
  };
  const std::vector<Case> cases = {
      {"--config start", scene.start},
      {"--config goal", scene.goal},
      {"--config sample 2", robot::testing::kValidMid},
      // Solution 1 is 0, 2, 1; the transition lies 30 % along it by joint-space length.
      {"--config transition --solution 1 --along 0.3",
       viz::configurationAlong({scene.start, robot::testing::kValidMid, scene.goal}, 0.3)},
      // The last solution (0, 5, 1) by default, and halfway along it.
      {"--config transition",
       viz::configurationAlong({scene.start, robot::testing::kOtherMid, scene.goal}, 0.5)},
  };
  for (const Case& c : cases) {
    const std::string out = file("robot.png");
    const auto r = robotAlone(c.args, out);
    ASSERT_EQ(r.exit_code, 0) << c.args << ": " << r.output;
    expectRobotAt(out, c.q, c.args);
  }
}

TEST_F(Render3dTrace, SaysWhichSolutionAndSampleItDrew) {
  const auto last = render3d(trace_ + " --config path --size 160x120 --out " + file("a.png"));
  ASSERT_EQ(last.exit_code, 0) << last.output;
  EXPECT_NE(last.output.find("solution 2 of 2: cost "), std::string::npos) << last.output;
  EXPECT_NE(last.output.find("in batch 2, 3 waypoints"), std::string::npos) << last.output;
  const auto first =
      render3d(trace_ + " --config path --solution 1 --size 160x120 --out " + file("b.png"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("solution 1 of 2: cost "), std::string::npos) << first.output;
  const auto valid = render3d(trace_ + " --config sample 5 --size 160x120 --out " + file("c.png"));
  ASSERT_EQ(valid.exit_code, 0) << valid.output;
  EXPECT_NE(valid.output.find("sample 5 (added in batch 2): valid"), std::string::npos)
      << valid.output;
  EXPECT_EQ(valid.output.find("in collision"), std::string::npos) << valid.output;
}

TEST_F(Render3dTrace, InvalidSamplesHaveTheirCollidingBodiesInRed) {
  // Self-collision, the robot alone: red where the wrist folds, nothing red when asked not to.
  const std::string folded = file("folded.png");
  const auto r = robotAlone("--config sample 3", folded);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("sample 3 (added in batch 1): invalid"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("link 'panda_link5' touches link 'panda_link7'"), std::string::npos)
      << r.output;
  EXPECT_GT(count(folded, viz::test::isRed), 100);
  const std::string plain = file("plain.png");
  ASSERT_EQ(robotAlone("--config sample 3 --no-highlight", plain).exit_code, 0);
  EXPECT_EQ(count(plain, viz::test::isRed), 0);
  // A collision with the world names the box; a valid sample has nothing red.
  const std::string into = file("into.png");
  const auto w = render3d(trace_ + " --config sample 4 --size 320x240 --out " + into);
  ASSERT_EQ(w.exit_code, 0) << w.output;
  EXPECT_NE(w.output.find("touches 'large container left'"), std::string::npos) << w.output;
  EXPECT_GT(count(into, viz::test::isRed), 100);
  const std::string valid = file("valid.png");
  ASSERT_EQ(robotAlone("--config sample 2", valid).exit_code, 0);
  EXPECT_EQ(count(valid, viz::test::isRed), 0);
}

TEST_F(Render3dTrace, PathShowsTheEndEffectorTrail) {
  const std::string path = file("path.png");
  const auto r = robotAlone("--config path --ghosts 4", path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(count(path, viz::test::isMagenta), 40);
  const std::string goal = file("goal.png");
  ASSERT_EQ(robotAlone("--config goal", goal).exit_code, 0);
  EXPECT_EQ(count(goal, viz::test::isMagenta), 0);
}

TEST_F(Render3dTrace, ATruncatedTraceDrawsWhatItsWholeRecordsHoldAndNoMore) {
  // One record a line: header, batch 0, batch 1, solution 1, batch 2, solution 2, end.
  std::istringstream lines(slurp(trace_));
  std::vector<std::string> record;
  for (std::string line; std::getline(lines, line);) record.push_back(line + "\n");
  ASSERT_EQ(record.size(), 7u);
  auto cut = [&](std::size_t whole, const std::string& tail) {
    const std::string path = file("cut-" + std::to_string(whole) + ".jsonl");
    std::string bytes;
    for (std::size_t i = 0; i < whole; ++i) bytes += record[i];
    std::ofstream(path, std::ios::binary) << bytes << tail;
    return path;
  };
  // Cut inside solution 2: solution 1 is still drawn, with a warning.
  const std::string after_first = cut(5, record[5].substr(0, 20));
  const auto drawn =
      render3d(after_first + " --config path --size 160x120 --out " + file("first.png"));
  EXPECT_EQ(drawn.exit_code, 0) << drawn.output;
  EXPECT_NE(drawn.output.find("warning: " + after_first + " is truncated"), std::string::npos)
      << drawn.output;
  EXPECT_NE(drawn.output.find("solution 1 of 1"), std::string::npos) << drawn.output;
  // Cut inside solution 1: no path to draw, and it says why; no image.
  const std::string before = cut(3, record[3].substr(0, 30));
  const std::string out = file("none.png");
  for (const std::string config : {"path", "transition"}) {
    const auto r = render3d(before + " --config " + config + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(before + " holds no solution (the trace is truncated: only its "
                                     "first 2 records are whole)"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
  const auto missing = render3d(before + " --config sample 5 --out " + out);
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("has no sample 5; its 5 samples have ids 0..4 (the trace is "
                                "truncated"),
            std::string::npos)
      << missing.output;
  // Cut inside the header: nothing to draw from at all.
  const std::string header = cut(0, record[0].substr(0, 100));
  const auto none = render3d(header + " --out " + out);
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find(header), std::string::npos) << none.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Render3dTrace, MistakesExitWithCodeTwoAndNoFile) {
  const std::string box = file("box.jsonl");
  robot::testing::writeBoxWorldTrace(box);
  const std::string out = file("x.png");
  const std::pair<std::string, std::string> cases[] = {
      {box, "records a run on 'corridor-2d' (an R^2 box world), not a robot scene"},
      {trace_ + " --config sample 99", "has no sample 99; its 6 samples have ids 0..5"},
      {trace_ + " --config sample", "--config sample needs a sample id"},
      {trace_ + " --config sample -1", "--config sample -1: expected a sample id"},
      {trace_ + " --config path --solution 3", "holds 2 solutions (1..2), so no solution 3"},
      {trace_ + " --config path --solution 0", "--solution 0: solutions are numbered from 1"},
      {trace_ + " --config transition --along 1.5", "--along 1.5: expected a fraction"},
      {trace_ + " --config start --along 0.5", "--along is for --config transition"},
      {trace_ + " --config goal --solution 1", "--solution is for --config transition or path"},
      {trace_ + " --frame world", "--frame 'world': expected scene, robot or slot"},
      {trace_ + " --config path --path " + file("p.txt"), "--path is for --scene"},
      {"--config goal " + trace_, "--config goal takes no value, but '" + trace_ + "'"},
      {trace_ + " --scene scenes/darko-shelf.yaml", "either a TRACE or a --scene FILE"},
      {"", "either a TRACE or a --scene FILE"},
      {file("missing.jsonl"), "missing.jsonl"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = render3d(args + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

}  // namespace
}  // namespace fdit
