// The gallery's 3D panels (`kind: render3d`): a recipe's panels become `fdit render3d TRACE`
// commands on the run's trace, their images show the robot, their captions are read from the
// trace, their mistakes are one message at file:line:column. And the shipped Fig. 1 / Fig. 4
// recipes still draw a run that solves.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "fdit/viz/arm3d/trace_configurations.h"
#include "fdit/viz/gallery/recipe.h"
#include "fdit/viz/gl/draw_list.h"
#include "support/known_trace.h"
#include "support/png_pixels.h"
#include "support/read_file.h"
#include "support/run_command.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;

// How much of the picture is not the 3D view's background.
double drawnShare(const std::string& png_file) {
  const viz::test::PngPixels png(png_file);
  const viz::Rgba background = viz::DrawList{}.background;
  int drawn = 0;
  for (int y = 0; y < png.height(); ++y) {
    for (int x = 0; x < png.width(); ++x) {
      drawn += viz::test::near(png.at({x + 0.5, y + 0.5}), background, 4.0 / 255) ? 0 : 1;
    }
  }
  return static_cast<double>(drawn) / (png.width() * png.height());
}

const std::string kShelf = std::string(FDIT_SOURCE_DIR) + "/scenes/darko-shelf.yaml";

// Seed 4 finds its first path in batch 2 (of 3): enough for transition and path panels.
const char* kRecipe = R"yaml(figure: arm
caption: The robot of one run.
run: {scene: SHELF, planner: fdit, seed: 4, batches: 3, detail: summary}
defaults: {size: 240x180, supersample: 1}
panels:
  - name: start
    kind: render3d
    caption: "seed {seed}: {samples} samples, {invalid} invalid, {solutions} solutions"
  - name: mid
    kind: render3d
    config: transition
    along: 0.25
    frame: robot
    camera: "orbit:-120,25"
    caption: "solution {solution} of {solutions}, cost {cost}, batch {solution_batch}"
  - name: path
    kind: render3d
    config: path
    ghosts: 4
    caption: "{waypoints} waypoints"
  - name: bad
    kind: render3d
    config: sample
    sample: 7
    world: false
    caption: "sample {sample} ({valid}, batch {sample_batch})"
)yaml";

class GalleryRender3d : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = viz::test::outputPath("gallery3d");
    fs::remove_all(dir_);
    fs::create_directories(dir_ + "/recipes");
  }
  std::string recipe(const std::string& text) {
    const std::string path = dir_ + "/recipes/a.yaml";
    std::ofstream(path) << std::regex_replace(text, std::regex("SHELF"), kShelf);
    return path;
  }
  CommandResult gallery() {
    return runCommand("env -u DISPLAY " +
                      fditCommand("gallery " + dir_ + "/recipes --out " + dir_ + "/out -j 2"));
  }
  std::string dir_;
};

TEST_F(GalleryRender3d, PanelsAreRender3dCommandsOnTheRunsTrace) {
  recipe(kRecipe);
  const auto r = gallery();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string out = dir_ + "/out/";
  for (const std::string panel : {"start", "mid", "path", "bad"}) {
    const std::string file = out + "arm-" + panel + ".png";
    ASSERT_TRUE(fs::is_regular_file(file)) << file << "\n" << r.output;
    EXPECT_EQ(viz::test::PngPixels(file).width(), 240) << panel;
    EXPECT_GT(drawnShare(file), panel == "bad" ? 0.02 : 0.3) << panel;
  }
  // The captions hold the trace's numbers.
  const auto recipes = viz::gallery::loadRecipes(dir_ + "/recipes");
  ASSERT_EQ(recipes.runs.size(), 1u);
  const viz::TraceConfigurations t(viz::gallery::runFiles(recipes.runs[0], out + "traces").trace);
  ASSERT_GE(t.solutionCount(), 1u);
  const viz::TraceSolution last = t.solution();
  const viz::TraceSample seven = t.sample(7);
  const std::string index = slurp(out + "index.html");
  const std::vector<std::string> captions = {
      "seed 4: " + std::to_string(t.sampleCount()) + " samples, " +
          std::to_string(t.invalidCount()) + " invalid, " + std::to_string(t.solutionCount()) +
          " solutions",
      "solution " + std::to_string(last.number) + " of " + std::to_string(last.of) + ", cost ",
      "batch " + std::to_string(last.batch), std::to_string(last.path.size()) + " waypoints",
      "sample 7 (" + std::string(seven.valid ? "valid" : "invalid") + ", batch " +
          std::to_string(seven.batch) + ")"};
  for (const std::string& c : captions) EXPECT_NE(index.find(c), std::string::npos) << c;
  // The commands under each panel are the ones that ran.
  EXPECT_NE(index.find("render3d " + out + "traces/"), std::string::npos);
  EXPECT_NE(index.find("--config transition --along 0.25 --camera orbit:-120,25 --frame robot "
                       "--size 240x180 --supersample 1 --out " +
                       out + "arm-mid.png"),
            std::string::npos);
  EXPECT_NE(index.find("--config sample 7 --size 240x180 --supersample 1 --no-world --out"),
            std::string::npos);
}

TEST_F(GalleryRender3d, RecipeMistakesAreOneMessageAtTheirLine) {
  struct Case {
    std::string panel, says;
  };
  const std::vector<Case> cases = {
      {"    colour: red\n", "a.yaml:5:13: unknown setting 'colour' for a render3d panel (x-a)"},
      {"    config: joints\n",
       "a.yaml:5:13: expected config start, goal, transition, path or "
       "sample, got 'joints'"},
      {"    config: sample\n", "a.yaml:4:5: panel x-a has config: sample but no sample: ID"},
      {"    sample: 3\n", "a.yaml:5:13: sample is for config: sample"},
      {"    config: sample\n    sample: -2\n", "a.yaml:6:13: expected sample from 0 to"},
      {"    along: 0.5\n", "a.yaml:5:12: along is for config: transition"},
      {"    config: transition\n    along: 2\n", "a.yaml:6:12: expected along from 0"},
      {"    solution: 1\n", "a.yaml:5:15: solution is for config: transition or path"},
      {"    camera: fisheye\n", "a.yaml:5:13: camera: --camera 'fisheye': expected front"},
      {"    frame: world\n", "a.yaml:5:12: expected frame scene, robot or slot"},
      {"    size: 10x10\n", "a.yaml:5:11: size: expected WIDTHxHEIGHT, each 16..8192"},
      {"    supersample: 9\n", "a.yaml:5:18: expected supersample from 1 to 8"},
      {"    ghosts: 5\n", "a.yaml:5:13: ghosts is for config: path"},
      {"    grid: maybe\n", "a.yaml:5:11:"},
      {"    caption: \"{k}\"\n",
       "a.yaml:5:14: the caption's {k} is not something this panel "
       "knows"},
      {"    caption: \"{sample}\"\n", "a.yaml:5:14: the caption's {sample} is not something"},
      {"    for_each: {!atch: [1, 2]}\n",
       "a.yaml:5:16: expected a plain key in for_each, got a list of 2"},
  };
  for (const Case& c : cases) {
    recipe("figure: x\nrun: {scene: SHELF, batches: 1}\npanels:\n  - name: a\n" + c.panel +
           "    kind: render3d\n");
    const auto r = gallery();
    EXPECT_EQ(r.exit_code, 2) << c.panel << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.panel << r.output;
    EXPECT_FALSE(fs::exists(dir_ + "/out/index.html")) << c.panel;
  }
}

// The recipes pin a seed and a batch count; if the planner changes, the run may no longer
// solve, and this says so (pick the first seed that solves again, as fig4.yaml explains).
TEST(ShippedGallery, Fig1AndFig4DrawARunThatSolves) {
  const std::string out = viz::test::outputPath("fig4");
  fs::remove_all(out);  // plan it here, with this build
  const auto r = runCommand("env -u DISPLAY " +
                            fditCommand("gallery gallery --only fig1 --only fig4 --out " + out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 runs planned"), std::string::npos) << r.output;  // one run, shared
  for (const std::string panel : {"fig1-a", "fig4-a", "fig4-b", "fig4-c", "fig4-d", "fig4-path"}) {
    const std::string file = out + "/" + panel + ".png";
    ASSERT_TRUE(fs::is_regular_file(file)) << panel;
    EXPECT_GT(drawnShare(file), 0.4) << panel;
  }
  const auto recipes = viz::gallery::loadRecipes("gallery", {"fig4"});
  ASSERT_EQ(recipes.runs.size(), 1u);
  const viz::TraceConfigurations t(viz::gallery::runFiles(recipes.runs[0], out + "/traces").trace);
  EXPECT_GE(t.solutionCount(), 1u);
  EXPECT_EQ(t.header().seed, 4u);
  const std::string index = slurp(out + "/index.html");
  std::smatch left;
  EXPECT_FALSE(std::regex_search(index, left, std::regex("\\{[a-z_]+\\}")))
      << "caption placeholder " << left.str() << " was left unfilled";
}

}  // namespace
}  // namespace fdit
