// Compiled only when CMake finds an OMPL that has EIT* (release 1.7.0 or later).
#include <ompl/geometric/planners/informedtrees/EITstar.h>

#include "fdit/planners/baselines.h"

namespace fdit::planners {

std::shared_ptr<ompl::base::Planner> makeOmplEitStar(const ompl::base::SpaceInformationPtr& si) {
  auto p = std::make_shared<ompl::geometric::EITstar>(si);
  p->setBatchSize(200);
  p->setRadiusFactor(1.001);
  p->setUseKNearest(true);
  p->enablePruning(true);
  p->trackApproximateSolutions(false);
  return p;
}

}  // namespace fdit::planners
