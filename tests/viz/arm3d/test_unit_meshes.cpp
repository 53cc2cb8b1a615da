// The unit solids drawn by index: the same triangles, in the same order, each shared vertex
// stored once.

#include <gtest/gtest.h>

#include <cstddef>

#include "fdit/viz/gl/unit_meshes.h"

namespace fdit::viz {
namespace {

TEST(UnitMeshes, IndexedMeshesDrawTheSameTrianglesFromFewerVertices) {
  const struct {
    const char* name;
    Mesh mesh;
  } meshes[] = {{"box", unitBox()},
                {"cylinder", unitCylinder()},
                {"sphere", unitSphere()},
                {"coarse sphere", unitSphere(10, 6)},
                {"cone", unitCone()}};
  for (const auto& [name, mesh] : meshes) {
    const IndexedMesh indexed = indexedMesh(mesh);
    ASSERT_EQ(indexed.indices.size(), static_cast<std::size_t>(mesh.count())) << name;
    ASSERT_EQ(indexed.vertices.size() % 6, 0u) << name;
    for (std::size_t i = 0; i < indexed.indices.size(); ++i) {
      const std::size_t v = indexed.indices[i];
      ASSERT_LT(6 * v, indexed.vertices.size()) << name;
      for (std::size_t f = 0; f < 6; ++f) {
        ASSERT_EQ(indexed.vertices[6 * v + f], mesh.vertices[6 * i + f]) << name << " index " << i;
      }
    }
    // Neighbouring triangles of one face share vertices.
    EXPECT_LT(indexed.vertices.size(), mesh.vertices.size()) << name;
  }
}

}  // namespace
}  // namespace fdit::viz
