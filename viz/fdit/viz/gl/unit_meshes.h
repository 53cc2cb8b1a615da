#pragma once

#include <cstdint>
#include <vector>

namespace fdit::viz {

// Triangles of a unit primitive, as interleaved position and normal (6 floats a vertex). The
// view scales and places one of each per item, so four meshes draw any robot scene.
struct Mesh {
  std::vector<float> vertices;
  int count() const { return static_cast<int>(vertices.size() / 6); }
};

// The same triangles with each distinct vertex stored once and drawn by index: a GL draws
// (and a software one shades) a shared vertex once, not once per triangle round it.
struct IndexedMesh {
  std::vector<float> vertices;         // 6 floats a distinct vertex
  std::vector<std::uint16_t> indices;  // 3 a triangle, in the mesh's order
};
// Vertices equal in every float are one (a sphere's seams and poles, a box's face corners).
// std::invalid_argument past 65536 distinct vertices (16-bit indices, as WebGL2 draws fastest).
IndexedMesh indexedMesh(const Mesh& mesh);

Mesh unitBox();                                     // edges 1, centred
Mesh unitCylinder(int segments = 40);               // radius 1, z in [-0.5, 0.5], capped
Mesh unitSphere(int slices = 32, int stacks = 20);  // radius 1
Mesh unitCone(int segments = 32);  // base radius 1 at z = -0.5, apex at z = 0.5, capped

}  // namespace fdit::viz
