// The planner's parameters, declared from one table: every value reads back as written, and
// refusals name the parameter.
#include <gtest/gtest.h>

#include <map>
#include <regex>

#include "fdit/planners/parameter_table.h"

namespace fdit::planners {
namespace {

// Rows bound to settings of their own.
struct Table : Settings {
  std::vector<ParameterRow> rows = parameterTable(*this);

  const ParameterRow& row(const std::string& name) const {
    for (const auto& r : rows) {
      if (r.name == name) return r;
    }
    throw std::out_of_range(name);
  }
};

TEST(ParameterTable, EveryValueReadsBackAsItIsWritten) {
  Table s;
  for (const ParameterRow& r : s.rows) {
    const std::string text = r.get();
    r.set(text);
    EXPECT_EQ(r.get(), text) << r.name;
    EXPECT_EQ(r.default_text, text) << r.name;
  }
}

// Each row is typed, with a range in OMPL's syntax, a default and one line of description.
TEST(ParameterTable, EveryRowHasATypeAnOmplRangeADefaultAndADescription) {
  Table s;
  const std::regex number("-?[0-9]+(\\.[0-9]*)?|inf");
  for (const ParameterRow& r : s.rows) {
    SCOPED_TRACE(r.name);
    EXPECT_FALSE(r.description.empty());
    EXPECT_EQ(r.description.find('\n'), std::string::npos);
    EXPECT_FALSE(r.accepts.empty());
    EXPECT_FALSE(r.default_text.empty());
    switch (r.type) {
      case ParameterType::kFlag:
        EXPECT_EQ(r.range, "0,1");
        break;
      case ParameterType::kWhole:
      case ParameterType::kReal: {
        // "lo:step:hi", a double's bounds with a point (OMPL deduces the type from it).
        const auto a = r.range.find(':'), b = r.range.rfind(':');
        ASSERT_NE(a, b);
        for (const std::string& part :
             {r.range.substr(0, a), r.range.substr(a + 1, b - a - 1), r.range.substr(b + 1)}) {
          EXPECT_TRUE(std::regex_match(part, number)) << part;
          if (r.type == ParameterType::kReal && part != "inf") {
            EXPECT_NE(part.find('.'), std::string::npos) << part;
          } else if (r.type == ParameterType::kWhole) {
            EXPECT_EQ(part.find('.'), std::string::npos) << part;
          }
        }
        break;
      }
      case ParameterType::kChoice: {
        // Every word of the range is a value the row takes, the default among them.
        std::string words = r.range + ",";
        bool has_default = false;
        for (std::size_t at; (at = words.find(',')) != std::string::npos; words.erase(0, at + 1)) {
          const std::string word = words.substr(0, at);
          if (r.name != "variant") {
            EXPECT_NO_THROW(r.set(word)) << word;
          }
          has_default = has_default || word == r.default_text;
        }
        EXPECT_TRUE(has_default);
        break;
      }
    }
  }
}

TEST(ParameterTable, DefaultsAreThePapersSettingsInTheirUsualWords) {
  Table s;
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
  Table s;
  s.row("ellipse").set("oriented");
  s.row("stop_rule").set("rise");
  s.row("nn_index").set("gnat");
  s.row("neighbours").set("elliptical");
  s.row("max_steps").set("100");
  EXPECT_EQ(s.neighbours.ellipse, EllipseModel::kOriented);
  EXPECT_EQ(s.neighbours.stop_rule, StopRule::kRise);
  EXPECT_EQ(s.core.nn_index, nn::Structure::kGnat);
  EXPECT_EQ(s.neighbours.search, NeighbourSearch::kElliptical);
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
  Table s;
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
  Table s;
  s.row("use_k_nearest").set("1");
  s.row("variant").set("reference");
  EXPECT_FALSE(s.core.use_k_nearest);
  s.row("use_k_nearest").set("1");
  EXPECT_TRUE(s.core.use_k_nearest);
  EXPECT_EQ(s.row("variant").get(), "reference");
}

// normalise was a flag: 0 and 1 still read (as off and after_pull) and are written as words.
TEST(ParameterTable, NormaliseReadsTheOldFlagValues) {
  Table s;
  EXPECT_EQ(s.row("normalise").get(), "off");
  s.row("normalise").set("1");
  EXPECT_EQ(s.neighbours.normalise, force::Normalisation::kAfterPull);
  EXPECT_EQ(s.row("normalise").get(), "after_pull");
  s.row("normalise").set("0");
  EXPECT_EQ(s.neighbours.normalise, force::Normalisation::kOff);
  EXPECT_EQ(s.row("normalise").range, "off,after_pull,before_pull");
  try {
    s.row("normalise").set("2");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "normalise: expected one of off, after_pull, before_pull, got '2'");
  }
}

TEST(ParameterTable, RefusalsNameTheParameterTheTextAndTheRange) {
  Table s;
  try {
    s.row("v_min").set("1.5");
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "v_min: expected a number in (0, 1], got '1.5'");
  }
}

}  // namespace
}  // namespace fdit::planners
