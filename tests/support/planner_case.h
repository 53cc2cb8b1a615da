#pragma once

#include <cctype>
#include <ostream>
#include <string>

namespace fdit {

// One (planner, shipped scene) pair of a parameterised planner test.
struct PlannerCase {
  const char* planner;
  const char* scene;
};

inline void PrintTo(const PlannerCase& c, std::ostream* os) {
  *os << c.planner << " on " << c.scene;
}

// "aitstar_dw_r4": a test name from the pair (GoogleTest names are identifiers).
template <class Info>
std::string plannerCaseName(const Info& info) {
  std::string name = std::string(info.param.planner) + "_" + info.param.scene;
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

}  // namespace fdit
