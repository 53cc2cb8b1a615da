#include "fdit/scene/robot_section.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "fdit/common/limits.h"
#include "fdit/robot/robot_task.h"

namespace fdit::scene {
namespace {

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// Metres a world box may be long or lie from the origin, as a URDF's shapes (robot_model.cpp):
// beyond that the collision tests lose their precision.
constexpr double kMaxExtent = 1e4;

std::array<double, 3> triple(const YamlAccess& y, const YAML::Node& node, const std::string& what) {
  const auto v = y.numbers(node, 3, what);
  return {v[0], v[1], v[2]};
}

std::array<double, 3> position(const YamlAccess& y, const YAML::Node& node,
                               const std::string& what) {
  const auto v = triple(y, node, what);
  for (std::size_t i = 0; i < 3; ++i) {
    if (std::abs(v[i]) > kMaxExtent) {
      y.fail(node[i], "expected " + what + " within " +
                          std::to_string(static_cast<int>(kMaxExtent)) + " m of the origin");
    }
  }
  return v;
}

Eigen::Vector3d boxSize(const YamlAccess& y, const YAML::Node& node, const std::string& what) {
  const auto v = y.numbers(node, 3, what);
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(v[i] > 0 && v[i] <= kMaxExtent)) {
      y.fail(node[i], "expected edge lengths above 0 and up to " +
                          std::to_string(static_cast<int>(kMaxExtent)) + " m for " + what);
    }
  }
  return {v[0], v[1], v[2]};
}

robot::Rgb color(const YamlAccess& y, const YAML::Node& node, const std::string& what) {
  const auto c = triple(y, node, what);
  for (std::size_t i = 0; i < 3; ++i) {
    if (c[i] < 0 || c[i] > 1) y.fail(node[i], "expected colour channels in [0, 1] for " + what);
  }
  return c;
}

robot::Pose pose(const YamlAccess& y, const YAML::Node& map, const std::string& what) {
  robot::Pose p;
  p.xyz = position(y, y.require(map, "xyz", what), what + " xyz");
  if (map["rpy"]) p.rpy = triple(y, map["rpy"], what + " rpy");
  return p;
}

std::string readUrdfFile(const YamlAccess& y, const YAML::Node& node, const std::string& path) {
  try {
    return readBoundedFile(path, "the URDF file '" + path + "'");
  } catch (const InputError& e) {
    y.fail(node, e.message());  // at the scene's urdf key
  }
}

void readUrdf(const YamlAccess& y, const YAML::Node& section, robot::RobotTask& task,
              std::vector<std::string>& files) {
  const YAML::Node file = section["urdf"], text = section["urdf_text"];
  if (file && text) y.fail(text, "give either urdf (a file) or urdf_text, not both");
  if (file) {
    const std::string name = y.text(file, "robot urdf");
    const std::string path = !name.empty() && name[0] == '/' ? name : folderOf(y.file()) + name;
    task.urdf_text = readUrdfFile(y, file, path);
    files.push_back(path);
    task.model =
        robot::RobotModel::fromUrdf(task.urdf_text, path);  // its errors name the URDF file
  } else if (text) {
    task.urdf_text = y.text(text, "robot urdf_text");
    try {
      task.model = robot::RobotModel::fromUrdf(task.urdf_text, y.file());
    } catch (const InputError& e) {
      y.fail(text, "in robot.urdf_text: " + e.message());
    }
  } else {
    y.fail(section, "missing 'urdf' (a URDF file) in the robot section");
  }
}

void readWorld(const YamlAccess& y, const YAML::Node& list, robot::RobotTask& task) {
  if (!list.IsSequence()) y.fail(list, "expected robot.world to be a list of boxes");
  // The limit of box worlds holds here too: every state check tests the robot against each.
  if (list.size() > limitValue(Limit::kSceneBoxes)) {
    y.fail(list, "robot.world lists " + std::to_string(list.size()) + " boxes, above " +
                     describeLimit(Limit::kSceneBoxes));
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node b = list[i];
    const std::string what = "world box " + std::to_string(i + 1);
    y.requireMap(b, what);
    y.checkKeys(b, {"label", "size", "xyz", "rpy", "color"}, what);
    robot::WorldBox box;
    box.label = b["label"] ? y.text(b["label"], what + " label") : what;
    box.size = boxSize(y, y.require(b, "size", what), what + " size");
    box.pose = pose(y, b, what);
    if (b["color"]) box.color = color(y, b["color"], what + " color");
    task.world.push_back(std::move(box));
  }
}

std::string linkList(const robot::RobotModel& model) {
  std::string s;
  for (const auto& l : model.links()) s += (s.empty() ? "" : ", ") + l.name;
  return s;
}

void readCarried(const YamlAccess& y, const YAML::Node& c, robot::RobotTask& task) {
  const std::string what = "robot.carried";
  y.requireMap(c, what);
  y.checkKeys(c, {"label", "link", "size", "xyz", "rpy", "color"}, what);
  robot::CarriedBox box;
  if (c["label"]) box.label = y.text(c["label"], what + " label");
  const YAML::Node link = y.require(c, "link", what);
  box.link = y.text(link, what + " link");
  box.link_index = task.model.findLink(box.link);
  if (box.link_index < 0) {
    y.fail(link, "unknown link '" + box.link + "'; the robot's links are: " + linkList(task.model));
  }
  box.size = boxSize(y, y.require(c, "size", what), what + " size");
  box.offset = pose(y, c, what);
  if (c["color"]) box.color = color(y, c["color"], what + " color");
  task.carried = std::move(box);
}

std::string variableList(const robot::RobotModel& model) {
  std::string s;
  for (int j : model.variables()) {
    s += (s.empty() ? "" : ", ") + model.joints()[static_cast<std::size_t>(j)].name;
  }
  return s;
}

void fitScene(const YamlAccess& y, const YAML::Node& root, const robot::RobotModel& model,
              Scene& s) {
  for (const char* key : {"obstacles", "generators"}) {
    if (root[key]) {
      y.fail(root[key], std::string("a robot scene has no '") + key +
                            "' (R^n boxes); put its boxes in robot.world");
    }
  }
  // Exact segment tests exist only for box worlds; the robot is checked state by state.
  if (root["motion_check"] && s.motion_check != MotionCheck::kDiscrete) {
    y.fail(root["motion_check"], "a robot scene needs motion_check: discrete");
  }
  s.motion_check = MotionCheck::kDiscrete;
  if (s.dimension != model.dof()) {
    y.fail(root["dimension"], "dimension is " + std::to_string(s.dimension) + " but robot '" +
                                  model.name() + "' has " + std::to_string(model.dof()) +
                                  " moving joints (" + variableList(model) + ")");
  }
  const bool given = !s.lower.empty();
  if (!given) {
    s.lower.resize(s.dimension);
    s.upper.resize(s.dimension);
  }
  for (std::size_t a = 0; a < s.dimension; ++a) {
    const robot::Joint& j = model.joints()[static_cast<std::size_t>(model.variables()[a])];
    if (!given) {
      if (!std::isfinite(j.lower) || !std::isfinite(j.upper)) {
        y.fail(root["robot"],
               "joint '" + j.name + "' has no limits (continuous); give the scene bounds");
      }
      s.lower[a] = j.lower;
      s.upper[a] = j.upper;
    } else if (s.lower[a] < j.lower || s.upper[a] > j.upper) {
      std::ostringstream m;
      m << "bounds of axis " << a << " [" << s.lower[a] << ", " << s.upper[a]
        << "] reach outside the limits of joint '" << j.name << "' [" << j.lower << ", " << j.upper
        << "]";
      y.fail(root["bounds"], m.str());
    }
  }
}

void writePose(YAML::Emitter& out, const robot::Pose& p) {
  out << YAML::Key << "xyz" << YAML::Value << YAML::Flow
      << std::vector<double>(p.xyz.begin(), p.xyz.end());
  out << YAML::Key << "rpy" << YAML::Value << YAML::Flow
      << std::vector<double>(p.rpy.begin(), p.rpy.end());
}

void writeColor(YAML::Emitter& out, const std::optional<robot::Rgb>& c) {
  if (c) {
    out << YAML::Key << "color" << YAML::Value << YAML::Flow
        << std::vector<double>(c->begin(), c->end());
  }
}

std::vector<double> vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

}  // namespace

void readRobotSection(const YamlAccess& y, const YAML::Node& root, Scene& scene) {
  const YAML::Node section = root["robot"];
  y.requireMap(section, "the robot section");
  y.checkKeys(section, {"urdf", "urdf_text", "world", "carried"}, "the robot section");
  auto task = std::make_shared<robot::RobotTask>();
  readUrdf(y, section, *task, scene.files);
  if (section["world"]) readWorld(y, section["world"], *task);
  if (section["carried"]) readCarried(y, section["carried"], *task);
  fitScene(y, root, task->model, scene);
  scene.robot = std::move(task);
}

void writeRobotSection(YAML::Emitter& out, const robot::RobotTask& task) {
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "urdf_text" << YAML::Value << YAML::Literal << task.urdf_text;
  if (task.carried) {
    const robot::CarriedBox& c = *task.carried;
    out << YAML::Key << "carried" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "label" << YAML::Value << c.label;
    out << YAML::Key << "link" << YAML::Value << c.link;
    out << YAML::Key << "size" << YAML::Value << YAML::Flow << vec(c.size);
    writePose(out, c.offset);
    writeColor(out, c.color);
    out << YAML::EndMap;
  }
  out << YAML::Key << "world" << YAML::Value << YAML::BeginSeq;
  for (const robot::WorldBox& b : task.world) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "label" << YAML::Value << b.label;
    out << YAML::Key << "size" << YAML::Value << YAML::Flow << vec(b.size);
    writePose(out, b.pose);
    writeColor(out, b.color);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
}

}  // namespace fdit::scene
