// Closed validation bodies (tests/support/body_meshes.hpp): counts, watertightness, orientation.
#include <gtest/gtest.h>

#include <cmath>

#include "parametrization/core/error.hpp"
#include "tests/support/body_meshes.hpp"

namespace hf {
namespace {

void ExpectClosedOutward(const PanelMesh& m, double tol_vector_area) {
  Vec3 vector_area = Vec3::Zero();
  for (const auto& p : m.panels) {
    vector_area += p.area * p.normal;
    EXPECT_GT(p.normal.dot(p.centroid), 0.0);  // n into the fluid = outward for these bodies
    EXPECT_GT(p.area, 0.0);
  }
  // sum n S = 0 for a closed surface of straight-edged quads (exact vector areas): round-off.
  EXPECT_LT(vector_area.norm(), tol_vector_area);
}

TEST(BodyMeshes, CubeSphere) {
  for (auto map : {CubeSphereMapping::kEquidistant, CubeSphereMapping::kEquiangular}) {
    const PanelMesh m = MakeCubeSphereMesh(2.0, 6, map);
    EXPECT_EQ(m.panels.size(), 6u * 36u);
    EXPECT_EQ(m.nodes.size(), 6u * 36u + 2u);  // Euler: V = F + 2 for a quad mesh of a sphere
    for (const auto& x : m.nodes) EXPECT_NEAR(x.norm(), 2.0, 1e-14);
    ExpectClosedOutward(m, 1e-13);
    double area = 0.0;
    for (const auto& p : m.panels) area += p.area;
    EXPECT_LT(area, 4.0 * kPi * 4.0);           // chordal panels lie inside the sphere
    EXPECT_GT(area, 0.97 * 4.0 * kPi * 4.0);    // ... by O(h^2)
  }
  EXPECT_THROW(MakeCubeSphereMesh(1.0, 0), InputError);
  EXPECT_THROW(MakeCubeSphereMesh(-1.0, 3), InputError);
}

TEST(BodyMeshes, EllipsoidAndSpheroid) {
  const PanelMesh e = MakeEllipsoidCubeMesh(2.0, 0.5, 0.5, 5);
  for (const auto& x : e.nodes)
    EXPECT_NEAR(std::pow(x.x() / 2.0, 2) + std::pow(x.y() / 0.5, 2) + std::pow(x.z() / 0.5, 2), 1.0,
                1e-13);
  ExpectClosedOutward(e, 1e-13);
  const PanelMesh s = MakeSpheroidMesh(2.0, 0.5, 10, 12);
  EXPECT_EQ(s.panels.size(), 120u);
  EXPECT_EQ(s.nodes.size(), 9u * 12u + 2u);
  ExpectClosedOutward(s, 1e-13);
  int triangles = 0;
  for (const auto& p : s.panels) {
    int distinct = 4;
    for (int k = 0; k < 4; ++k)
      if (p.nodes[k] == p.nodes[(k + 1) % 4]) --distinct;
    triangles += distinct == 3;
  }
  EXPECT_EQ(triangles, 24);  // the pole panels are triangles (one collapsed edge)
  EXPECT_THROW(MakeSpheroidMesh(1.0, 1.0, 1, 8), InputError);
}

}  // namespace
}  // namespace hf
