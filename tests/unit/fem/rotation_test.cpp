// Rotating blade (docs/theory.md 6 and 12, pitfall 8): RotatingStiffness and CampbellSweep. Sign checks of
// the spin-softening and stress-stiffening terms, the centrifugal prestress of a radial bar against
// the 1-D solution, and MAC tracking of two modes that cross. The Southwell coefficients (S6) are in
// tests/verification/fem/rotation_southwell_test.cpp.
#include "solver/fem/rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "parametrization/core/error.hpp"
#include "solver/fem/assembler.hpp"
#include "tests/support/box_mesh.hpp"
#include "solver/fem/modal.hpp"
#include "solver/fem/stress.hpp"

namespace hf {
namespace {

constexpr double kPi = std::numbers::pi;

// Radial bar along x (root x = 0 clamped), width b along y, thickness h along z, C3D20.
SolidMesh Bar(double L, double b, double h, int nx, int ny = 1, int nz = 1) {
  BoxMeshOptions o;
  o.length = L;
  o.width = b;
  o.height = h;
  o.nx = nx;
  o.ny = ny;
  o.nz = nz;
  o.type = ElementType::kHex20;
  o.element_kind = FeElement::kHex20;
  return BuildBoxMesh(o);
}

// Rotation about z through the root centre of the bar: flap = z (along the axis), lag = y.
RotationOptions AboutZ(double b, double h, double rpm) {
  RotationOptions o;
  o.rpm = rpm;
  o.axis = Eigen::Vector3d::UnitZ();
  o.origin = Eigen::Vector3d(0, 0.5 * b, 0.5 * h);
  return o;
}

double RpmOf(double omega) { return omega * 60.0 / (2 * kPi); }

TEST(Rotation, RpmZeroReturnsKUnchanged) {
  const SolidMesh mesh = Bar(1.0, 0.04, 0.02, 6);
  const IsotropicMaterial mat(70e9, 0.3, 2700);
  const Assembler as(mesh, mat);
  const SparseMatrix K = as.Stiffness();
  const RotatingState s = RotatingStiffness(as, K, AboutZ(0.04, 0.02, 0.0));
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  // Reference: K_eff = K exactly at rpm 0 (RotatingStiffness contract), u0 = 0.
  EXPECT_EQ(SparseMatrix(s.K_eff - K).norm(), 0.0);
  EXPECT_EQ(s.u0.norm(), 0.0);
  EXPECT_EQ(s.omega, 0.0);
}

TEST(Rotation, SpinSofteningOnlyIsMinusOmegaSquaredProjectedMass) {
  const SolidMesh mesh = Bar(1.0, 0.04, 0.02, 6);
  const IsotropicMaterial mat(70e9, 0.3, 2700);
  const Assembler as(mesh, mat);
  const SparseMatrix K = as.Stiffness();
  RotationOptions o = AboutZ(0.04, 0.02, 600.0);
  o.stress_stiffening = false;
  const RotatingState s = RotatingStiffness(as, K, o);
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  const double omega = 2 * kPi * 600.0 / 60.0;
  EXPECT_NEAR(s.omega, omega, 1e-12 * omega);  // Reference: Omega = 2 pi n / 60
  const SparseMatrix MP = as.ProjectedMass(Eigen::Vector3d::UnitZ());
  // Reference: K_eff = K - Omega^2 M_P (docs/theory.md 6), to round-off.
  EXPECT_LT(SparseMatrix(s.K_eff - (K - omega * omega * MP)).norm(), 1e-13 * K.norm());
  EXPECT_TRUE(s.prestress.empty());

  // P = I - e e^T: a translation along the axis e carries no spin softening; a translation normal
  // to it carries the full mass (tolerances: round-off).
  Eigen::VectorXd tz = Eigen::VectorXd::Zero(K.rows()), ty = tz;
  for (int a = 0; a < K.rows() / 3; ++a) {
    tz[3 * a + 2] = 1.0;
    ty[3 * a + 1] = 1.0;
  }
  const SparseMatrix M = as.Mass();
  EXPECT_LT((MP * tz).norm(), 1e-14 * (M * tz).norm());
  EXPECT_NEAR(ty.dot(MP * ty), ty.dot(M * ty), 1e-12 * ty.dot(M * ty));
  // A non-unit axis is normalised: same K_eff with axis (0, 0, 5).
  o.axis = Eigen::Vector3d(0, 0, 5);
  EXPECT_LT(SparseMatrix(RotatingStiffness(as, K, o).K_eff - s.K_eff).norm(), 1e-13 * K.norm());
}

// Radial bar, nu = 0: sigma_xx(x) = rho Omega^2 (L^2 - x^2) / 2 (tension), tip elongation
// u(L) = rho Omega^2 L^3 / (3 E) (1-D, spin softening of the axial motion negligible since
// rho Omega^2 L^2 / E ~ 1e-4 here).
TEST(Rotation, RadialBarPrestressIsTensionAndMatchesOneDimensionalSolution) {
  const double L = 1.0, b = 0.02, h = 0.02, E = 70e9, rho = 2700;
  const SolidMesh mesh = Bar(L, b, h, 20);
  const IsotropicMaterial mat(E, 0.0, rho);
  const Assembler as(mesh, mat);
  const SparseMatrix K = as.Stiffness();
  const double rpm = 500.0, omega = 2 * kPi * rpm / 60.0;  // Omega = 0.5 omega_1 (first bending)
  const RotatingState s = RotatingStiffness(as, K, AboutZ(b, h, rpm));
  ASSERT_TRUE(s.status.ok()) << s.status.message;
  EXPECT_GT(s.static_rcond, 0.0);
  const Eigen::VectorXd u = as.dofs().Expand(s.u0);
  const double tip_ref = rho * omega * omega * L * L * L / (3 * E);
  double tip = 0;
  int count = 0;
  for (std::size_t a = 0; a < mesh.nodes.size(); ++a)
    if (std::abs(mesh.nodes[a].x() - L) < 1e-9) {
      tip += u[3 * a];
      ++count;
    }
  tip /= count;
  // Reference: 1-D bar u(L) = rho Omega^2 L^3 / (3E) > 0 (outwards); tolerance 0.1 % (quadratic
  // elements on a cubic displacement, 20 elements).
  EXPECT_NEAR(tip, tip_ref, 1e-3 * tip_ref);

  // Prestress at the stiffness-rule points: tension, sigma_xx = rho Omega^2 (L^2 - x^2) / 2.
  const double s_root = 0.5 * rho * omega * omega * L * L;
  double worst = 0;
  ASSERT_EQ(static_cast<int>(s.prestress.size()), as.num_elements());
  for (int e = 0; e < as.num_elements(); ++e) {
    const auto X = as.ElementCoords(e);
    const auto& rule = StiffnessRule(as.formulation(e));
    for (std::size_t q = 0; q < rule.size(); ++q) {
      const Eigen::Vector3d x = X.transpose() * EvaluateGeometry(as.formulation(e), X, rule[q].xi).N;
      const double ref = 0.5 * rho * omega * omega * (L * L - x.x() * x.x());
      worst = std::max(worst, std::abs(s.prestress[e][q][0] - ref));
    }
  }
  // Reference: 1-D sigma_xx; tolerance 0.5 % of the root value (sigma is quadratic in x, the
  // element strain is quadratic too: only the 3-D effects of the clamp and of the small lateral
  // body force rho Omega^2 (y - b/2) remain).
  EXPECT_LT(worst, 5e-3 * s_root) << "root stress " << s_root;

  // Linearity in the extra load: u0(f_c + f) - u0(f_c) solves (K - Omega^2 M_P) du = f.
  Eigen::VectorXd f = Eigen::VectorXd::Zero(K.rows());
  for (int a = 0; a < K.rows() / 3; ++a) f[3 * a + 2] = 0.01;
  const RotatingState s2 = RotatingStiffness(as, K, AboutZ(b, h, rpm), &f);
  ASSERT_TRUE(s2.status.ok()) << s2.status.message;
  const SparseMatrix Ks = K - omega * omega * as.ProjectedMass(Eigen::Vector3d::UnitZ());
  // Tolerance: round-off of two solves (cond(K) ~ 1e10 for this slender bar) and of their difference.
  EXPECT_LT((Ks * (s2.u0 - s.u0) - f).norm(), 1e-6 * f.norm());
}

double LowestOfType(const Assembler& as, const SparseMatrix& K, const SparseMatrix& M, ModeType type) {
  const ModalResult r = SolveModal(K, M, {.num_modes = 4});
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  for (int k = 0; k < r.eigenvalues.size(); ++k)
    if (ClassifyMode(as.mesh(), as.dofs().Expand(r.modes.col(k)), Eigen::Vector3d::UnitX(),
                     Eigen::Vector3d::UnitZ()) == type)
      return r.eigenvalues[k];
  ADD_FAILURE() << "no mode of type " << ToString(type);
  return 0;
}

// Signs (pitfall 8): spin softening lowers the in-plane (lag, y) mode by ~Omega^2 and leaves the
// flap (z, along the axis) mode unchanged; stress stiffening alone raises both.
TEST(Rotation, SpinSofteningLowersLagOnlyAndTensionStiffens) {
  const double L = 1.0, b = 0.03, h = 0.015;
  const SolidMesh mesh = Bar(L, b, h, 20);
  const IsotropicMaterial mat(70e9, 0.3, 2700);
  const Assembler as(mesh, mat);
  const SparseMatrix K = as.Stiffness(), M = as.Mass();
  const double flap0 = LowestOfType(as, K, M, ModeType::kBending);
  const double lag0 = LowestOfType(as, K, M, ModeType::kEdgewise);
  const double omega = 0.3 * std::sqrt(flap0);
  RotationOptions soft = AboutZ(b, h, RpmOf(omega));
  soft.stress_stiffening = false;
  const RotatingState ss = RotatingStiffness(as, K, soft);
  ASSERT_TRUE(ss.status.ok()) << ss.status.message;
  const double flap_s = LowestOfType(as, ss.K_eff, M, ModeType::kBending);
  const double lag_s = LowestOfType(as, ss.K_eff, M, ModeType::kEdgewise);
  // Reference: omega^2 = omega_0^2 - Omega^2 psi^T M_P psi, psi^T M_P psi = 1 - (axial share of the
  // lag mode, ~1e-3) for lag and ~0 for flap (tolerance 1 % of Omega^2).
  EXPECT_NEAR(lag_s, lag0 - omega * omega, 0.01 * omega * omega);
  EXPECT_NEAR(flap_s, flap0, 0.01 * omega * omega);

  RotationOptions stiff = AboutZ(b, h, RpmOf(omega));
  stiff.spin_softening = false;
  const RotatingState st = RotatingStiffness(as, K, stiff);
  ASSERT_TRUE(st.status.ok()) << st.status.message;
  // Reference: centrifugal tension stiffens, Southwell a ~ 1.19 for both first bending modes
  // (lower bound 1.0 Omega^2 chosen well below it: this checks the sign, S6 checks the value).
  EXPECT_GT(LowestOfType(as, st.K_eff, M, ModeType::kBending) - flap0, 1.0 * omega * omega);
  EXPECT_GT(LowestOfType(as, st.K_eff, M, ModeType::kEdgewise) - lag0, 1.0 * omega * omega);
}

// Flap (z) starts below lag (y) since h < b, but rises faster (a = 1.19 against 0.19): the two cross
// near Omega = 0.31 omega_lag. MAC tracking must keep each physical mode in its column.
TEST(Rotation, CampbellSweepTracksCrossingModesByMac) {
  const double L = 1.0, b = 0.02, h = 0.019;
  const SolidMesh mesh = Bar(L, b, h, 20);
  const IsotropicMaterial mat(70e9, 0.3, 2700);
  const Assembler as(mesh, mat);
  const SparseMatrix K = as.Stiffness(), M = as.Mass();
  const double lag0 = LowestOfType(as, K, M, ModeType::kEdgewise);
  std::vector<double> rpm;
  for (double s : {0.0, 0.1, 0.2, 0.27, 0.35, 0.45, 0.6}) rpm.push_back(RpmOf(s * std::sqrt(lag0)));
  const CampbellResult c = CampbellSweep(as, K, M, rpm, {.num_modes = 4}, AboutZ(b, h, 0));
  ASSERT_TRUE(c.status.ok()) << c.status.message;
  ASSERT_EQ(c.frequencies_hz.rows(), 7);
  ASSERT_EQ(c.frequencies_hz.cols(), 4);
  const int last = 6;
  // At rest column 0 = flap (lower), column 1 = lag; after the crossing the flap column is higher.
  EXPECT_LT(c.frequencies_hz(0, 0), c.frequencies_hz(0, 1));
  EXPECT_GT(c.frequencies_hz(last, 0), c.frequencies_hz(last, 1));
  EXPECT_EQ(c.mode_index(last, 0), 1);  // the flap mode is now the second-lowest eigenpair
  EXPECT_EQ(c.mode_index(last, 1), 0);
  const auto type = [&](int i, int j) {
    return ClassifyMode(mesh, as.dofs().Expand(c.modal[i].modes.col(c.mode_index(i, j))), Eigen::Vector3d::UnitX(),
                        Eigen::Vector3d::UnitZ());
  };
  for (int i = 0; i <= last; ++i) {
    EXPECT_EQ(type(i, 0), ModeType::kBending) << "rpm " << rpm[i];
    EXPECT_EQ(type(i, 1), ModeType::kEdgewise) << "rpm " << rpm[i];
    // Reference: decoupled modes by symmetry, so consecutive shapes match closely (MAC > 0.99).
    EXPECT_GT(c.tracking_mac(i, 0), 0.99);
    EXPECT_GT(c.tracking_mac(i, 1), 0.99);
  }
  // The flap frequency increases monotonically with rpm (stiffening).
  for (int i = 1; i <= last; ++i) EXPECT_GT(c.frequencies_hz(i, 0), c.frequencies_hz(i - 1, 0));
}

TEST(Rotation, TrackModesGreedyPermutation) {
  Eigen::MatrixXd prev = Eigen::MatrixXd::Identity(4, 3);
  Eigen::MatrixXd cur(4, 3);
  cur.col(0) = prev.col(2);
  cur.col(1) = prev.col(0) + 0.1 * prev.col(1);
  cur.col(2) = prev.col(1);
  std::vector<double> mac;
  const std::vector<int> perm = TrackModes(prev, cur, &mac);
  EXPECT_EQ(perm, (std::vector<int>{1, 2, 0}));
  EXPECT_NEAR(mac[2], 1.0, 1e-15);
  EXPECT_NEAR(mac[0], 1.0 / 1.01, 1e-12);  // (a.b)^2 / (|a|^2 |b|^2) = 1 / 1.01
}

TEST(Rotation, BadOptionsAndFailuresAreReported) {
  const SolidMesh mesh = Bar(1.0, 0.04, 0.02, 6);
  const IsotropicMaterial mat(70e9, 0.3, 2700);
  const Assembler as(mesh, mat);
  const SparseMatrix K = as.Stiffness();
  RotationOptions o = AboutZ(0.04, 0.02, 100);
  o.axis = Eigen::Vector3d::Zero();
  EXPECT_THROW(RotatingStiffness(as, K, o), InputError);
  o.axis = Eigen::Vector3d::UnitZ();
  o.rpm = std::nan("");
  EXPECT_THROW(RotatingStiffness(as, K, o), InputError);
  o.rpm = 100;
  const Eigen::VectorXd wrong = Eigen::VectorXd::Zero(5);
  EXPECT_THROW(RotatingStiffness(as, K, o, &wrong), Error);

  // Omega far above the lowest frequency: K - Omega^2 M_P is indefinite -> status, not a crash.
  const SparseMatrix M = as.Mass();
  const double lam1 = SolveModal(K, M, {.num_modes = 1}).eigenvalues[0];
  o.rpm = RpmOf(3.0 * std::sqrt(lam1));
  const RotatingState s = RotatingStiffness(as, K, o);
  EXPECT_FALSE(s.status.ok());
  EXPECT_NE(s.status.message.find("rpm"), std::string::npos) << s.status.message;
  const CampbellResult c = CampbellSweep(as, K, M, {0.0, o.rpm}, {.num_modes = 2}, o);
  EXPECT_FALSE(c.status.ok());
  EXPECT_NE(c.status.message.find("rpm[1]"), std::string::npos) << c.status.message;
  EXPECT_TRUE(std::isfinite(c.frequencies_hz(0, 0)));
  EXPECT_TRUE(std::isnan(c.frequencies_hz(1, 0)));
}

}  // namespace
}  // namespace hf
