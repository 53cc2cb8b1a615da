#pragma once

#include <memory>

namespace ompl::base {
class Planner;
class SpaceInformation;
}  // namespace ompl::base

namespace fdit::planners {

// OMPL 1.5.2's own planners, configured as the paper ran them.
std::shared_ptr<ompl::base::Planner> makeRrtConnect(
    const std::shared_ptr<ompl::base::SpaceInformation>& si);
std::shared_ptr<ompl::base::Planner> makeInformedRrtStar(
    const std::shared_ptr<ompl::base::SpaceInformation>& si);
std::shared_ptr<ompl::base::Planner> makeBitStar(
    const std::shared_ptr<ompl::base::SpaceInformation>& si);
std::shared_ptr<ompl::base::Planner> makeAbitStar(
    const std::shared_ptr<ompl::base::SpaceInformation>& si);
#ifdef FDIT_HAVE_OMPL_EIT
// OMPL's own EIT* (OMPL >= 1.7), for comparison with this project's core in one build.
std::shared_ptr<ompl::base::Planner> makeOmplEitStar(
    const std::shared_ptr<ompl::base::SpaceInformation>& si);
#endif
std::shared_ptr<ompl::base::Planner> makeAitStar(
    const std::shared_ptr<ompl::base::SpaceInformation>& si);

}  // namespace fdit::planners
