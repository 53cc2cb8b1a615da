// The planner's parameters as OMPL's ParamSet and C++ callers see them: typed, each with its
// OMPL range, and checked as strictly as `--set` checks them.
#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include "fdit/planners/force_informed_trees.h"

namespace fdit::planners {
namespace {

namespace ob = ompl::base;

std::shared_ptr<ForceInformedTrees> fdit() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0, 1);
  return std::make_shared<ForceInformedTrees>(std::make_shared<ob::SpaceInformation>(space),
                                              NeighbourSearch::kElliptical);
}

TEST(PlannerParameters, TheSearchNamesThePlanner) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  EXPECT_EQ(ForceInformedTrees(si, NeighbourSearch::kElliptical).getName(), "FDITstar");
  EXPECT_EQ(ForceInformedTrees(si, NeighbourSearch::kKnn).getName(), "EITstar");
  EXPECT_EQ(ForceInformedTrees(si, NeighbourSearch::kKnn).settings().neighbours.search,
            NeighbourSearch::kKnn);
}

TEST(PlannerParameters, ParamSetHoldsThemTypedWithOmplRanges) {
  auto planner = fdit();
  ob::ParamSet& params = planner->params();
  EXPECT_NE(dynamic_cast<ob::SpecificParam<double>*>(&params["rewire_factor"]), nullptr);
  EXPECT_NE(dynamic_cast<ob::SpecificParam<bool>*>(&params["use_k_nearest"]), nullptr);
  EXPECT_NE(dynamic_cast<ob::SpecificParam<unsigned int>*>(&params["max_steps"]), nullptr);
  EXPECT_NE(dynamic_cast<ob::SpecificParam<std::string>*>(&params["ellipse"]), nullptr);
  EXPECT_EQ(params["max_steps"].getRangeSuggestion(), "0:1:100");
  EXPECT_EQ(params["ellipse"].getRangeSuggestion(), "axis,oriented,arm");
  EXPECT_EQ(params["rewire_factor"].getValue(), "1.001");

  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // a refusal warns
  EXPECT_TRUE(params.setParam("phi_max", "0.2"));
  EXPECT_EQ(planner->settings().neighbours.phi_max, 0.2);
  // Strict, unlike OMPL's own cast: no "1e2" read as 1, no wrapping, no "nan".
  EXPECT_FALSE(params.setParam("max_steps", "1e2"));
  EXPECT_FALSE(params.setParam("max_steps", "-1"));
  EXPECT_FALSE(params.setParam("v_min", "nan"));
  EXPECT_EQ(planner->settings().neighbours.max_steps, 8u);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

TEST(PlannerParameters, TypedSettingsAreCheckedAgainstTheRows) {
  auto planner = fdit();
  Settings s = planner->settings();
  s.neighbours.ellipse = EllipseModel::kOriented;
  s.core.max_batches = 4;
  planner->setSettings(s);
  EXPECT_EQ(planner->params()["ellipse"].getValue(), "oriented");
  EXPECT_EQ(planner->params()["max_batches"].getValue(), "4");

  Settings bad = planner->settings();
  bad.neighbours.v_min = 0;
  try {
    planner->setSettings(bad);
    FAIL() << "accepted v_min = 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "v_min: expected a number in (0, 1], got '0'");
  }
  bad = planner->settings();
  bad.neighbours.max_steps = 101;
  EXPECT_THROW(planner->setSettings(bad), std::invalid_argument);
  EXPECT_EQ(planner->settings().neighbours.v_min, 0.1);  // a refusal changes nothing
  EXPECT_EQ(planner->settings().neighbours.ellipse, EllipseModel::kOriented);

  // The variant is a preset: setVariant sets its rows on typed settings too.
  Settings ref = planner->settings();
  setVariant(Variant::kReference, ref.core, ref.neighbours);
  planner->setSettings(ref);
  EXPECT_EQ(planner->params()["stop_rule"].getValue(), "authors");
}

}  // namespace
}  // namespace fdit::planners
