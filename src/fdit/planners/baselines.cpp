#include "fdit/planners/baselines.h"

#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

namespace og = ompl::geometric;

namespace fdit::planners {
namespace {

// The paper's Section VI settings for the batch-sampling planners.
constexpr unsigned kSamplesPerBatch = 200;
constexpr double kRewireFactor = 1.001;

}  // namespace

std::shared_ptr<ompl::base::Planner> makeRrtConnect(const ompl::base::SpaceInformationPtr& si) {
  return std::make_shared<og::RRTConnect>(si);
}

std::shared_ptr<ompl::base::Planner> makeInformedRrtStar(
    const ompl::base::SpaceInformationPtr& si) {
  auto p = std::make_shared<og::InformedRRTstar>(si);
  p->setGoalBias(0.05);
  p->setRewireFactor(kRewireFactor);
  p->setKNearest(true);
  return p;
}

std::shared_ptr<ompl::base::Planner> makeBitStar(const ompl::base::SpaceInformationPtr& si) {
  // Built with k-nearest, BIT* insists on the name "kBITstar" (else it renames itself, warning).
  auto p = std::make_shared<og::BITstar>(si, "kBITstar");
  p->setSamplesPerBatch(kSamplesPerBatch);
  p->setRewireFactor(kRewireFactor);
  p->setUseKNearest(true);
  p->setPruning(true);
  return p;
}

std::shared_ptr<ompl::base::Planner> makeAbitStar(const ompl::base::SpaceInformationPtr& si) {
  // Built with k-nearest, ABIT* insists on the name "kABITstar" (else it renames itself, warning).
  auto p = std::make_shared<og::ABITstar>(si, "kABITstar");
  p->setSamplesPerBatch(kSamplesPerBatch);
  p->setRewireFactor(kRewireFactor);
  p->setUseKNearest(true);
  p->setPruning(true);
  return p;
}

std::shared_ptr<ompl::base::Planner> makeAitStar(const ompl::base::SpaceInformationPtr& si) {
  auto p = std::make_shared<og::AITstar>(si);
  p->setBatchSize(kSamplesPerBatch);
  p->setRewireFactor(kRewireFactor);
  p->setUseKNearest(true);
  p->enablePruning(true);
  p->trackApproximateSolutions(false);
  return p;
}

}  // namespace fdit::planners
