// The expanded scene a trace embeds: its bytes are the trace's, so the hand-written obstacles
// must be the emitter's to the byte.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

#include "fdit/robot/robot_checker.h"
#include "fdit/scene/robot_section.h"
#include "fdit/scene/scene_file.h"
#include "fdit/scene/scene_yaml_parts.h"

namespace fdit {
namespace {

// The scene as one emitter writes it, every key in one map: what sceneToYaml wrote before its
// parts were emitted one by one and its obstacles written by hand.
std::string oneEmitterYaml(const scene::Scene& s) {
  return scene::emittedMap([&](YAML::Emitter& out) {
           scene::writeSceneHead(out, s);
           if (!s.obstacles.empty()) scene::writeObstaclesEntry(out, s.obstacles);
           if (s.robot) scene::writeRobotSection(out, *s.robot);
         }) +
         "\n";
}

TEST(SceneYaml, EveryShippedSceneIsWhatOneEmitterWrites) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(FDIT_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    const scene::Scene s = scene::loadSceneFile(entry.path().string(), {});
    EXPECT_EQ(scene::sceneToYaml(s), oneEmitterYaml(s)) << entry.path();
    ++scenes;
  }
  EXPECT_GE(scenes, 10);
}

// Doubles of every kind a box can have: random bit patterns, subnormals, signed zeros, whole
// numbers, the extremes.
double anyFiniteDouble(std::mt19937_64& rng) {
  switch (rng() % 6) {
    case 0: {
      double x;
      do {
        const std::uint64_t bits = rng();
        std::memcpy(&x, &bits, sizeof x);
      } while (!std::isfinite(x));
      return x;
    }
    case 1:
      return std::uniform_real_distribution<double>(-1, 1)(rng);
    case 2:
      return static_cast<double>(static_cast<std::int64_t>(rng() % 2001) - 1000);
    case 3:
      return std::ldexp(static_cast<double>(rng() % 1000), -1074);  // subnormal
    case 4:
      return rng() % 2 ? -0.0 : 0.0;
    default:
      return rng() % 2 ? std::numeric_limits<double>::max() : -std::numeric_limits<double>::min();
  }
}

TEST(SceneYaml, HandWrittenObstaclesAreTheEmittersForAnyDoubles) {
  std::mt19937_64 rng(7);
  for (int round = 0; round < 200; ++round) {
    std::vector<validity::Box> boxes(1 + rng() % 5);
    const std::size_t n = 1 + rng() % 16;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      boxes[i].label = "rectangle " + std::to_string(i + 1);
      for (std::size_t a = 0; a < n; ++a) {
        boxes[i].lower.push_back(anyFiniteDouble(rng));
        boxes[i].upper.push_back(anyFiniteDouble(rng));
      }
    }
    std::string text;
    ASSERT_TRUE(scene::appendPlainObstaclesYaml(boxes, text));
    ASSERT_EQ(text, scene::emittedObstaclesYaml(boxes)) << "round " << round;
  }
}

// The browser build writes the doubles with printf's %.17g (its C++ library has no
// floating-point to_chars): the same text.
TEST(SceneYaml, PrintfsSeventeenDigitsAreToCharsOnes) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 20000; ++i) {
    const double x = anyFiniteDouble(rng);
    char a[32], b[32];
    const auto r = std::to_chars(a, a + sizeof a, x, std::chars_format::general, 17);
    const int n = std::snprintf(b, sizeof b, "%.17g", x);
    ASSERT_EQ(std::string(a, r.ptr), std::string(b, static_cast<std::size_t>(n))) << x;
  }
}

TEST(SceneYaml, LabelsTheEmitterMightQuoteGoItsWay) {
  const std::vector<double> unit{0.0, 1.0};
  for (const char* label : {"wall 1 piece 2", "lower wall", "box_3", "a-b.c", "R2"}) {
    std::string text;
    const std::vector<validity::Box> boxes{{unit, unit, label}};
    ASSERT_TRUE(scene::appendPlainObstaclesYaml(boxes, text)) << label;
    EXPECT_EQ(text, scene::emittedObstaclesYaml(boxes)) << label;
  }
  for (const char* label : {"", "yes", "Null", "a: b", "#x", " lead", "trail ", "two  spaces",
                            "1st", "caf\xc3\xa9", "x\"y", "[a]", "a,b", "{a}", "a\tb"}) {
    std::string text = "kept";
    const std::vector<validity::Box> boxes{{unit, unit, label}};
    EXPECT_FALSE(scene::appendPlainObstaclesYaml(boxes, text)) << label;
    EXPECT_EQ(text, "kept") << label;
  }
  std::string text = "kept";
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(scene::appendPlainObstaclesYaml({{{0.0, inf}, {1.0, inf}, "box"}}, text));
  EXPECT_EQ(text, "kept");
}

TEST(SceneYaml, AQuotedLabelStillReadsBack) {
  scene::Scene s = scene::loadSceneFile(FDIT_SOURCE_DIR "/scenes/rr-r4.yaml", {});
  ASSERT_FALSE(s.obstacles.empty());
  s.obstacles[0].label = "box: \"first\"";
  const std::string text = scene::sceneToYaml(s);
  EXPECT_EQ(text, oneEmitterYaml(s));
  const scene::Scene back = scene::loadSceneText(text, "expanded.yaml");
  EXPECT_EQ(back.obstacles[0].label, s.obstacles[0].label);
}

}  // namespace
}  // namespace fdit
