#pragma once

// Whether a URDF's joints make a tree, read from its XML before urdfdom builds a model of it.
// urdfdom links each parent link to its children by shared pointers, so joints that make a loop
// become a cycle of them; when urdfdom then refuses the file for another reason it drops the
// model it built and the cycle is never freed (a fuzzer's find). Checking first keeps such a
// file from reaching urdfdom at all, and says what is wrong with it.

#include <optional>
#include <string>

namespace fdit::robot {

// The first problem of the joints' parent and child links (a joint that is its own link's
// parent, a link that is the child of two joints, a loop), or nothing. XML that does not parse
// is left for urdfdom to report.
std::optional<std::string> jointTreeProblem(const std::string& urdf_text);

}  // namespace fdit::robot
