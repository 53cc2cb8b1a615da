#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "fdit/scene/scene.h"
#include "fdit/validity/deadline.h"
#include "fdit/validity/motion_checker.h"
#include "fdit/validity/state_checker.h"

namespace ompl::base {
class SpaceInformation;
class ProblemDefinition;
}  // namespace ompl::base

namespace fdit::run {

// Validity work done through OMPL during one run, counted where OMPL calls our checkers.
struct CheckCounters {
  std::uint64_t state_checks = 0;   // every single-state validity test, inside motions too
  std::uint64_t motion_checks = 0;  // checkMotion calls
};

// A scene set up for OMPL: an R^n space with the scene's bounds, our checkers behind OMPL's
// validity and motion interfaces, start, goal region and the path-length objective.
struct OmplProblem {
  std::shared_ptr<const scene::Scene> scene;
  std::shared_ptr<const validity::StateChecker> checker;
  std::shared_ptr<const validity::MotionChecker> motion;  // refers to *checker
  std::shared_ptr<ompl::base::SpaceInformation> si;
  std::shared_ptr<ompl::base::ProblemDefinition> pdef;
  std::shared_ptr<CheckCounters> counters;
  // When motion checks give up (runPlanner sets it from the time limit): the limit bounds a
  // single check too, whatever the resolution.
  std::shared_ptr<validity::Deadline> deadline;
};

OmplProblem makeOmplProblem(std::shared_ptr<const scene::Scene> scene);

}  // namespace fdit::run
