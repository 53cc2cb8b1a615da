#include "fdit/robot/robot_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "fdit/common/input_error.h"
#include "fdit/robot/urdf_joint_tree.h"

namespace fdit::robot {
namespace {

// urdfdom reports its errors through console_bridge instead of returning them; this collects
// them while one parse runs so they can go into the InputError.
class ErrorCollector final : public console_bridge::OutputHandler {
 public:
  ErrorCollector() { console_bridge::useOutputHandler(this); }
  ~ErrorCollector() override { console_bridge::restorePreviousOutputHandler(); }
  ErrorCollector(const ErrorCollector&) = delete;
  ErrorCollector& operator=(const ErrorCollector&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      text_ += (text_.empty() ? "" : "; ") + text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// Lengths and positions a robot may have, in metres (and joint limits, in metres or radians):
// beyond them the collision library's arithmetic loses its precision, and no robot is that
// large. Shapes of one robot: every state check tests pairs of them.
constexpr double kMaxExtent = 1e4;
constexpr std::size_t kMaxShapes = 1000;

bool finiteWithin(double v, double bound) {
  return std::isfinite(v) && std::abs(v) <= bound;
}

bool finitePose(const urdf::Pose& p) {
  const auto& t = p.position;
  const auto& r = p.rotation;
  return finiteWithin(t.x, kMaxExtent) && finiteWithin(t.y, kMaxExtent) &&
         finiteWithin(t.z, kMaxExtent) && std::isfinite(r.x) && std::isfinite(r.y) &&
         std::isfinite(r.z) && std::isfinite(r.w);
}

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

class ModelBuilder {
 public:
  explicit ModelBuilder(std::string label) : label_(std::move(label)) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError({label_, 0, 0}, message);
  }

  Primitive primitive(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin,
                      const std::string& where) {
    if (!g) fail(where + " has no geometry");
    if (!finitePose(origin)) {
      fail(where + " has an origin that is not finite numbers within " +
           std::to_string(static_cast<int>(kMaxExtent)) + " m");
    }
    if (++shapes_ > kMaxShapes) {
      fail("the robot has more than " + std::to_string(kMaxShapes) +
           " collision and visual shapes; every state check tests pairs of them");
    }
    Primitive p;
    p.origin = toIsometry(origin);
    switch (g->type) {
      case urdf::Geometry::BOX: {
        const auto& d = static_cast<const urdf::Box&>(*g).dim;
        p.kind = Primitive::Kind::kBox;
        p.size = Eigen::Vector3d(d.x, d.y, d.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*g);
        p.kind = Primitive::Kind::kCylinder;
        p.size = Eigen::Vector3d(c.radius, c.radius, c.length);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const double r = static_cast<const urdf::Sphere&>(*g).radius;
        p.kind = Primitive::Kind::kSphere;
        p.size = Eigen::Vector3d(r, r, r);
        break;
      }
      default:
        fail(where + " is a mesh; only box, cylinder and sphere primitives are supported");
    }
    for (int i = 0; i < 3; ++i) {
      if (!(p.size[i] > 0 && p.size[i] <= kMaxExtent)) {
        fail(where + " has a size that is not a positive number up to " +
             std::to_string(static_cast<int>(kMaxExtent)) + " m");
      }
    }
    return p;
  }

  void addLink(const urdf::Link& l, int parent_joint) {
    Link link;
    link.name = l.name;
    link.parent_joint = parent_joint;
    for (std::size_t i = 0; i < l.collision_array.size(); ++i) {
      const auto& c = *l.collision_array[i];
      link.collision.push_back(
          primitive(c.geometry, c.origin,
                    "collision " + std::to_string(i + 1) + " of link '" + l.name + "'"));
    }
    for (std::size_t i = 0; i < l.visual_array.size(); ++i) {
      const auto& v = *l.visual_array[i];
      VisualPrimitive vp;
      vp.shape = primitive(v.geometry, v.origin,
                           "visual " + std::to_string(i + 1) + " of link '" + l.name + "'");
      if (v.material) {
        const auto& c = v.material->color;
        vp.rgba = {c.r, c.g, c.b, c.a};
      }
      link.visual.push_back(vp);
    }
    model_links_.push_back(std::move(link));
  }

  Joint joint(const urdf::Joint& j, int parent, int child) const {
    Joint out;
    out.name = j.name;
    out.parent = parent;
    out.child = child;
    if (!finitePose(j.parent_to_joint_origin_transform)) {
      fail("joint '" + j.name + "' has an origin that is not finite numbers within " +
           std::to_string(static_cast<int>(kMaxExtent)) + " m");
    }
    out.origin = toIsometry(j.parent_to_joint_origin_transform);
    if (j.mimic)
      fail("joint '" + j.name + "' mimics another joint; mimic joints are not supported");
    switch (j.type) {
      case urdf::Joint::FIXED:
        out.type = Joint::Type::kFixed;
        return out;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        out.type = Joint::Type::kRevolute;
        break;
      case urdf::Joint::PRISMATIC:
        out.type = Joint::Type::kPrismatic;
        break;
      default:
        fail("joint '" + j.name +
             "' is floating, planar or of unknown type; expected fixed, revolute, continuous or "
             "prismatic");
    }
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (!axis.allFinite()) fail("joint '" + j.name + "' has an axis that is not finite numbers");
    if (!(axis.norm() > 1e-9)) fail("joint '" + j.name + "' has a zero axis");
    out.axis = axis.normalized();
    if (j.type == urdf::Joint::CONTINUOUS) {
      // No limits: the scene must bound it (RobotTask checks).
      out.lower = -std::numeric_limits<double>::infinity();
      out.upper = std::numeric_limits<double>::infinity();
    } else {
      if (!j.limits) fail("joint '" + j.name + "' has no <limit>");
      out.lower = j.limits->lower;
      out.upper = j.limits->upper;
      if (!finiteWithin(out.lower, kMaxExtent) || !finiteWithin(out.upper, kMaxExtent)) {
        fail("joint '" + j.name + "' has limits that are not finite numbers within " +
             std::to_string(static_cast<int>(kMaxExtent)));
      }
      if (!(out.lower < out.upper)) {
        fail("joint '" + j.name + "' has limits [" + std::to_string(out.lower) + ", " +
             std::to_string(out.upper) + "]; expected lower < upper");
      }
    }
    return out;
  }

  // Depth first from the root; siblings in joint-name order so the numbering is stable.
  void walk(const urdf::Link& l, int parent_joint) {
    // jointTreeProblem refused loops and links with two parents; this keeps the walk finite
    // whatever urdfdom made of a file.
    if (!walked_.insert(l.name).second) {
      fail("link '" + l.name + "' is the child of more than one joint");
    }
    const int index = static_cast<int>(model_links_.size());
    addLink(l, parent_joint);
    std::vector<urdf::JointSharedPtr> children = l.child_joints;
    std::sort(children.begin(), children.end(),
              [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& j : children) {
      auto child = model_->getLink(j->child_link_name);
      if (!child) fail("joint '" + j->name + "' names an unknown child link");
      Joint out = joint(*j, index, static_cast<int>(model_links_.size()));
      if (out.type != Joint::Type::kFixed) {
        out.variable = static_cast<int>(variables_.size());
        variables_.push_back(static_cast<int>(joints_.size()));
      }
      joints_.push_back(out);
      walk(*child, static_cast<int>(joints_.size()) - 1);
    }
  }

  void build(const std::string& text) {
    if (const auto problem = jointTreeProblem(text)) fail(*problem);
    ErrorCollector errors;
    try {
      model_ = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      fail(std::string("cannot read the URDF: ") + e.what());
    }
    // urdfdom drops an element it cannot read (a box of size "nan nan nan", an origin of
    // "1e999") with an error on the console and returns the rest: any error refuses the file,
    // or a body would silently go missing.
    if (!model_ || !errors.text().empty()) {
      fail("cannot read the URDF" + (errors.text().empty() ? "" : ": " + errors.text()));
    }
    auto root = model_->getRoot();
    if (!root) fail("the URDF has no root link");
    walk(*root, -1);
  }

  std::string label_;
  urdf::ModelInterfaceSharedPtr model_;
  std::vector<Link> model_links_;
  std::set<std::string> walked_;  // links walk() has added
  std::vector<Joint> joints_;
  std::vector<int> variables_;
  std::size_t shapes_ = 0;  // primitives so far, against kMaxShapes
};

}  // namespace

double Primitive::reach() const {
  double local = 0;  // farthest point from the primitive's own centre
  switch (kind) {
    case Kind::kBox:
      local = 0.5 * size.norm();
      break;
    case Kind::kCylinder:
      local = std::hypot(size.x(), 0.5 * size.z());
      break;
    case Kind::kSphere:
      local = size.x();
      break;
  }
  return origin.translation().norm() + local;
}

RobotModel RobotModel::fromUrdf(const std::string& urdf_text, const std::string& label) {
  ModelBuilder b(label);
  b.build(urdf_text);
  RobotModel m;
  m.name_ = b.model_->getName();
  m.links_ = std::move(b.model_links_);
  m.joints_ = std::move(b.joints_);
  m.variables_ = std::move(b.variables_);
  return m;
}

int RobotModel::findLink(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace fdit::robot
