// Assembly, static solver statuses, stress utilities, modal solver API (docs/theory.md 5-7).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "parametrization/core/error.hpp"
#include "solver/fem/assembler.hpp"
#include "tests/support/box_mesh.hpp"
#include "solver/fem/modal.hpp"
#include "solver/fem/static_solver.hpp"
#include "solver/fem/stress.hpp"

namespace hf {
namespace {

const IsotropicMaterial kAlu(70e9, 0.33, 2700.0);

SolidMesh SmallPlate(FeElement kind = FeElement::kHex20R, bool clamp = true) {
  BoxMeshOptions o;
  o.length = 0.4;
  o.width = 0.2;
  o.height = 0.02;
  o.nx = 4;
  o.ny = 2;
  o.nz = 1;
  o.element_kind = kind;
  o.clamp_x0 = clamp;
  return BuildBoxMesh(o);
}

TEST(Assembler, MatricesSymmetricAndMassTotal) {
  const SolidMesh mesh = SmallPlate();
  const Assembler as(mesh, kAlu, {});
  const SparseMatrix K = as.Stiffness(), M = as.Mass();
  EXPECT_EQ(K.rows(), 3 * static_cast<int>(mesh.nodes.size()));
  // Reference: symmetric to round-off.
  EXPECT_LT(SparseMatrix(K - SparseMatrix(K.transpose())).norm(), 1e-12 * K.norm());
  Eigen::VectorXd t = Eigen::VectorXd::Zero(K.rows());
  for (int a = 0; a < K.rows() / 3; ++a) t[3 * a + 1] = 1.0;
  // Reference: rigid translation carries the total mass rho V = 2700 * 0.4 * 0.2 * 0.02.
  EXPECT_NEAR(t.dot(M * t), 2700.0 * 0.4 * 0.2 * 0.02, 1e-10);
  EXPECT_LT((K * t).norm(), 1e-8 * K.norm());
  // Body load: total = b V.
  const Eigen::VectorXd g = as.BodyLoad(Eigen::Vector3d(0, 0, -9.81 * 2700));
  EXPECT_NEAR(g.sum(), -9.81 * 2700 * 0.4 * 0.2 * 0.02, 1e-9);
}

TEST(Assembler, ClampEliminatesDofsAndPrescribedLoad) {
  const SolidMesh mesh = SmallPlate();
  const Assembler as(mesh, kAlu);
  EXPECT_EQ(as.dofs().num_free(), 3 * static_cast<int>(mesh.nodes.size() - mesh.clamped_nodes.size()));
  for (int n : mesh.clamped_nodes) EXPECT_EQ(as.dofs().Equation(n, 0), -1);
  const Eigen::VectorXd full = Eigen::VectorXd::LinSpaced(as.dofs().num_total(), 0, 1);
  // Restrict/Expand round trip (constrained entries from `prescribed`).
  EXPECT_LT((as.dofs().Expand(as.dofs().Restrict(full), &full) - full).norm(), 1e-15);
}

TEST(Assembler, NegativeJacobianNamesElement) {
  SolidMesh mesh = SmallPlate();
  auto& n = mesh.elements[3].nodes;  // mirror element 3 in zeta (bottom <-> top): det J < 0
  for (int a = 0; a < 4; ++a) {
    std::swap(n[a], n[a + 4]);
    std::swap(n[8 + a], n[12 + a]);
  }
  try {
    const Assembler as(mesh, kAlu);
    FAIL() << "inverted element accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "elements[3]");
    EXPECT_NE(std::string(e.what()).find("element 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Jacobian"), std::string::npos) << e.what();
  }
}

TEST(StaticSolver, UnclampedModelGivesStatusNotCrash) {
  const SolidMesh mesh = SmallPlate(FeElement::kHex20, /*clamp=*/false);
  const Assembler as(mesh, kAlu);
  const StaticResult r = SolveStatic(as.Stiffness(), as.BodyLoad(Eigen::Vector3d(0, 0, -1e4)));
  EXPECT_FALSE(r.status.ok());
  EXPECT_TRUE(r.status.code == StatusCode::kNotPositiveDefinite) << StatusName(r.status.code);
  EXPECT_NE(r.status.message.find("unclamped"), std::string::npos) << r.status.message;
  // Under-constrained: a single clamped node leaves rotations about it free.
  const Assembler one(mesh, kAlu, {0});
  const StaticResult r1 = SolveStatic(one.Stiffness(), one.BodyLoad(Eigen::Vector3d(0, 0, -1e4)));
  EXPECT_FALSE(r1.status.ok()) << "rcond " << r1.rcond;
  EXPECT_NE(r1.status.message.find("under-constrained"), std::string::npos);
}

TEST(StaticSolver, ReducedIntegrationStripIsRefused) {
  // docs/theory.md 5.2: a C3D20R strip one element wide and thick, clamped at one end, is singular
  // (4 zero-energy modes). The solver must report it, not return garbage.
  BoxMeshOptions o;
  o.length = 1.0;
  o.width = 0.1;
  o.height = 0.1;
  o.nx = 4;
  o.element_kind = FeElement::kHex20R;
  const SolidMesh mesh = BuildBoxMesh(o);
  const Assembler as(mesh, kAlu);
  const StaticResult r = SolveStatic(as.Stiffness(), as.BodyLoad(Eigen::Vector3d(0, 0, -1e4)));
  EXPECT_FALSE(r.status.ok()) << "rcond " << r.rcond;
  EXPECT_NE(r.status.message.find("zero-energy"), std::string::npos);
}

TEST(Stress, VonMisesAndPrincipal) {
  Vector6d s;
  s << 100, 0, 0, 0, 0, 0;
  EXPECT_NEAR(VonMises(s), 100.0, 1e-12);  // Reference: uniaxial sigma_vm = |sigma|
  s << 0, 0, 0, 50, 0, 0;
  EXPECT_NEAR(VonMises(s), 50.0 * std::sqrt(3.0), 1e-12);  // pure shear: sqrt(3) tau
  const Eigen::Vector3d p = PrincipalStresses(s);
  EXPECT_NEAR(p[0], 50.0, 1e-12);  // Reference: pure shear principal stresses tau, 0, -tau
  EXPECT_NEAR(p[1], 0.0, 1e-12);
  EXPECT_NEAR(p[2], -50.0, 1e-12);
  s << 10, 10, 10, 0, 0, 0;  // hydrostatic: triple root
  EXPECT_LT((PrincipalStresses(s) - Eigen::Vector3d::Constant(10)).norm(), 1e-12);
  s << 5, 5, 1, 0, 0, 0;  // double root (Jacobi fallback)
  EXPECT_LT((PrincipalStresses(s) - Eigen::Vector3d(5, 5, 1)).norm(), 1e-10);
  // General tensor vs a dense symmetric eigen-solver; invariants preserved by rotation.
  s << 30, -20, 10, 15, -5, 8;
  const Eigen::Vector3d q = PrincipalStresses(s);
  Eigen::Matrix3d a;
  a << 30, 15, 8, 15, -20, -5, 8, -5, 10;
  Eigen::Vector3d ref = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(a).eigenvalues().reverse();
  EXPECT_LT((q - ref).norm(), 1e-10);
  // sigma_vm^2 = 1/2 sum (s_i - s_j)^2 of principal values.
  EXPECT_NEAR(VonMises(s), std::sqrt(0.5 * ((q[0] - q[1]) * (q[0] - q[1]) + (q[1] - q[2]) * (q[1] - q[2]) +
                                            (q[2] - q[0]) * (q[2] - q[0]))), 1e-10);
}

TEST(Stress, ExtrapolationReproducesLinearSampledFields) {
  // Extrapolation is exact for fields that are (tri)linear in the scaled sampling frame.
  for (Formulation f : {Formulation::kHex20, Formulation::kWedge15, Formulation::kHex8}) {
    const Eigen::MatrixXd E = ExtrapolationMatrix(f);
    // Partition of unity -> constants are exact.
    EXPECT_LT((E.rowwise().sum() - Eigen::VectorXd::Ones(E.rows())).norm(), 1e-14) << Name(f);
    // A field linear in the natural coordinates: g(xi) = 1 + 2 xi + 3 eta - zeta.
    Eigen::VectorXd sampled(E.cols());
    const auto& pts = StressPoints(f);
    for (int k = 0; k < E.cols(); ++k) sampled[k] = 1 + 2 * pts[k][0] + 3 * pts[k][1] - pts[k][2];
    const Eigen::MatrixXd& nat = IsHex(f) ? Hex20NodeCoords() : Wedge15NodeCoords();
    const Eigen::VectorXd nodal = E * sampled;
    for (int a = 0; a < E.rows(); ++a)
      EXPECT_NEAR(nodal[a], 1 + 2 * nat(a, 0) + 3 * nat(a, 1) - nat(a, 2), 1e-13) << Name(f) << " node " << a;
  }
}

TEST(Modal, UnclampedModelAndBadOptionsGiveStatus) {
  const SolidMesh mesh = SmallPlate(FeElement::kHex20, false);
  const Assembler as(mesh, kAlu);
  const SparseMatrix K = as.Stiffness(), M = as.Mass();
  const ModalResult r = SolveModal(K, M, {.num_modes = 4});
  EXPECT_EQ(r.status.code, StatusCode::kNotPositiveDefinite) << r.status.message;
  EXPECT_NE(r.status.message.find("unclamped"), std::string::npos);
  // With a negative shift the free-free problem is solvable: 6 rigid-body modes at lambda ~ 0.
  ModalOptions o;
  o.num_modes = 8;
  o.shift = -1e3;
  const ModalResult free = SolveModal(K, M, o);
  ASSERT_TRUE(free.status.ok()) << free.status.message;
  for (int k = 0; k < 6; ++k) EXPECT_LT(std::abs(free.eigenvalues[k]), 1e-6 * free.eigenvalues[6]);
  EXPECT_GT(free.eigenvalues[6], 1.0);
  // Non-convergence -> status (one restart, tiny basis).
  const SolidMesh clamped_mesh = SmallPlate();
  const Assembler clamped(clamped_mesh, kAlu);
  ModalOptions bad;
  bad.num_modes = 6;
  bad.ncv = 7;
  bad.max_iterations = 1;
  bad.tolerance = 1e-15;
  const ModalResult nc = SolveModal(clamped.Stiffness(), clamped.Mass(), bad);
  EXPECT_EQ(nc.status.code, StatusCode::kNotConverged) << nc.status.message;
  EXPECT_EQ(SolveModal(K, M, {.num_modes = 0}).status.code, StatusCode::kInvalidInput);
}

TEST(Modal, MassNormalisedModesResidualsAndMac) {
  const SolidMesh mesh = SmallPlate();
  const Assembler as(mesh, kAlu);
  const SparseMatrix K = as.Stiffness(), M = as.Mass();
  const ModalResult r = SolveModal(K, M, {.num_modes = 6});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const Eigen::MatrixXd G = r.modes.transpose() * (M * r.modes);
  // Reference: Psi^T M Psi = I (mass normalisation and M-orthogonality), 1e-8.
  EXPECT_LT((G - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-8);
  for (int k = 0; k < 6; ++k) {
    EXPECT_LT(r.residuals[k], 1e-6);  // ||K x - lambda M x|| / ||K x||
    EXPECT_NEAR(r.eigenvalues[k], r.modes.col(k).dot(K * r.modes.col(k)), 1e-6 * r.eigenvalues[k]);  // Rayleigh
    if (k > 0) {
      EXPECT_GE(r.eigenvalues[k], r.eigenvalues[k - 1]);
    }
  }
  // MAC with itself = identity (modes are M-orthogonal, nearly orthogonal in the plain product).
  const Eigen::MatrixXd mac = Mac(r.modes, r.modes);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(mac(k, k), 1.0, 1e-12);
  // A sign flip and scale keep MAC = 1.
  EXPECT_NEAR(Mac(-3.0 * r.modes.col(2), r.modes.col(2))(0, 0), 1.0, 1e-12);
  // Shift below lambda_1 gives the same modes (MAC > 0.9999) and eigenvalues.
  ModalOptions o;
  o.num_modes = 6;
  o.shift = -0.01 * r.eigenvalues[0];
  const ModalResult s = SolveModal(K, M, o);
  ASSERT_TRUE(s.status.ok());
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(s.eigenvalues[k], r.eigenvalues[k], 1e-8 * r.eigenvalues[k]);
    EXPECT_GT(Mac(s.modes.col(k), r.modes.col(k))(0, 0), 0.9999);
  }
}

TEST(Modal, StandardFormAgreesWithSpectraGeneralizedShiftInvert) {
  // The default standard-form Lanczos and Spectra's SymGEigsShiftSolver (ShiftInvert mode with the
  // CHOLMOD operator) solve the same problem: eigenvalues to 1e-9 relative, modes MAC > 0.99999,
  // both with sigma = 0 and with a negative shift.
  const SolidMesh mesh = SmallPlate();
  const Assembler as(mesh, kAlu);
  const SparseMatrix K = as.Stiffness(), M = as.Mass();
  for (double shift_factor : {0.0, -0.05}) {
    ModalOptions a;
    a.num_modes = 6;
    const ModalResult ra = SolveModal(K, M, a);
    ASSERT_TRUE(ra.status.ok()) << ra.status.message;
    ModalOptions b = a;
    b.method = ModalMethod::kGeneralizedShiftInvert;
    b.shift = shift_factor * ra.eigenvalues[0];
    a.shift = b.shift;
    const ModalResult rb = SolveModal(K, M, b), rc = SolveModal(K, M, a);
    ASSERT_TRUE(rb.status.ok()) << rb.status.message;
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(rb.eigenvalues[k], rc.eigenvalues[k], 1e-9 * rc.eigenvalues[k]) << "mode " << k;
      EXPECT_GT(Mac(rb.modes.col(k), rc.modes.col(k))(0, 0), 0.99999) << "mode " << k;
      EXPECT_LT(rb.residuals[k], 1e-6);
    }
  }
}

TEST(Modal, ModeTypeLabels) {
  // Plate 0.4 x 0.2 x 0.02 clamped at x = 0: mode 1 flap bending, mode 2 torsion, and an
  // edgewise (in-plane, y) bending mode among the first six.
  const SolidMesh mesh = SmallPlate();
  const Assembler as(mesh, kAlu);
  const ModalResult r = SolveModal(as.Stiffness(), as.Mass(), {.num_modes = 6});
  ASSERT_TRUE(r.status.ok());
  std::vector<ModeType> t;
  for (int k = 0; k < 6; ++k) {
    ModeShapeShares sh;
    t.push_back(ClassifyMode(mesh, as.dofs().Expand(r.modes.col(k)), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), &sh));
    std::printf("plate mode %d: %.2f Hz %s (bend %.2e tors %.2e edge %.2e axial %.2e)\n", k + 1, r.frequencies_hz[k],
                ToString(t.back()).c_str(), sh.bending, sh.torsion, sh.edgewise, sh.axial);
  }
  EXPECT_EQ(t[0], ModeType::kBending);  // Reference: first mode of a clamped plate = 1st flap bending
  EXPECT_EQ(t[1], ModeType::kTorsion);  // 1st torsion (below 2nd bending for chord/span = 0.5)
  EXPECT_NE(std::find(t.begin(), t.end(), ModeType::kEdgewise), t.end());
}

}  // namespace
}  // namespace hf
