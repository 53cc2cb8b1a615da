#include "fdit/run/ompl_problem.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>

#include "fdit/scene/scene_checkers.h"

namespace ob = ompl::base;

namespace fdit::run {
namespace {

const double* values(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values;
}

class ValidityAdapter final : public ob::StateValidityChecker {
 public:
  ValidityAdapter(const ob::SpaceInformationPtr& si,
                  std::shared_ptr<const validity::StateChecker> checker,
                  std::shared_ptr<CheckCounters> counters)
      : ob::StateValidityChecker(si),
        checker_(std::move(checker)),
        counters_(std::move(counters)) {}

  bool isValid(const ob::State* state) const override {
    ++counters_->state_checks;
    return checker_->isValid(values(state));
  }

 private:
  std::shared_ptr<const validity::StateChecker> checker_;
  std::shared_ptr<CheckCounters> counters_;
};

class MotionAdapter final : public ob::MotionValidator {
 public:
  MotionAdapter(const ob::SpaceInformationPtr& si,
                std::shared_ptr<const validity::StateChecker> checker,
                std::shared_ptr<const validity::MotionChecker> motion,
                std::shared_ptr<CheckCounters> counters,
                std::shared_ptr<const validity::Deadline> deadline)
      : ob::MotionValidator(si),
        checker_(std::move(checker)),
        motion_(std::move(motion)),
        counters_(std::move(counters)),
        deadline_(std::move(deadline)) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    ++counters_->motion_checks;
    const bool ok = motion_->isValid(values(s1), values(s2), &counters_->state_checks);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  // Walks from s1 in resolution steps and reports the last valid state and its fraction (OMPL's
  // RRT-family planners use this to extend as far as they can; it is always discrete).
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    ++counters_->motion_checks;
    const std::uint64_t m = motion_->segments(values(s1), values(s2), si_->getStateDimension());
    ob::State* probe = si_->allocState();
    bool ok = true;
    std::uint64_t j = 1;
    for (; j <= m; ++j) {
      si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(j) / m, probe);
      ++counters_->state_checks;
      if (!checker_->isValid(values(probe)) || (j % 256 == 0 && deadline_->passed())) {
        ok = false;  // in collision, or not shown free before the time limit
        break;
      }
    }
    if (!ok) {
      last_valid.second = static_cast<double>(j - 1) / m;
      if (last_valid.first)
        si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
    }
    si_->freeState(probe);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

 private:
  std::shared_ptr<const validity::StateChecker> checker_;
  std::shared_ptr<const validity::MotionChecker> motion_;
  std::shared_ptr<CheckCounters> counters_;
  std::shared_ptr<const validity::Deadline> deadline_;
};

}  // namespace

OmplProblem makeOmplProblem(std::shared_ptr<const scene::Scene> scene) {
  OmplProblem p;
  p.scene = scene;
  p.checker = scene::makeStateChecker(*scene);
  p.deadline = std::make_shared<validity::Deadline>();
  auto motion = scene::makeMotionChecker(*scene, *p.checker);
  motion->watch(p.deadline);
  p.motion = std::move(motion);
  p.counters = std::make_shared<CheckCounters>();
  const std::size_t n = scene->dimension;

  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (std::size_t a = 0; a < n; ++a) {
    bounds.setLow(static_cast<unsigned>(a), scene->lower[a]);
    bounds.setHigh(static_cast<unsigned>(a), scene->upper[a]);
  }
  space->setBounds(bounds);
  // OMPL's own segment counting (used by some planners' sparse checks) matches our resolution.
  space->setLongestValidSegmentFraction(
      std::min(1.0, scene->resolution / space->getMaximumExtent()));

  p.si = std::make_shared<ob::SpaceInformation>(space);
  p.si->setStateValidityChecker(std::make_shared<ValidityAdapter>(p.si, p.checker, p.counters));
  p.si->setMotionValidator(
      std::make_shared<MotionAdapter>(p.si, p.checker, p.motion, p.counters, p.deadline));
  p.si->setup();

  p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
  ob::ScopedState<> start(space), goal(space);
  for (std::size_t a = 0; a < n; ++a) {
    start[static_cast<unsigned>(a)] = scene->start[a];
    goal[static_cast<unsigned>(a)] = scene->goal[a];
  }
  p.pdef->addStartState(start);
  auto goal_region = std::make_shared<ob::GoalState>(p.si);
  goal_region->setState(goal);
  goal_region->setThreshold(scene->goal_tolerance);
  p.pdef->setGoal(goal_region);
  p.pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(p.si));
  return p;
}

}  // namespace fdit::run
