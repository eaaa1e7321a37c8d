// Element kernels: rigid-body and spurious modes, consistent mass, loads, material validation.
#include "solver/fem/element.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <random>

#include "parametrization/core/error.hpp"
#include "solver/fem/material.hpp"

namespace hf {
namespace {

// A single distorted element: corners of [0,2]x[0,1.5]x[0,1] moved at random by up to 0.1,
// mid-edge nodes at the edge midpoints (straight edges).
Eigen::MatrixX3d DistortedElement(Formulation f, unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  const bool hex = IsHex(f);
  const Eigen::MatrixXd& nat = hex ? Hex20NodeCoords() : Wedge15NodeCoords();
  const int n = NodeCount(f), nc = hex ? 8 : 6;
  Eigen::MatrixX3d X(n, 3);
  auto place = [&](const Eigen::Vector3d& xi) {
    return hex ? Eigen::Vector3d(1.0 + xi[0], 0.75 * (1.0 + xi[1]), 0.5 * (1.0 + xi[2]))
               : Eigen::Vector3d(2.0 * xi[0] + 0.3 * xi[1], 1.5 * xi[1], 0.5 * (1.0 + xi[2]));
  };
  for (int a = 0; a < nc; ++a) X.row(a) = (place(nat.row(a).transpose()) + Eigen::Vector3d(u(rng), u(rng), u(rng))).transpose();
  // Mid-edge nodes: midpoint of the two corners of the edge (found from natural coordinates).
  for (int a = nc; a < n; ++a) {
    const Eigen::Vector3d xa = nat.row(a).transpose();
    int c1 = -1, c2 = -1;
    for (int i = 0; i < nc && c2 < 0; ++i)
      for (int j = i + 1; j < nc; ++j)
        if ((0.5 * (nat.row(i) + nat.row(j)).transpose() - xa).norm() < 1e-12) {
          c1 = i;
          c2 = j;
          break;
        }
    X.row(a) = 0.5 * (X.row(c1) + X.row(c2));
  }
  return X;
}

int CountSmallEigenvalues(const Eigen::MatrixXd& K, double rel_tol) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K);
  const double kmax = es.eigenvalues().cwiseAbs().maxCoeff();
  int count = 0;
  for (int i = 0; i < es.eigenvalues().size(); ++i) count += std::abs(es.eigenvalues()[i]) < rel_tol * kmax;
  return count;
}

const IsotropicMaterial kSteel(210e9, 0.3, 7850.0);

TEST(Material, IsotropicMatrixAndValidation) {
  const IsotropicMaterial m(200e9, 0.25, 8000.0);
  const Matrix6d D = m.Elasticity();
  // Reference: lambda + 2 mu = E (1 - nu) / ((1 + nu)(1 - 2 nu)) = 240 GPa; mu = 80 GPa.
  EXPECT_NEAR(D(0, 0), 240e9, 1e-3);
  EXPECT_NEAR(D(0, 1), 80e9, 1e-3);
  EXPECT_NEAR(D(3, 3), 80e9, 1e-3);
  EXPECT_NEAR(m.ShearModulus(), 80e9, 1e-3);
  // Uniaxial stress check: D^-1 [1 0 0 0 0 0] gives eps_xx = 1/E, eps_yy = -nu/E.
  const Vector6d eps = D.inverse() * Vector6d::Unit(0);
  EXPECT_NEAR(eps[0] * 200e9, 1.0, 1e-12);
  EXPECT_NEAR(eps[1] * 200e9, -0.25, 1e-12);
  auto key_of = [](auto&& make) {
    try {
      make();
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("no throw");
  };
  EXPECT_EQ(key_of([] { IsotropicMaterial(0.0, 0.3, 1.0); }), "youngs_modulus");
  EXPECT_EQ(key_of([] { IsotropicMaterial(1.0, 0.5, 1.0); }), "poisson_ratio");
  EXPECT_EQ(key_of([] { IsotropicMaterial(1.0, -1.0, 1.0); }), "poisson_ratio");
  EXPECT_EQ(key_of([] { IsotropicMaterial(1.0, 0.3, -2.0); }), "density");
  try {
    IsotropicMaterial(1.0, 0.7, 1.0);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("-1 < nu < 0.5"), std::string::npos) << e.what();
  }
}

TEST(Element, RigidBodyModesOnly) {
  // Reference: docs/theory.md 5.2/5.3 -- C3D20, C3D15, C3D8, C3D8I, C3D6 have exactly 6 zero
  // eigenvalues (rigid body); C3D20R single element has 6 + 6 spurious = 12.
  const std::pair<Formulation, int> cases[] = {{Formulation::kHex20, 6},  {Formulation::kWedge15, 6},
                                               {Formulation::kHex8, 6},   {Formulation::kHex8I, 6},
                                               {Formulation::kWedge6, 6}, {Formulation::kHex20R, 12}};
  for (const auto& [f, zeros] : cases) {
    const Eigen::MatrixXd K = ElementStiffness(f, DistortedElement(f), kSteel);
    EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm()) << Name(f);
    // Zero = |lambda| < 1e-9 lambda_max (rigid modes are ~1e-16, the smallest physical ~1e-2).
    EXPECT_EQ(CountSmallEigenvalues(K, 1e-9), zeros) << Name(f);
    // Rigid translations and rotations produce no force (to round-off).
    const Eigen::MatrixX3d X = DistortedElement(f);
    for (int d = 0; d < 3; ++d) {
      Eigen::VectorXd t = Eigen::VectorXd::Zero(K.rows()), r(K.rows());
      for (int a = 0; a < X.rows(); ++a) {
        t[3 * a + d] = 1.0;
        r.segment<3>(3 * a) = Eigen::Vector3d::Unit(d).cross(X.row(a).transpose());
      }
      EXPECT_LT((K * t).norm(), 1e-12 * K.norm()) << Name(f);
      EXPECT_LT((K * r).norm(), 1e-12 * K.norm()) << Name(f);
    }
  }
}

TEST(Element, ConsistentMassPositiveDefiniteAndTotal) {
  for (Formulation f : {Formulation::kHex20, Formulation::kHex20R, Formulation::kWedge15, Formulation::kHex8,
                        Formulation::kWedge6}) {
    const Eigen::MatrixX3d X = DistortedElement(f);
    const Eigen::MatrixXd M = ElementMass(f, X, kSteel);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
    // Reference: positive definite (docs/theory.md 5.1, 5.3: 3x3x3 resp. 6-point x 3 rule).
    EXPECT_GT(es.eigenvalues().minCoeff(), 1e-8 * es.eigenvalues().maxCoeff()) << Name(f);
    const double mass = kSteel.Density() * ElementVolume(f, X);
    for (int d = 0; d < 3; ++d) {
      Eigen::VectorXd t = Eigen::VectorXd::Zero(M.rows());
      for (int a = 0; a < X.rows(); ++a) t[3 * a + d] = 1.0;
      // Reference: t_d^T M t_d = rho V per direction (exact, round-off).
      EXPECT_NEAR(t.dot(M * t), mass, 1e-12 * mass) << Name(f);
    }
  }
  // Box volume check: undistorted 2 x 1.5 x 1 brick.
  Eigen::MatrixX3d X(20, 3);
  for (int a = 0; a < 20; ++a)
    X.row(a) = Eigen::Vector3d(1 + Hex20NodeCoords()(a, 0), 0.75 * (1 + Hex20NodeCoords()(a, 1)),
                               0.5 * (1 + Hex20NodeCoords()(a, 2))).transpose();
  EXPECT_NEAR(ElementVolume(Formulation::kHex20, X), 3.0, 1e-14);  // Reference: 2 * 1.5 * 1.
}

// The pitfall of docs/theory.md 5.1 / 12.5: a 2x2x2 mass is rank 24 of 60, a 9-point wedge mass
// rank 27 of 45. Our mass must not use them: it is full rank, and differs from the 2x2x2 result.
TEST(Element, MassDoesNotUseReducedRule) {
  auto rank_with = [](Formulation f, const std::vector<QuadPoint>& rule) {
    const Eigen::MatrixX3d X = DistortedElement(f);
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(NodeCount(f), NodeCount(f));
    for (const QuadPoint& q : rule) {
      const PointGeometry g = EvaluateGeometry(f, X, q.xi);
      m += q.w * g.det_j * g.N * g.N.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(m);
    int rank = 0;
    for (int i = 0; i < m.rows(); ++i) rank += es.eigenvalues()[i] > 1e-10 * es.eigenvalues().maxCoeff();
    return 3 * rank;
  };
  EXPECT_EQ(rank_with(Formulation::kHex20, HexGauss(2)), 24);        // Reference: 24/60 (docs/theory.md 5.1)
  EXPECT_EQ(rank_with(Formulation::kHex20, MassRule(Formulation::kHex20R)), 60);  // ours: full
  EXPECT_EQ(rank_with(Formulation::kWedge15, WedgeRule(3, 3)), 27);  // Reference: 27/45 (docs/theory.md 5.3)
  EXPECT_EQ(rank_with(Formulation::kWedge15, MassRule(Formulation::kWedge15)), 45);
  EXPECT_EQ(MassRule(Formulation::kHex20R).size(), 27u);
  EXPECT_EQ(MassRule(Formulation::kWedge15).size(), 18u);
  EXPECT_EQ(StiffnessRule(Formulation::kHex20R).size(), 8u);
  EXPECT_EQ(StiffnessRule(Formulation::kWedge15).size(), 9u);
}

TEST(Element, PressureLoadTotalsAndFaces) {
  for (Formulation f : {Formulation::kHex20, Formulation::kWedge15, Formulation::kHex8, Formulation::kWedge6}) {
    const Eigen::MatrixX3d X = DistortedElement(f);
    Eigen::Vector3d total_all = Eigen::Vector3d::Zero();
    for (int face = 0; face < FaceCount(f); ++face) {
      const std::vector<int> nodes = FaceNodes(f, face);
      const bool tri = !IsHex(f) && face < 2;
      const int expect = NodeCount(f) == 20 ? 8 : NodeCount(f) == 15 ? (tri ? 6 : 8) : NodeCount(f) == 8 ? 4 : (tri ? 3 : 4);
      EXPECT_EQ(static_cast<int>(nodes.size()), expect) << Name(f) << " face " << face;
      const Eigen::VectorXd fe = ElementPressureLoad(f, X, face, [](const Eigen::Vector3d&) { return 2.0; });
      Eigen::Vector3d total = Eigen::Vector3d::Zero();
      for (int a = 0; a < NodeCount(f); ++a) total += fe.segment<3>(3 * a);
      total_all += total;
      // Normal points out: force -p n A has negative component along (face centre - element centre).
      Eigen::Vector3d fc = Eigen::Vector3d::Zero();
      for (int a : nodes) fc += X.row(a).transpose();
      fc /= nodes.size();
      const Eigen::Vector3d ec = X.colwise().mean().transpose();
      EXPECT_LT(total.dot(fc - ec), 0.0) << Name(f) << " face " << face;
      // Reference: |F| = p A for a (nearly) flat face: |F| <= p A with equality when flat.
      EXPECT_LE(total.norm(), 2.0 * FaceArea(f, X, face) * (1 + 1e-12));
    }
    // Reference: uniform pressure on a closed surface has zero resultant (round-off).
    EXPECT_LT(total_all.norm(), 1e-12) << Name(f);
  }
}

TEST(Element, FaceLoadOfLinearPressureOnFlatFace) {
  // Unit cube Hex20, face S2 (z = 1), p = x: resultant -z * int x dA = -0.5, moment about y:
  // int x * p dA = 1/3 (exact for the 3x3 rule).
  Eigen::MatrixX3d X(20, 3);
  for (int a = 0; a < 20; ++a) X.row(a) = 0.5 * (Hex20NodeCoords().row(a).array() + 1.0);
  const Eigen::VectorXd fe = ElementPressureLoad(Formulation::kHex20, X, 1, [](const Eigen::Vector3d& x) { return x[0]; });
  double fz = 0, mx = 0;
  for (int a = 0; a < 20; ++a) {
    fz += fe[3 * a + 2];
    mx += X(a, 0) * fe[3 * a + 2];
  }
  EXPECT_NEAR(fz, -0.5, 1e-14);        // Reference: -int_0^1 x dx = -1/2
  EXPECT_NEAR(mx, -1.0 / 3.0, 1e-14);  // Reference: -int x^2 dx = -1/3
  // Serendipity face: uniform pressure gives corner loads -1/12 and mid-edge +1/3 of p A (opposite signs).
  const Eigen::VectorXd fu = ElementPressureLoad(Formulation::kHex20, X, 1, [](const Eigen::Vector3d&) { return 1.0; });
  EXPECT_NEAR(fu[3 * 4 + 2], 1.0 / 12.0, 1e-14);  // Reference: corner node 5: +pA/12 (Zienkiewicz)
  EXPECT_NEAR(fu[3 * 12 + 2], -1.0 / 3.0, 1e-14); // Reference: mid-edge node 13: -pA/3
}

TEST(Element, CentrifugalLoadAndProjectedMass) {
  const Formulation f = Formulation::kHex20;
  const Eigen::MatrixX3d X = DistortedElement(f);
  const Eigen::Vector3d e = Eigen::Vector3d::UnitX();
  const double omega = 10.0;
  const Eigen::VectorXd fc = ElementCentrifugalLoad(f, X, kSteel, omega, e, Eigen::Vector3d::Zero());
  // Reference: resultant = rho Omega^2 int P x dV = Omega^2 P M_e X (consistency with M_P: since
  // X is interpolated exactly, f_c = Omega^2 M_P x_nodes).
  Eigen::VectorXd xn(60);
  for (int a = 0; a < 20; ++a) xn.segment<3>(3 * a) = X.row(a).transpose();
  const Eigen::MatrixXd MP = ElementProjectedMass(f, X, kSteel, e);
  EXPECT_LT((fc - omega * omega * MP * xn).norm(), 1e-10 * fc.norm());
  for (int a = 0; a < 20; ++a) EXPECT_EQ(fc[3 * a], 0.0);  // no axial component
  // Body load: total = b V.
  const Eigen::VectorXd fb = ElementBodyLoad(f, X, Eigen::Vector3d(0, 0, -9.81 * 7850));
  double fz = 0;
  for (int a = 0; a < 20; ++a) fz += fb[3 * a + 2];
  EXPECT_NEAR(fz, -9.81 * 7850 * ElementVolume(f, X), 1e-9 * 9.81 * 7850);
}

TEST(Element, GeometricStiffnessOfUniformTension) {
  // Uniform sigma_xx = s: K_sigma u for u = linear field in x (u_y = x) gives energy u^T K_s u =
  // s int (du_y/dx)^2 dV = s V.
  const Formulation f = Formulation::kHex20;
  const Eigen::MatrixX3d X = DistortedElement(f);
  Vector6d s = Vector6d::Zero();
  s[0] = 5.0;
  const Eigen::MatrixXd Ks = ElementGeometricStiffness(f, X, std::vector<Vector6d>(StiffnessRule(f).size(), s));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(60);
  for (int a = 0; a < 20; ++a) u[3 * a + 1] = X(a, 0);
  EXPECT_NEAR(u.dot(Ks * u), 5.0 * ElementVolume(f, X), 1e-12);  // Reference: s V (exact)
  EXPECT_LT((Ks - Ks.transpose()).norm(), 1e-14 * Ks.norm());
}

TEST(Element, Hex8IncompatibleRepresentsPureBendingExactly) {
  // A rectangular C3D8I brick reproduces pure bending exactly (Wilson-Taylor); C3D8 locks.
  // Beam 2 x 1 x 1 (x along length), moment M about y: sigma_xx = E kappa (z - 0.5), nu = 0.
  const IsotropicMaterial mat(1.0, 0.0, 1.0);
  Eigen::MatrixX3d X(8, 3);
  for (int a = 0; a < 8; ++a)
    X.row(a) = Eigen::Vector3d(1 + Hex20NodeCoords()(a, 0), 0.5 * (1 + Hex20NodeCoords()(a, 1)),
                               0.5 * (1 + Hex20NodeCoords()(a, 2))).transpose();
  // Exact bending displacement field: u_x = kappa x (z - 1/2); u_z = -kappa x^2 / 2 at corners.
  const double kappa = 1e-3;
  Eigen::VectorXd u(24);
  for (int a = 0; a < 8; ++a) {
    const double x = X(a, 0), z = X(a, 2);
    u.segment<3>(3 * a) << kappa * x * (z - 0.5), 0.0, -kappa * x * x / 2;
  }
  // Energy of the exact solution: 1/2 E I kappa^2 L with I = 1/12 (b = h = 1), L = 2.
  const double exact = 0.5 * (1.0 / 12.0) * kappa * kappa * 2.0;
  const double e8i = 0.5 * u.dot(ElementStiffness(Formulation::kHex8I, X, mat) * u);
  const double e8 = 0.5 * u.dot(ElementStiffness(Formulation::kHex8, X, mat) * u);
  EXPECT_NEAR(e8i / exact, 1.0, 1e-10);  // Reference: exact (incompatible modes absorb the shear)
  EXPECT_GT(e8 / exact, 1.5);            // C3D8 parasitic shear: energy ratio 1 + (L/h)^-2 ... >> 1
  const auto s = ElementStresses(Formulation::kHex8I, X, mat, u, StressPoints(Formulation::kHex8I));
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double z = 0.5 * (1 + StressPoints(Formulation::kHex8I)[k][2]);
    EXPECT_NEAR(s[k][0], kappa * (z - 0.5), 1e-12);  // Reference: sigma_xx = E kappa (z - h/2)
    EXPECT_NEAR(s[k][5], 0.0, 1e-12);                // no parasitic shear
  }
}

}  // namespace
}  // namespace hf
