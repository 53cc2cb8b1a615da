#include "fdit/robot/robot_checker.h"

#include <stdexcept>

namespace fdit::robot {

RobotChecker::RobotChecker(std::shared_ptr<const RobotTask> task, std::vector<double> lower,
                           std::vector<double> upper)
    : task_(std::move(task)),
      lower_(std::move(lower)),
      upper_(std::move(upper)),
      collision_(*task_) {
  if (lower_.size() != task_->model.dof() || upper_.size() != lower_.size()) {
    throw std::invalid_argument("RobotChecker: bounds do not match the robot's joints");
  }
}

bool RobotChecker::withinBounds(const double* q) const {
  for (std::size_t a = 0; a < lower_.size(); ++a) {
    if (!(q[a] >= lower_[a] && q[a] <= upper_[a])) return false;
  }
  return true;
}

bool RobotChecker::isValid(const double* q) const {
  if (!withinBounds(q)) return false;
  forwardKinematics(task_->model, q, poses_);
  return !collision_.inCollision(poses_);
}

LinkPoses RobotChecker::linkPoses(const double* q) const {
  return forwardKinematics(task_->model, q);
}

std::vector<Contact> RobotChecker::contacts(const double* q) const {
  return collision_.contacts(linkPoses(q));
}

double RobotChecker::distance(const double* q, BodyId a, BodyId b) const {
  return collision_.distance(linkPoses(q), a, b);
}

std::string describeContacts(const validity::StateChecker& states, const double* q) {
  const auto* checker = dynamic_cast<const RobotChecker*>(&states);
  if (!checker) return "";
  const auto contacts = checker->contacts(q);
  if (contacts.empty()) return "";
  std::string s = " (";
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    s += (i ? ", " : "") + bodyName(checker->task(), contacts[i].a) + " touches " +
         bodyName(checker->task(), contacts[i].b);
  }
  return s + ")";
}

}  // namespace fdit::robot
