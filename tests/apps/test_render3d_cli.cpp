#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "support/png_pixels.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;

class Render3dCli : public test::ScratchFolder {
 protected:
};

TEST_F(Render3dCli, DrawsTheGoalWithNoDisplay) {
  const auto out = file("goal.png");
  const auto r = runCommand("env -u DISPLAY " +
                            fditCommand("render3d --scene scenes/darko-shelf.yaml --config goal "
                                        "--size 320x240 --supersample 2 --out " +
                                        out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const viz::test::PngPixels png(out);
  EXPECT_EQ(png.width(), 320);
  EXPECT_EQ(png.height(), 240);
  EXPECT_NE(r.output.find("wrote " + out), std::string::npos) << r.output;
}

TEST_F(Render3dCli, TheSlotCameraShowsTheContainerBetweenTheLargeOnes) {
  const auto out = file("slot.png");
  const auto r = runCommand(fditCommand(
      "render3d --scene scenes/darko-shelf.yaml --config goal --camera slot --size 400x300 "
      "--out " +
      out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Seen from behind the shelf, close up: the large blue containers fill both sides, the gray
  // one the middle, so the 5 mm on either side lie between them in the picture.
  const viz::test::PngPixels png(out);
  auto blue = [](const viz::Rgba& c) { return c.b > c.r + 0.2; };
  auto gray = [](const viz::Rgba& c) { return std::abs(c.b - c.r) < 0.06 && c.r > 0.2; };
  for (double x : {20.0, 60.0, 340.0, 380.0}) {
    EXPECT_TRUE(blue(png.at({x, 150}))) << x << ": " << viz::test::describe(png.at({x, 150}));
  }
  for (double x : {120.0, 200.0, 280.0}) {
    EXPECT_TRUE(gray(png.at({x, 150}))) << x << ": " << viz::test::describe(png.at({x, 150}));
  }
}

TEST_F(Render3dCli, DrawsAPathFromAPathFile) {
  const auto path = file("path.txt");
  std::ofstream(path) << "-0.45 1.757202469 1.271028998 -0.022815714 -1.712388277 0.137471559 "
                         "2.981862025 0.829322684\n"
                         "0.15 0.065344981 -0.161964283 -0.065550245 -2.510433101 -0.014828818 "
                         "2.348755658 -0.774340280\n";
  const auto out = file("path.png");
  const auto r = runCommand(
      fditCommand("render3d --scene scenes/darko-shelf.yaml --config path --ghosts 5 --path " +
                  path + " --size 320x240 --camera orbit:-60,30 --out " + out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out));
}

TEST_F(Render3dCli, CollidingJointsAreReported) {
  const auto out = file("bad.png");
  const auto r = runCommand(
      fditCommand("render3d --scene scenes/darko-shelf.yaml --config joints=0,0,0,0,-1.5,0,0.02,0 "
                  "--size 160x120 --out " +
                  out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("link 'panda_link5' touches link 'panda_link7'"), std::string::npos)
      << r.output;
}

TEST_F(Render3dCli, MistakesExitWithCodeTwoAndNoFile) {
  const auto out = file("x.png");
  const auto bad_path = file("bad-path.txt");
  std::ofstream(bad_path) << "1 2 3\n";
  const std::pair<std::string, std::string> cases[] = {
      {"--config transition", "needs --path"},
      {"--config joints=1,2", "needs 8 values"},
      {"--camera fisheye", "--camera 'fisheye'"},
      {"--size 10x10", "--size '10x10'"},
      {"--config path --path " + bad_path, bad_path + ":1: expected 8 joint values, got 3"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = runCommand(
        fditCommand("render3d --scene scenes/darko-shelf.yaml " + args + " --out " + out));
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const auto r = runCommand(fditCommand("render3d --scene scenes/dw-r4.yaml --out " + out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("has no robot section"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fdit
