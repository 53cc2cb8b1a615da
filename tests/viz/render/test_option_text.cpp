// The figure options as text: what `fdit render` and the recipes read, and what the gallery
// writes back into the commands it prints.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "fdit/viz/render/option_text.h"
#include "fdit/viz/render/render_request.h"

namespace fdit::viz {
namespace {

TEST(OptionText, SignedLayersChangeTheDefaultsAndPlainOnesAreExact) {
  const Layers off = parseLayers("-tree,-path,+measures");
  EXPECT_FALSE(off.tree);
  EXPECT_FALSE(off.path);
  EXPECT_TRUE(off.measures);
  EXPECT_TRUE(off.obstacles);
  const Layers only = parseLayers("obstacles, start_goal");
  EXPECT_TRUE(only.obstacles);
  EXPECT_TRUE(only.start_goal);
  EXPECT_FALSE(only.valid_samples);
  EXPECT_FALSE(only.axes);
  EXPECT_FALSE(only.measures);
}

TEST(OptionText, FormattedLayersReadBackToTheSameLayers) {
  EXPECT_EQ(formatLayers(Layers{}), "");
  EXPECT_EQ(formatLayers(parseLayers("-path,+measures,-tree")), "-tree,-path,+measures");
  for (const char* text : {"-tree,-path,+measures", "obstacles,start_goal", "-legend"}) {
    const Layers layers = parseLayers(text);
    const Layers again = parseLayers(formatLayers(layers));
    EXPECT_EQ(again.tree, layers.tree) << text;
    EXPECT_EQ(again.valid_samples, layers.valid_samples) << text;
    EXPECT_EQ(again.legend, layers.legend) << text;
    EXPECT_EQ(again.measures, layers.measures) << text;
    EXPECT_EQ(formatLayers(again), formatLayers(layers)) << text;
  }
}

TEST(OptionText, MistakesSayWhatWasExpected) {
  auto message = [](auto parse, const std::string& text) {
    try {
      parse(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message([](const std::string& t) { return parseLayers(t); }, "-tree,path")
                .find("mix the two forms"),
            std::string::npos);
  EXPECT_NE(message([](const std::string& t) { return parseLayers(t); }, "-trees")
                .find("unknown layer 'trees'"),
            std::string::npos);
  EXPECT_NE(message(parseAxes, "1,1").find("must differ"), std::string::npos);
  EXPECT_NE(message(parseAxes, "0,x").find("axis index"), std::string::npos);
  EXPECT_NE(message(parseAxes, "0,1,2").find("two axis indices"), std::string::npos);
  EXPECT_NE(message(parsePageSize, "1200").find("WIDTHxHEIGHT"), std::string::npos);
  EXPECT_NE(message(parsePageSize, "10x10").find("50 to 20000"), std::string::npos);
  EXPECT_NE(message(parseWindow, "0,0,1").find("x0,y0,x1,y1"), std::string::npos);
  EXPECT_NE(message(parseWindow, "0.5,0,0.2,1").find("x0 < x1"), std::string::npos);
  EXPECT_NE(message(parseZoom, "all").find("bounds, query or steps"), std::string::npos);
}

TEST(OptionText, NumbersAreWrittenToReadBackExactly) {
  for (double v : {0.1, 1.0 / 3, 1e-9, 12345.678, -0.5}) {
    EXPECT_EQ(parseNumbers(formatNumber(v)).at(0), v);
  }
  EXPECT_EQ(formatNumbers({0.25, -1, 3}), "0.25,-1,3");
}

TEST(RenderArguments, NameEveryChangedOptionOnceAndJoinDashValues) {
  RenderRequest r;
  r.trace = "run.fdtrace";
  r.out = "out/q.png";
  r.moment = Moment::Kind::kQuery;
  r.query = 12;
  r.step = 2;
  r.figure.axes = std::make_pair(std::size_t{0}, std::size_t{3});
  r.figure.zoom = Zoom::kSteps;
  r.figure.layers.tree = false;
  r.figure.page = {800, 600};
  r.figure.through = std::vector<double>{-0.5, 0.5, 0.5, 0.5};
  const std::vector<std::string> expected = {"run.fdtrace",
                                             "--query",
                                             "12",
                                             "--step",
                                             "2",
                                             "--dims",
                                             "0,3",
                                             "--through=-0.5,0.5,0.5,0.5",
                                             "--zoom",
                                             "steps",
                                             "--layers=-tree",
                                             "--size",
                                             "800x600",
                                             "--out",
                                             "out/q.png"};
  EXPECT_EQ(renderArguments(r), expected);

  RenderRequest batch;
  batch.trace = "t.jsonl";
  batch.out = "b.svg";
  batch.moment = Moment::Kind::kBatch;
  batch.batch = 3;
  EXPECT_EQ(renderArguments(batch),
            (std::vector<std::string>{"t.jsonl", "--batch", "3", "--out", "b.svg"}));
}

TEST(RenderArguments, WriteTheSizeInWholePixels) {
  RenderRequest r;
  r.trace = "t.jsonl";
  r.out = "f.png";
  r.figure.page = {921.5999999999999, 682};
  const std::vector<std::string> words = renderArguments(r);
  const auto size = std::find(words.begin(), words.end(), "--size");
  ASSERT_NE(size, words.end());
  ASSERT_NE(size + 1, words.end());
  EXPECT_EQ(*(size + 1), "922x682");
}

TEST(RenderArguments, StepFilesAreNumbered) {
  EXPECT_EQ(stepFileName("out/q.png", 2), "out/q-step2.png");
  EXPECT_EQ(stepFileName("q.svg", 0), "q-step0.svg");
}

}  // namespace
}  // namespace fdit::viz
