#include <gtest/gtest.h>

#include <fstream>

#include "fdit/common/input_error.h"
#include "fdit/scene/scene_file.h"
#include "scene_text.h"

namespace fdit {
namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// Loads `text` expecting an InputError; returns it for the caller to inspect.
InputError loadError(const std::string& text) {
  try {
    scene::loadSceneText(text, "bad.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError({}, "");
}

TEST(SceneFile, ParsesAValidScene) {
  const scene::Scene s = scene::loadSceneText(validSceneText(), "tiny.yaml");
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.dimension, 2u);
  EXPECT_EQ(s.lower, (std::vector<double>{0, 0}));
  EXPECT_EQ(s.upper, (std::vector<double>{1, 1}));
  EXPECT_EQ(s.start, (std::vector<double>{0.1, 0.1}));
  EXPECT_EQ(s.goal, (std::vector<double>{0.9, 0.9}));
  EXPECT_DOUBLE_EQ(s.goal_tolerance, 0.01);
  EXPECT_DOUBLE_EQ(s.resolution, 0.01);
  EXPECT_DOUBLE_EQ(s.time_limit, 0.5);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].upper, (std::vector<double>{0.6, 0.7}));
  EXPECT_EQ(s.source_hash.size(), 16u);
}

TEST(SceneFile, SpanBoxesFillTheUnnamedAxes) {
  const scene::Scene s = scene::loadSceneText(
      "dimension: 4\nbounds: [0, 1]\nstart: [0.1, 0.1, 0.1, 0.1]\n"
      "goal: {state: [0.9, 0.9, 0.9, 0.9]}\nobstacles:\n  - span: {1: [0.2, 0.3]}\n",
      "span.yaml");
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].lower, (std::vector<double>{0, 0.2, 0, 0}));
  EXPECT_EQ(s.obstacles[0].upper, (std::vector<double>{1, 0.3, 1, 1}));
}

TEST(SceneFile, ExpandedYamlReadsBackExactly) {
  for (const char* file : {"scenes/rr-r8.yaml", "scenes/dw-r16.yaml", "scenes/corridor-2d.yaml"}) {
    const scene::Scene a = scene::loadSceneFile(std::string(FDIT_SOURCE_DIR) + "/" + file, {});
    const scene::Scene b = scene::loadSceneText(scene::sceneToYaml(a), "expanded.yaml");
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.start, b.start);
    EXPECT_EQ(a.goal, b.goal);
    EXPECT_EQ(a.goal_tolerance, b.goal_tolerance);
    EXPECT_EQ(a.resolution, b.resolution);
    EXPECT_EQ(a.time_limit, b.time_limit);
    ASSERT_EQ(a.obstacles.size(), b.obstacles.size()) << file;
    for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
      EXPECT_EQ(a.obstacles[i].lower, b.obstacles[i].lower);
      EXPECT_EQ(a.obstacles[i].upper, b.obstacles[i].upper);
      EXPECT_EQ(a.obstacles[i].label, b.obstacles[i].label);
    }
  }
}

struct BadCase {
  const char* name;
  std::string text;
  int line;              // expected 1-based line (0: the file as a whole; -1: any line)
  const char* expected;  // a phrase the message must contain
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name;
}

class SceneFileBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(SceneFileBadInput, NamesFileLineAndWhatWasExpected) {
  const BadCase& c = GetParam();
  const InputError e = loadError(c.text);
  EXPECT_EQ(e.where().file, "bad.yaml");
  if (c.line >= 0) {
    EXPECT_EQ(e.where().line, c.line) << e.what();
  } else {
    EXPECT_GT(e.where().line, 0) << e.what();
  }
  EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
}

const std::string kValid = validSceneText();

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneFileBadInput,
    ::testing::Values(
        BadCase{"syntax", replaced(kValid, "bounds: [0, 1]", "bounds: [0, 1"), -1,
                "YAML syntax error"},
        BadCase{"unknown_key", kValid + "colour: red\n", 13, "unknown key 'colour'"},
        BadCase{"missing_dimension", replaced(kValid, "dimension: 2\n", ""), 1,
                "missing 'dimension'"},
        BadCase{"missing_start", replaced(kValid, "start: [0.1, 0.1]\n", ""), 1, "missing 'start'"},
        BadCase{"start_length", replaced(kValid, "start: [0.1, 0.1]", "start: [0.1, 0.1, 0.1]"), 4,
                "list of 2 numbers"},
        BadCase{"goal_length", replaced(kValid, "state: [0.9, 0.9]", "state: [0.9]"), 6,
                "list of 2 numbers"},
        BadCase{"start_out_of_bounds", replaced(kValid, "start: [0.1, 0.1]", "start: [1.5, 0.1]"),
                4, "outside the bounds"},
        BadCase{"start_in_collision", replaced(kValid, "start: [0.1, 0.1]", "start: [0.5, 0.5]"), 4,
                "in collision"},
        BadCase{"goal_in_collision", replaced(kValid, "state: [0.9, 0.9]", "state: [0.5, 0.2]"), 6,
                "in collision"},
        BadCase{"non_numeric", replaced(kValid, "resolution: 0.01", "resolution: fine"), 8,
                "expected a finite number"},
        BadCase{"negative_resolution", replaced(kValid, "resolution: 0.01", "resolution: -1"), 8,
                "positive"},
        BadCase{"negative_width", replaced(kValid, "upper: [0.6, 0.7]", "upper: [0.3, 0.7]"), 11,
                "negative width"},
        BadCase{"empty_bounds", replaced(kValid, "bounds: [0, 1]", "bounds: [1, 0]"), 3,
                "lower must be below upper"},
        BadCase{"unknown_generator", kValid + "generators:\n  - type: mountains\n", 14,
                "unknown generator type"},
        BadCase{"not_a_map", "just text\n", 1, "mapping"}, BadCase{"empty", "", 0, "empty"},
        // Issue 12: values the planners cannot handle, named with the limit and why.
        BadCase{"dimension_above_the_index", replaced(kValid, "dimension: 2", "dimension: 65"), 2,
                "expected a dimension from 1 to 64 (the planners' nearest-neighbour index"},
        BadCase{"duplicate_key", kValid + "resolution: 0.5\n", 13,
                "duplicate key 'resolution' (first at line 8)"},
        BadCase{"duplicate_nested_key",
                replaced(kValid, "  tolerance: 0.01\n", "  tolerance: 0.01\n  tolerance: 0.1\n"), 8,
                "duplicate key 'tolerance' (first at line 7)"},
        BadCase{"resolution_too_fine", replaced(kValid, "resolution: 0.01", "resolution: 1e-9"), 8,
                "would test 1.41e+09 states, above the limit of 1000000"},
        BadCase{"resolution_denormal", replaced(kValid, "resolution: 0.01", "resolution: 1e-300"),
                8, "use a resolution of at least 1.41421e-06"},
        BadCase{"resolution_too_coarse", replaced(kValid, "resolution: 0.01", "resolution: 5"), 8,
                "is not below the bounds' diagonal 1.41421"},
        BadCase{"bounds_too_wide", replaced(kValid, "bounds: [0, 1]", "bounds: [-1e308, 1e308]"), 3,
                "the bounds' volume (the product of the extents) is beyond what a double holds"},
        BadCase{"time_limit_too_long", replaced(kValid, "time_limit: 0.5", "time_limit: 1e300"), 9,
                "at most 1000000 s"},
        // Found by fuzzing (fuzz/fuzz_scene): sides that cover the start in nearly every draw
        // searched for minutes; a count or instances past 2^32 was narrowed without a word.
        BadCase{"rectangles_that_always_cover_the_start",
                "dimension: 2\nbounds: [0, 1]\nstart: [0.5, 0.5]\ngoal: {state: [0.9, 0.9]}\n"
                "generators:\n  - {type: random_rectangles, side: [1.0, 1.0]}\n",
                6, "cover the start or the goal in nearly every draw"},
        BadCase{"rectangles_that_always_close_the_plane",
                kValid + "generators:\n  - {type: random_rectangles, side: [0.6, 0.9]}\n", 14,
                "and boxes this large make more draws slow"},
        BadCase{"rectangle_sides_beyond_the_unit_square",
                kValid + "generators:\n  - {type: random_rectangles, side: [0.1, 2.2]}\n", 14,
                "expected 0 < min side <= max side <= 1"},
        BadCase{"rectangle_count_past_2_to_the_32",
                kValid + "generators:\n  - {type: random_rectangles, count: 4294967301}\n", 14,
                "expected a count from 0 to 10000, the limit of 10000 obstacle boxes"},
        BadCase{"rectangle_instances_past_2_to_the_32",
                kValid + "generators:\n  - {type: random_rectangles, instances: 4294967297}\n", 14,
                "expected 1 to 1000000 instances"},
        BadCase{"rectangle_seed_past_2_to_the_32",
                kValid + "generators:\n  - {type: random_rectangles, seed: 9223372036854775807}\n",
                14, "expected a seed from 0 to 4294967295"},
        BadCase{"long_key_not_echoed", kValid + std::string(500, 'k') + ": 1\n", 13,
                "unknown key 'kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk...'"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(SceneFile, MoreBoxesThanTheLimitAreRefused) {
  std::string text = validSceneText();
  for (int i = 0; i < 10000; ++i) text += "  - {lower: [0.8, 0.8], upper: [0.81, 0.81]}\n";
  const InputError e = loadError(text);
  EXPECT_EQ(e.where().line, 11) << e.what();
  EXPECT_NE(std::string(e.what()).find("the scene lists 10001 obstacles, above the limit of 10000 "
                                       "obstacle boxes in a scene (FDIT_MAX_SCENE_BOXES=<boxes> "
                                       "raises it)"),
            std::string::npos)
      << e.what();
}

TEST(SceneFile, AFileThatIsNoSceneIsNotEchoed) {
  const InputError e = loadError("root:x:0:0:root:/root:/bin/bash\nsecond line of it\n");
  EXPECT_EQ(std::string(e.what()).find("root:x"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("got plain text; is this a scene file?"), std::string::npos);
}

TEST(SceneFile, AFolderOrADeviceIsNamedAsSuch) {
  for (const auto& [path, expected] :
       {std::pair<std::string, std::string>{"/tmp", "cannot read the scene file: it is a folder"},
        {"/dev/zero",
         "cannot read the scene file: it is a character device, not a regular file"}}) {
    try {
      scene::loadSceneFile(path);
      ADD_FAILURE() << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

TEST(SceneFile, UnreadableFileIsAnInputError) {
  try {
    scene::loadSceneFile("/nonexistent/scene.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "/nonexistent/scene.yaml");
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos);
  }
}

TEST(SceneFile, InstanceOutsideTheScenesInstancesIsAnError) {
  const std::string rr = std::string(FDIT_SOURCE_DIR) + "/scenes/rr-r4.yaml";
  EXPECT_THROW(scene::loadSceneFile(rr, {11}), InputError);
  EXPECT_THROW(scene::loadSceneFile(std::string(FDIT_SOURCE_DIR) + "/scenes/dw-r4.yaml", {2}),
               InputError);
  EXPECT_EQ(scene::loadSceneFile(rr, {10}).instance, 10);
  EXPECT_EQ(scene::loadSceneFile(rr).instance, 1);
  EXPECT_EQ(scene::loadSceneFile(rr).instance_count, 10);
}

TEST(SceneFile, EveryShippedSceneLoads) {
  for (const char* f :
       {"corridor-2d", "dw-r2", "dw-r4", "dw-r8", "dw-r16", "rr-r2", "rr-r4", "rr-r8", "rr-r16",
        "narrow-r2", "narrow-r4", "enclosure-r2", "enclosure-r4"}) {
    EXPECT_NO_THROW(scene::loadSceneFile(std::string(FDIT_SOURCE_DIR) + "/scenes/" + f + ".yaml"))
        << f;
  }
}

TEST(SceneFile, ShippedScenesCarryThePapersTimeLimits) {
  auto limit = [](const char* f) {
    return scene::loadSceneFile(std::string(FDIT_SOURCE_DIR) + "/scenes/" + f + ".yaml").time_limit;
  };
  EXPECT_DOUBLE_EQ(limit("dw-r4"), 0.3);
  EXPECT_DOUBLE_EQ(limit("dw-r8"), 0.6);
  EXPECT_DOUBLE_EQ(limit("dw-r16"), 1.0);
  EXPECT_DOUBLE_EQ(limit("rr-r4"), 1.2);
  EXPECT_DOUBLE_EQ(limit("rr-r8"), 3.0);
  EXPECT_DOUBLE_EQ(limit("rr-r16"), 5.0);
}

}  // namespace
}  // namespace fdit
