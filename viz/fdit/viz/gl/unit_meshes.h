#pragma once

#include <vector>

namespace fdit::viz {

// Triangles of a unit primitive, as interleaved position and normal (6 floats a vertex). The
// view scales and places one of each per item, so four meshes draw any robot scene.
struct Mesh {
  std::vector<float> vertices;
  int count() const { return static_cast<int>(vertices.size() / 6); }
};

Mesh unitBox();                                     // edges 1, centred
Mesh unitCylinder(int segments = 40);               // radius 1, z in [-0.5, 0.5], capped
Mesh unitSphere(int slices = 32, int stacks = 20);  // radius 1
Mesh unitCone(int segments = 32);  // base radius 1 at z = -0.5, apex at z = 0.5, capped

}  // namespace fdit::viz
