#include "fdit/robot/urdf_joint_tree.h"

#include <tinyxml.h>

#include <map>
#include <utility>

namespace fdit::robot {
namespace {

const char* linkOf(const TiXmlElement& joint, const char* which) {
  const TiXmlElement* e = joint.FirstChildElement(which);
  return e ? e->Attribute("link") : nullptr;
}

}  // namespace

std::optional<std::string> jointTreeProblem(const std::string& urdf_text) {
  TiXmlDocument doc;
  doc.Parse(urdf_text.c_str());
  if (doc.Error()) return std::nullopt;
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) return std::nullopt;
  struct Edge {
    std::string parent;
    std::string joint;
  };
  std::map<std::string, Edge> parent_of;  // child link -> its joint and that joint's parent
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const char* parent = linkOf(*j, "parent");
    const char* child = linkOf(*j, "child");
    if (!name || !parent || !child) continue;  // urdfdom says what is missing
    if (std::string(parent) == child) {
      return "joint '" + std::string(name) + "' has link '" + child +
             "' as both its parent and its child";
    }
    auto [at, fresh] = parent_of.emplace(child, Edge{parent, name});
    if (!fresh) {
      return "link '" + std::string(child) + "' is the child of more than one joint ('" +
             at->second.joint + "' and '" + name + "')";
    }
  }
  // Each link has at most one parent now, so a loop is a walk up the parents that comes back;
  // more steps than joints means it did.
  for (const auto& [start, edge] : parent_of) {
    std::string link = start;
    for (std::size_t steps = 0; steps <= parent_of.size(); ++steps) {
      const auto up = parent_of.find(link);
      if (up == parent_of.end()) break;
      link = up->second.parent;
      if (link == start) {
        return "link '" + start + "' is on a loop of joints (through joint '" + edge.joint +
               "'); the joints of a robot make a tree";
      }
    }
  }
  return std::nullopt;
}

}  // namespace fdit::robot
