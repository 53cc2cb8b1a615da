// The planner's parameters, declared from one table: every value reads back as written, and
// refusals name the parameter.
#include <gtest/gtest.h>

#include <map>

#include "fdit/planners/parameter_table.h"

namespace fdit::planners {
namespace {

struct Settings {
  CoreParams core;
  NeighbourParams neighbours;
  Variant variant = Variant::kPaper;
  std::vector<ParameterRow> rows = parameterTable(core, neighbours, variant);

  const ParameterRow& row(const std::string& name) const {
    for (const auto& r : rows) {
      if (r.name == name) return r;
    }
    throw std::out_of_range(name);
  }
};

TEST(ParameterTable, EveryValueReadsBackAsItIsWritten) {
  Settings s;
  for (const ParameterRow& r : s.rows) {
    const std::string text = r.get();
    r.set(text);
    EXPECT_EQ(r.get(), text) << r.name;
    EXPECT_FALSE(r.allowed.empty()) << r.name;
  }
}

TEST(ParameterTable, DefaultsAreThePapersSettingsInTheirUsualWords) {
  Settings s;
  std::map<std::string, std::string> expected{{"samples_per_batch", "200"},
                                              {"rewire_factor", "1.001"},
                                              {"use_k_nearest", "1"},
                                              {"suboptimality_factor", "inf"},
                                              {"nn_index", "auto"},
                                              {"ellipse", "axis"},
                                              {"stretch", "along"},
                                              {"v_min", "0.1"},
                                              {"phi_max", "0.1"},
                                              {"max_steps", "8"},
                                              {"keep", "last"},
                                              {"falloff", "-1"},
                                              {"variant", "paper"},
                                              {"neighbours", "knn"},
                                              {"k_constant", "paper"},
                                              {"k_includes_self", "0"},
                                              {"elliptical_k", "rule"},
                                              {"neighbour_cache", "per_search"},
                                              {"charge_count", "k_total"},
                                              {"charge_pool", "graph"},
                                              {"normalise", "off"},
                                              {"metric", "euclidean"},
                                              {"reverse_when_forward_empty", "1"}};
  for (const auto& [name, text] : expected) EXPECT_EQ(s.row(name).get(), text) << name;
}

TEST(ParameterTable, TypedValuesFollowTheText) {
  Settings s;
  s.row("ellipse").set("oriented");
  s.row("stop_rule").set("rise");
  s.row("nn_index").set("gnat");
  s.row("neighbours").set("elliptical");
  s.row("max_steps").set("100");
  EXPECT_EQ(s.neighbours.ellipse, EllipseModel::kOriented);
  EXPECT_EQ(s.neighbours.stop_rule, StopRule::kRise);
  EXPECT_EQ(s.core.nn_index, nn::Structure::kGnat);
  EXPECT_TRUE(s.neighbours.elliptical);
  EXPECT_EQ(s.neighbours.max_steps, 100u);
  EXPECT_THROW(s.row("max_steps").set("101"), std::invalid_argument);
  EXPECT_EQ(s.neighbours.max_steps, 100u);  // a refused value changes nothing
}

// Every row the authors' code decides, in its words (docs/design.md, "Point by point").
const std::map<std::string, std::string> kReference{{"use_k_nearest", "0"},
                                                    {"k_constant", "ompl"},
                                                    {"k_includes_self", "1"},
                                                    {"elliptical_k", "always"},
                                                    {"reverse_when_forward_empty", "0"},
                                                    {"reverse_elliptical", "0"},
                                                    {"neighbour_cache", "shared"},
                                                    {"invalid_charges", "1"},
                                                    {"charge_pool", "all_drawn"},
                                                    {"charge_count", "k_valid"},
                                                    {"phi_definition", "ratio"},
                                                    {"phi_max", "0"},
                                                    {"stop_rule", "authors"},
                                                    {"max_steps", "3"},
                                                    {"keep", "last"},
                                                    {"force", "1"},
                                                    {"metric", "planar_arm"},
                                                    {"falloff", "1"},
                                                    {"goal_pull", "1"},
                                                    {"normalise", "before_pull"},
                                                    {"ellipse", "arm"},
                                                    {"stretch", "along"},
                                                    {"widen_final_query", "1"},
                                                    {"neighbour_set", "charges"}};

TEST(ParameterTable, TheVariantSetsTheAuthorsSwitchesAndBack) {
  Settings s;
  std::map<std::string, std::string> paper;
  for (const auto& [name, text] : kReference) paper[name] = s.row(name).get();
  // Set away from both first: `paper` must set every row back, not only the ones that differ.
  s.row("max_steps").set("5");
  s.row("ellipse").set("oriented");
  s.row("variant").set("reference");
  EXPECT_EQ(s.variant, Variant::kReference);
  for (const auto& [name, text] : kReference) EXPECT_EQ(s.row(name).get(), text) << name;
  EXPECT_EQ(s.row("neighbours").get(), "knn");  // the planner's identity is left alone
  EXPECT_EQ(s.row("samples_per_batch").get(), "200");
  s.row("variant").set("paper");
  for (const auto& [name, text] : paper) EXPECT_EQ(s.row(name).get(), text) << name;
  EXPECT_EQ(s.row("max_steps").get(), "8");
}

// Rows are applied in order: one set after `variant` wins, one set before it is overwritten.
TEST(ParameterTable, ARowSetAfterTheVariantWins) {
  Settings s;
  s.row("use_k_nearest").set("1");
  s.row("variant").set("reference");
  EXPECT_FALSE(s.core.use_k_nearest);
  s.row("use_k_nearest").set("1");
  EXPECT_TRUE(s.core.use_k_nearest);
  EXPECT_EQ(s.row("variant").get(), "reference");
}

// normalise was a flag: 0 and 1 still read (as off and after_pull) and are written as words.
TEST(ParameterTable, NormaliseReadsTheOldFlagValues) {
  Settings s;
  EXPECT_EQ(s.row("normalise").get(), "off");
  s.row("normalise").set("1");
  EXPECT_EQ(s.neighbours.normalise, Normalise::kAfterPull);
  EXPECT_EQ(s.row("normalise").get(), "after_pull");
  s.row("normalise").set("0");
  EXPECT_EQ(s.neighbours.normalise, Normalise::kOff);
  EXPECT_EQ(s.row("normalise").allowed, "off,after_pull,before_pull");
  try {
    s.row("normalise").set("2");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "normalise: expected one of off, after_pull, before_pull, got '2'");
  }
}

TEST(ParameterTable, RefusalsNameTheParameterTheTextAndTheRange) {
  Settings s;
  try {
    s.row("v_min").set("1.5");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "v_min: expected a number in (0, 1], got '1.5'");
  }
}

}  // namespace
}  // namespace fdit::planners
