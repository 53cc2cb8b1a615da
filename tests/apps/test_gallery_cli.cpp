// `fdit gallery` as a user runs it: every file its recipes name is made, index.html lists each
// with its caption and the commands that remake it (and those commands do), traces are cached
// and reused, recipe mistakes are one message at file:line:column. And the shipped recipes
// load, and Fig. 3's query still tells the paper's story.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "fdit/common/folder_lock.h"
#include "fdit/trace/trace_index.h"
#include "fdit/viz/gallery/gallery.h"
#include "fdit/viz/gallery/recipe.h"
#include "support/known_trace.h"
#include "support/png_pixels.h"
#include "support/read_file.h"
#include "support/run_command.h"

namespace fdit {
namespace {

namespace fs = std::filesystem;

std::string unescapeHtml(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}}) {
    for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
      s.replace(at, from.size(), to);
    }
  }
  return s;
}

const std::string kScene = std::string(FDIT_SOURCE_DIR) + "/scenes/corridor-2d.yaml";

class GalleryCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = viz::test::outputPath("gallery");
    fs::remove_all(dir_);
    fs::create_directories(dir_ + "/recipes");
  }
  std::string recipe(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/recipes/" + name;
    std::ofstream(path) << text;
    return path;
  }
  CommandResult gallery(const std::string& args = "") {
    return runCommand(
        fditCommand("gallery " + dir_ + "/recipes --out " + dir_ + "/out -j 2 " + args));
  }
  std::string dir_;
};

const char* kTwoRecipes[2] = {
    R"(figure: demo
title: A demo figure
caption: Two panels of one run.
run: {scene: SCENE, planner: fdit, seed: 2, batches: 2, set: {samples_per_batch: 40}}
defaults: {size: 300x320}
panels:
  - name: start
    batch: 0
    format: [png, svg]
    caption: "Batch {batch}: {samples} samples"
  - name: query
    pick: most-steps
    caption: "query {query}: {negatives} of {k} invalid at step {step} of 0-{last_step}"
)",
    R"(figure: strip
run: {scene: SCENE, planner: eit, seed: 2, batches: 2, path: true}
defaults: {size: 300x320, layers: [-legend]}
panels:
  - name: "b{batch}"
    for_each: {batch: [1, 2]}
    caption: "after batch {batch}, best cost {cost}"
)"};

std::string withScene(std::string text) {
  return std::regex_replace(text, std::regex("SCENE"), kScene);
}

TEST_F(GalleryCli, MakesEveryFileItsRecipesNameAndAnIndexWithCaptionsAndCommands) {
  recipe("a.yaml", withScene(kTwoRecipes[0]));
  recipe("b.yaml", withScene(kTwoRecipes[1]));
  const auto r = gallery();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string out = dir_ + "/out/";
  const std::vector<std::string> files = {"demo-start.png", "demo-start.svg", "demo-query.png",
                                          "strip-b1.png", "strip-b2.png"};
  const std::string index = slurp(out + "index.html");
  for (const std::string& f : files) {
    EXPECT_TRUE(fs::is_regular_file(out + f)) << f;
    EXPECT_NE(r.output.find(out + f), std::string::npos) << f << " has no progress line";
    EXPECT_NE(index.find("href=\"" + f + "\""), std::string::npos) << f << " is not in the index";
  }
  EXPECT_EQ(viz::test::PngPixels(out + "strip-b2.png").width(), 300);
  // Captions are filled from the traces.
  EXPECT_NE(index.find("Batch 0: 2 samples"), std::string::npos);
  EXPECT_EQ(index.find("{negatives}"), std::string::npos);
  EXPECT_NE(index.find("after batch 2, best cost "), std::string::npos);
  EXPECT_NE(index.find("A demo figure"), std::string::npos);
  EXPECT_NE(r.output.find("5 files, 0 failed, 2 runs planned, 0 reused"), std::string::npos)
      << r.output;
  // `path: true` adds --path to the run's plan command, and the file is there for panels.
  std::size_t paths = 0;
  for (const auto& e : fs::directory_iterator(out + "traces")) {
    paths += e.path().extension() == ".path" && fs::file_size(e.path()) > 0;
  }
  EXPECT_EQ(paths, 1u);
  EXPECT_NE(index.find(".fdtrace.path"), std::string::npos);
}

// The 2D panels are drawn by fdit-draw, which has no OSMesa; a 3D panel's child is fdit-draw3d.
TEST_F(GalleryCli, A3dPanelIsDrawnBesideA2dOne) {
  recipe("a.yaml",
         std::string(R"(figure: mixed
run: {scene: )") +
             FDIT_SOURCE_DIR +
             R"(/scenes/darko-shelf.yaml, planner: fdit, seed: 4, batches: 1, detail: summary}
panels:
  - name: view
    kind: render3d
    config: start
    size: 160x120
  - name: slice
    size: 200x200
)");
  const auto r = gallery();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"mixed-view.png", "mixed-slice.png"}) {
    EXPECT_GT(fs::file_size(dir_ + "/out/" + file), 0u) << file << "\n" << r.output;
  }
}

TEST_F(GalleryCli, ThePrintedCommandsRemakeTheFiles) {
  recipe("a.yaml", withScene(kTwoRecipes[0]));
  ASSERT_EQ(gallery().exit_code, 0);
  const std::string index = slurp(dir_ + "/out/index.html");
  // The query panel's commands: a plan into its trace, then a render of it.
  const auto panel = index.find("href=\"demo-query.png\"");
  ASSERT_NE(panel, std::string::npos);
  const auto pre = index.find("<pre>", panel), end = index.find("</pre>", panel);
  std::istringstream lines(unescapeHtml(index.substr(pre + 5, end - pre - 5)));
  std::string plan, render;
  std::getline(lines, plan);
  std::getline(lines, render);
  EXPECT_NE(plan.find(" plan --scene "), std::string::npos) << plan;
  EXPECT_NE(render.find(" render "), std::string::npos) << render;
  const std::string file = dir_ + "/out/demo-query.png";
  const std::string trace = dir_ + "/out/traces";
  fs::remove(file);
  fs::remove_all(trace);
  fs::create_directories(trace);
  const auto p = runCommand(plan);
  ASSERT_EQ(p.exit_code, 0) << plan << "\n" << p.output;
  const auto d = runCommand(render);
  ASSERT_EQ(d.exit_code, 0) << render << "\n" << d.output;
  EXPECT_TRUE(fs::is_regular_file(file));
}

TEST_F(GalleryCli, ReusesCachedTracesAndReplansWhenAsked) {
  recipe("b.yaml", withScene(kTwoRecipes[1]));
  ASSERT_EQ(gallery().exit_code, 0);
  const auto again = gallery();
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find(": reusing "), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("0 runs planned, 1 reused"), std::string::npos) << again.output;
  // A cut trace (a killed gallery) is planned again.
  for (const auto& e : fs::directory_iterator(dir_ + "/out/traces")) {
    const std::string bytes = slurp(e.path().string());
    std::ofstream(e.path(), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  const auto cut = gallery();
  EXPECT_NE(cut.output.find("1 runs planned, 0 reused"), std::string::npos) << cut.output;
  const auto replan = gallery("--replan");
  EXPECT_NE(replan.output.find("1 runs planned, 0 reused"), std::string::npos) << replan.output;
}

TEST_F(GalleryCli, OnlyMakesTheFiguresNamed) {
  recipe("a.yaml", withScene(kTwoRecipes[0]));
  recipe("b.yaml", withScene(kTwoRecipes[1]));
  const auto r = gallery("--only strip");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir_ + "/out/strip-b1.png"));
  EXPECT_FALSE(fs::exists(dir_ + "/out/demo-start.png"));
  EXPECT_NE(r.output.find("1 runs planned"), std::string::npos) << r.output;
  const auto unknown = gallery("--only fig9");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("--only fig9: no recipe makes that figure; they make demo, strip"),
            std::string::npos)
      << unknown.output;
}

TEST_F(GalleryCli, OnlyRedrawsItsFiguresAndKeepsTheRestOfTheIndex) {
  recipe("a.yaml", withScene(kTwoRecipes[0]));
  recipe("b.yaml", withScene(kTwoRecipes[1]));
  ASSERT_EQ(gallery().exit_code, 0);
  const std::string out = dir_ + "/out/";
  const std::string before = slurp(out + "index.html");
  const auto strip_before = before.find("id=\"strip\""), demo_before = before.find("id=\"demo\"");
  ASSERT_NE(strip_before, std::string::npos);
  ASSERT_LT(demo_before, strip_before);  // a.yaml before b.yaml
  fs::remove(out + "strip-b1.png");
  const auto r = gallery("--only strip");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out + "strip-b1.png"));
  const std::string after = slurp(out + "index.html");
  // Both figures, in the recipes' order; demo's entry as it was, strip's drawn anew.
  const auto demo = after.find("id=\"demo\""), strip = after.find("id=\"strip\"");
  ASSERT_NE(demo, std::string::npos) << after;
  ASSERT_NE(strip, std::string::npos);
  EXPECT_LT(demo, strip);
  EXPECT_NE(after.find("href=\"demo-query.png\""), std::string::npos);
  EXPECT_NE(after.find("href=\"strip-b2.png\""), std::string::npos);
  EXPECT_EQ(before.substr(demo_before, strip_before - demo_before),
            after.substr(demo, strip - demo));
  EXPECT_NE(after.find("--only strip"), std::string::npos);
  EXPECT_NE(after.find("1 figure kept as an earlier run drew them"), std::string::npos);
  // A figure whose files are gone is not kept.
  fs::remove(out + "demo-start.png");
  ASSERT_EQ(gallery("--only strip").exit_code, 0);
  EXPECT_EQ(slurp(out + "index.html").find("id=\"demo\""), std::string::npos);
}

TEST_F(GalleryCli, ThePanelsOfOneFigureShareOneArrowScale) {
  recipe("q.yaml", withScene(R"(figure: q
run: {scene: SCENE, planner: fdit, seed: 2, batches: 2, set: {samples_per_batch: 40}}
defaults: {size: 300x320}
panels:
  - name: row
    pick: most-steps
    row: true
  - name: first
    pick: most-steps
    step: 0
  - name: chosen
    pick: most-steps
  - name: batch
    batch: 1
)"));
  const auto r = gallery();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string index = unescapeHtml(slurp(dir_ + "/out/index.html"));
  const std::regex decades(R"(--arrow-decades ([0-9.]+) .*--out \S*q-(\w+)\.png)");
  std::map<std::string, std::string> scale;
  for (auto it = std::sregex_iterator(index.begin(), index.end(), decades);
       it != std::sregex_iterator(); ++it) {
    scale[(*it)[2]] = (*it)[1];
  }
  ASSERT_EQ(scale.size(), 3u) << index;  // the three query panels; a batch has no charges
  EXPECT_EQ(scale["row"], scale["first"]);
  EXPECT_EQ(scale["row"], scale["chosen"]);
}

TEST_F(GalleryCli, RecipeMistakesAreOneMessageAtTheirLine) {
  struct Case {
    std::string text, says;
  };
  const std::string run = "run: {scene: " + kScene + ", planner: fdit, batches: 1}\n";
  const std::vector<Case> cases = {
      {"figure: x\n" + run + "panels:\n  - name: a\n    batch: 0\n    colour: red\n",
       "a.yaml:6:13: unknown setting 'colour' for a slice panel (x-a)"},
      {"figure: x\n" + run + "panels:\n  - name: a\n    kind: arm4d\n",
       "a.yaml:5:11: unknown panel kind 'arm4d'; the kinds are slice"},
      {"figure: x\nrun: {scene: nowhere.yaml, batches: 1}\npanels:\n  - name: a\n",
       "a.yaml:2:14: no scene file"},
      {"figure: x\nrun: {scene: " + kScene + "}\npanels:\n  - name: a\n",
       "a.yaml:2:6: missing 'batches' in run"},
      {"figure: x\n" + run + "panels:\n  - name: a\n    dims: [0, 0]\n",
       "a.yaml:5:11: dims: the two axes must differ"},
      {"figure: x\n" + run + "panels:\n  - name: a\n    caption: \"{colour}\"\n",
       "a.yaml:5:14: the caption's {colour} is not something this panel knows"},
      {"figure: x\n" + run + "panels:\n  - name: a\n    batch: 1\n    step: 2\n",
       "a.yaml:6:11: step needs a query"},
      {"figure: x\n" + run + "panels:\n  - name: \"b\"\n    for_each: {batch: [1, 2]}\n",
       "needs {batch} in its name"},
      {"figure: x\n" + run + "panels:\n  - name: a\n    query: 0\n    steps: [0, 1]\n",
       "a.yaml:6:12: steps chooses the panels of a row; add row: true"},
      {"figure: x\n" + run + "panels:\n  - name: a\n    query: 0\n    row: true\n    step: 1\n",
       "a.yaml:7:11: a row draws several steps; choose them with steps: [...], not step"},
  };
  for (const Case& c : cases) {
    const std::string file = recipe("a.yaml", c.text);
    const auto r = gallery();
    EXPECT_EQ(r.exit_code, 2) << c.text << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.text << r.output;
    EXPECT_FALSE(fs::exists(dir_ + "/out/index.html"));
  }
}

// Issue 12, finding 8: two galleries into one --out raced (one read the other's half-written
// trace); the second is now refused while the first holds the folder.
TEST_F(GalleryCli, ASecondGalleryIntoTheSameFolderIsRefused) {
  recipe("a.yaml", withScene(kTwoRecipes[0]));
  fs::create_directories(dir_ + "/out");
  {
    const FolderLock first(dir_ + "/out", "fdit gallery");
    const auto r = gallery();
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("fdit: error: another fdit gallery is already writing into " + dir_ +
                            "/out (process " + std::to_string(::getpid()) +
                            "); wait for it to end, or give another folder"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir_ + "/out/index.html"));
  }
  const auto r = gallery();  // the lock ends with its holder
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// Issue 12, part 5: a child that crashes is reported with its signal, not as a bare failure.
TEST_F(GalleryCli, ACrashedRunIsReportedWithItsSignal) {
  recipe("a.yaml", withScene(kTwoRecipes[0]));
  const std::string crasher = dir_ + "/crasher.sh";
  std::ofstream(crasher) << "#!/bin/sh\nkill -SEGV $$\n";
  fs::permissions(crasher, fs::perms::owner_all);
  viz::gallery::GalleryOptions o;
  o.recipes = dir_ + "/recipes";
  o.out = dir_ + "/out";
  o.executable = o.plan_executable = crasher;
  std::ostringstream progress;
  const auto report = viz::gallery::runGallery(o, progress);
  EXPECT_GT(report.failed, 0u);
  EXPECT_NE(progress.str().find(": FAILED: killed by SIGSEGV: no output; see "), std::string::npos)
      << progress.str();
}

TEST(ShippedGallery, EveryRecipeLoads) {
  const auto recipes = viz::gallery::loadRecipes("gallery");
  std::vector<std::string> figures;
  for (const auto& r : recipes.recipes) figures.push_back(r.figure);
  for (const char* f : {"fig2", "fig3", "fig5", "strip-dw", "strip-rr", "r8"}) {
    EXPECT_NE(std::find(figures.begin(), figures.end(), f), figures.end()) << f;
  }
}

// The recipe pins a query of a reproducible run; if the planner changes, the query may no
// longer tell the story, and this says so (search again with gallery/tools/search_fig3.py).
TEST(ShippedGallery, Fig3sQueryFallsFromAboutHalfNegativeToBelowPhiMax) {
  const std::string out = viz::test::outputPath("fig3");
  const auto r = runCommand(fditCommand("gallery gallery --only fig3 --out " + out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const std::string panel : {"a", "b", "c", "row"}) {
    EXPECT_TRUE(fs::is_regular_file(out + "/fig3-" + panel + ".png")) << panel;
    EXPECT_TRUE(fs::is_regular_file(out + "/fig3-" + panel + ".svg")) << panel;
  }
  const auto recipes = viz::gallery::loadRecipes("gallery", {"fig3"});
  ASSERT_EQ(recipes.runs.size(), 1u);
  trace::IndexedTrace t(viz::gallery::runFiles(recipes.runs[0], out + "/traces").trace);
  const trace::QueryEvent q = t.readQuery(65);
  ASSERT_EQ(q.steps.size(), 3u);
  EXPECT_GE(q.steps[0].phi, 0.3);
  EXPECT_LT(q.steps[1].phi, q.steps[0].phi);
  EXPECT_LT(q.steps[2].phi, 0.1);
}

}  // namespace
}  // namespace fdit
