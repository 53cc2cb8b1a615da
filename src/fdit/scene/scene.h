#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "fdit/validity/box.h"

namespace fdit::robot {
struct RobotTask;
}  // namespace fdit::robot

namespace fdit::scene {

// How straight motions are validated. Box worlds default to exact segment tests, so paths are
// collision-free everywhere; `discrete` tests states `resolution` apart, as OMPL and PDT do, and
// is what robot scenes use.
enum class MotionCheck {
  kExact,
  kDiscrete
};  // a robot scene's model and world (robot/robot_task.h)

// A planning problem: a box-bounded R^n, obstacles, start and goal. Generators in a scene file
// are already expanded here, so a Scene is self-contained (and is what a trace embeds).
struct Scene {
  std::string name;
  std::string description;
  std::string source_path;  // the file it was loaded from; empty when built in code
  std::string source_hash;  // contentHash() of that file's bytes
  // Every file the scene was read from: the scene file, a URDF it names. Commands refuse to
  // write an output over any of them.
  std::vector<std::string> files;

  std::size_t dimension = 0;
  std::vector<double> lower;  // bounds, one per axis
  std::vector<double> upper;
  std::vector<double> start;
  std::vector<double> goal;
  double goal_tolerance = 0.001;  // a state within this Euclidean distance of `goal` reaches it
  double resolution = 0.001;      // discrete motion checks test states this far apart; also
                                  // the unit of EIT*'s effort heuristic (states per edge)
  MotionCheck motion_check = MotionCheck::kExact;
  double time_limit = 1.0;  // default planning time in seconds (`fdit plan --time` overrides)

  std::vector<validity::Box> obstacles;
  int instance = 0;        // the generator instance in use; 0 when the scene has none
  int instance_count = 0;  // instances the scene offers (`--instance 1..instance_count`)

  // Set for robot scenes: then the state space is the robot's joint space and `obstacles` is
  // unused (the world lives in the task).
  std::shared_ptr<const robot::RobotTask> robot;
};

}  // namespace fdit::scene
