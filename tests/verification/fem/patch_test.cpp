// docs/validation.md S1: patch tests on distorted meshes. A linear displacement field is imposed on the
// boundary nodes; the interior displacements must be exact and the stress constant (1e-10 rel.).
#include <gtest/gtest.h>

#include <ostream>

#include "solver/fem/assembler.hpp"
#include "tests/support/box_mesh.hpp"
#include "solver/fem/static_solver.hpp"
#include "solver/fem/stress.hpp"

namespace hf {
namespace {

struct PatchCase {
  ElementType type;
  FeElement kind;
  const char* name;
};
/// Prints the element name, so gtest and ctest show "C3D20" instead of the object's bytes.
void PrintTo(const PatchCase& c, std::ostream* os) { *os << c.name; }

class PatchTest : public ::testing::TestWithParam<PatchCase> {};

TEST_P(PatchTest, LinearFieldReproducedOnDistortedMesh) {
  const PatchCase c = GetParam();
  BoxMeshOptions o;
  o.length = 2.0;
  o.width = 1.5;
  o.height = 1.0;
  o.nx = 3;
  o.ny = 3;
  o.nz = 3;
  o.type = c.type;
  o.element_kind = c.kind;
  o.perturbation = 0.15;  // interior corners moved by up to 0.3 of the smallest half-cell
  o.clamp_x0 = false;
  const SolidMesh mesh = BuildBoxMesh(o);
  const IsotropicMaterial mat(70e9, 0.3, 2700.0);
  const std::vector<int> boundary = BoxBoundaryNodes(mesh, o);
  const Assembler as(mesh, mat, boundary);
  ASSERT_GT(as.dofs().num_free(), 0);
  // u = u0 + A x (A general, not symmetric): constant strain.
  Eigen::Matrix3d A;
  A << 1.0, 0.4, -0.3, 0.2, -0.7, 0.5, -0.6, 0.1, 0.9;
  A *= 1e-3;
  const Eigen::Vector3d u0(1e-3, -2e-3, 0.5e-3);
  Eigen::VectorXd exact(as.dofs().num_total());
  for (std::size_t a = 0; a < mesh.nodes.size(); ++a) exact.segment<3>(3 * a) = u0 + A * mesh.nodes[a];
  const SparseMatrix K = as.Stiffness();
  const StaticResult r = SolveStatic(K, as.PrescribedLoad(exact));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const Eigen::VectorXd u = as.dofs().Expand(r.u, &exact);
  // Reference: exact linear field; tolerance 1e-10 relative to max |u| (docs/validation.md S1).
  EXPECT_LT((u - exact).cwiseAbs().maxCoeff(), 1e-10 * exact.cwiseAbs().maxCoeff()) << c.name;
  // Reference stress: D * eps with eps = sym(A) in Voigt order (engineering shear).
  Vector6d eps;
  eps << A(0, 0), A(1, 1), A(2, 2), A(0, 1) + A(1, 0), A(1, 2) + A(2, 1), A(2, 0) + A(0, 2);
  const Vector6d sigma = mat.Elasticity() * eps;
  const double scale = sigma.cwiseAbs().maxCoeff();
  double worst_gauss = 0.0;
  for (const auto& elem : SampleStresses(as, u))
    for (const Vector6d& s : elem) worst_gauss = std::max(worst_gauss, (s - sigma).cwiseAbs().maxCoeff());
  EXPECT_LT(worst_gauss, 1e-10 * scale) << c.name;  // Reference: constant stress, 1e-10 relative
  const Eigen::MatrixXd nodal = NodalStresses(as, u);
  double worst_nodal = 0.0;
  for (int a = 0; a < nodal.rows(); ++a) worst_nodal = std::max(worst_nodal, (nodal.row(a).transpose() - sigma).cwiseAbs().maxCoeff());
  EXPECT_LT(worst_nodal, 1e-10 * scale) << c.name;  // extrapolation + averaging keep it constant
  RecordProperty("max_displacement_error", std::to_string((u - exact).cwiseAbs().maxCoeff()));
}

INSTANTIATE_TEST_SUITE_P(
    S1, PatchTest,
    ::testing::Values(PatchCase{ElementType::kHex20, FeElement::kHex20, "C3D20"},
                      PatchCase{ElementType::kHex20, FeElement::kHex20R, "C3D20R"},
                      PatchCase{ElementType::kWedge15, FeElement::kHex20, "C3D15"},
                      PatchCase{ElementType::kHex8, FeElement::kHex8, "C3D8"},
                      PatchCase{ElementType::kHex8, FeElement::kHex8I, "C3D8I"},
                      PatchCase{ElementType::kWedge6, FeElement::kHex8, "C3D6"}),
    [](const ::testing::TestParamInfo<PatchCase>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace hf
