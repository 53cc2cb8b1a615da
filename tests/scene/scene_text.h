#pragma once

#include <string>

// A small valid scene file for tests that edit one thing at a time.
inline std::string validSceneText() {
  return "name: tiny\n"
         "dimension: 2\n"
         "bounds: [0, 1]\n"
         "start: [0.1, 0.1]\n"
         "goal:\n"
         "  state: [0.9, 0.9]\n"
         "  tolerance: 0.01\n"
         "resolution: 0.01\n"
         "time_limit: 0.5\n"
         "obstacles:\n"
         "  - lower: [0.4, 0.0]\n"
         "    upper: [0.6, 0.7]\n";
}
