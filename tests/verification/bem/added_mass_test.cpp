// docs/validation.md H4: added mass of a sphere (0.5 rho V) and of prolate spheroids (Lamb's k1 axial,
// k2 transverse, tests/data/added_mass/lamb_k_factors_prolate.csv) from the closed-body Morino
// solver, with refinement series (docs/theory.md 1.6 item 7).
//
// Sign (docs/theory.md 1.6-7, checked here): for a body translating with unit velocity along e_j,
// dphi/dn = n_j and m_ij = -rho sum_k phi_k n_i,k S_k. For the sphere phi = -(a/2) cos(theta),
// so m_11 = rho (a/2) int cos^2 dS = (2/3) pi rho a^3 = +0.5 rho V.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "tests/support/body_meshes.hpp"
#include "solver/bem/closed_body.hpp"
#include "tests/support/test_util.hpp"

namespace hf {
namespace {

Eigen::Matrix<double, 6, 6> AddedMass(const PanelMesh& mesh) {
  ClosedBodySolver solver(mesh);
  EXPECT_TRUE(solver.status().ok()) << solver.status().message;
  Eigen::Matrix<double, 6, 6> m;
  const Status st = AddedMassMatrix(solver, 1.0, Vec3::Zero(), &m);
  EXPECT_TRUE(st.ok()) << st.message;
  return m;
}

TEST(AddedMassH4, SphereIsHalfTheDisplacedMass) {
  const double a = 1.0, v = 4.0 / 3.0 * kPi * a * a * a;
  double prev = 0.0;
  for (int n : {4, 8, 12, 13}) {
    const PanelMesh mesh = MakeCubeSphereMesh(a, n);
    const auto m = AddedMass(mesh);
    const double k = m.block<3, 3>(0, 0).diagonal().mean() / v;
    const double asym = (m - m.transpose()).cwiseAbs().maxCoeff() / m(0, 0);
    const double offdiag = (m.block<3, 3>(0, 0) - m.block<3, 3>(0, 0).diagonal().asDiagonal().toDenseMatrix()).cwiseAbs().maxCoeff() / m(0, 0);
    std::printf("[H4] sphere %5d panels: m/(rho V) = %.5f (xx %.5f yy %.5f zz %.5f), "
                "offdiag %.1e, asym %.1e, rot %.1e\n",
                static_cast<int>(mesh.panels.size()), k, m(0, 0) / v, m(1, 1) / v, m(2, 2) / v,
                offdiag, asym, m.block<3, 3>(3, 3).cwiseAbs().maxCoeff() / (m(0, 0) * a * a));
    EXPECT_GT(k, prev);  // converges monotonically from below (docs/theory.md 1.6: 0.4857/0.4962/0.4982)
    prev = k;
    if (n == 4) {
      EXPECT_NEAR(k, 0.4857, 1e-3);  // docs/theory.md 1.6-7, 96 panels
    }
    if (n == 8) {
      EXPECT_NEAR(k, 0.4962, 1e-3);  // docs/theory.md 1.6-7, 384 panels
    }
    if (n == 12) {
      EXPECT_NEAR(k, 0.4982, 1e-3);  // docs/theory.md 1.6-7, 864 panels
    }
    if (n == 13) {
      EXPECT_NEAR(k, 0.5, 0.005);  // H4: within 1 % (asserted 1 % of 0.5) at 1014 panels
    }
  }
}

struct LambRow {
  double l_over_d, k1, k2, kp;
};

LambRow LambFactors(double l_over_d) {
  const auto t = test::ReadCsv(test::TestData("added_mass/lamb_k_factors_prolate.csv"));
  const auto ld = t.Numbers("L_over_D"), k1 = t.Numbers("k1_formula"), k2 = t.Numbers("k2_formula"),
             kp = t.Numbers("kprime_formula");
  for (size_t i = 0; i < ld.size(); ++i)
    if (std::abs(ld[i] - l_over_d) < 1e-9) return {ld[i], k1[i], k2[i], kp[i]};
  ADD_FAILURE() << "no row L/D = " << l_over_d;
  return {l_over_d, 0, 0, 0};
}

struct Coefficients {
  int panels;
  double k1, k2, kp;  // axial, transverse, rotational (about y/z through the centre)
};

Coefficients Spheroid(const PanelMesh& mesh, double a, double b) {
  const double mass = 4.0 / 3.0 * kPi * a * b * b, iy = mass * (a * a + b * b) / 5.0;
  const auto m = AddedMass(mesh);
  return {static_cast<int>(mesh.panels.size()), m(0, 0) / mass, 0.5 * (m(1, 1) + m(2, 2)) / mass,
          0.5 * (m(4, 4) + m(5, 5)) / iy};
}

// Prolate spheroids (axis x, semi-axes a > b): m11 = k1 m, m22 = m33 = k2 m, m = rho 4/3 pi a b^2;
// m55 = m66 = k' I_y, I_y = m (a^2 + b^2)/5. Reference: the *_formula columns of the CSV (Lamb via
// imlay61.m; they agree with the tabulated k1, k2 to <= 0.0023).
// Meshes: the stretched equiangular cube-sphere (the H4 gate, within 1 % at 1014 panels) and, for
// comparison, the latitude-longitude grid with collapsed poles (its pole triangles make k1 converge
// more slowly: about -1 % at 1024 panels).
TEST(AddedMassH4, ProlateSpheroidsMatchLamb) {
  for (double ld : {2.0, 4.0}) {
    const LambRow ref = LambFactors(ld);
    const double b = 0.5, a = ld * b;
    std::vector<Coefficients> cube;
    for (int n : {8, 13, 16}) cube.push_back(Spheroid(MakeEllipsoidCubeMesh(a, b, b, n), a, b));
    for (const auto& c : cube)
      std::printf("[H4] L/D %.0f cube    %4d panels: k1 %.5f (Lamb %.5f, %+.2f %%)  k2 %.5f "
                  "(Lamb %.5f, %+.2f %%)  k' %.4f (Lamb %.4f, %+.2f %%)\n",
                  ld, c.panels, c.k1, ref.k1, 100 * (c.k1 / ref.k1 - 1), c.k2, ref.k2,
                  100 * (c.k2 / ref.k2 - 1), c.kp, ref.kp, 100 * (c.kp / ref.kp - 1));
    const auto& c1014 = cube[1];
    EXPECT_NEAR(c1014.k1 / ref.k1, 1.0, 0.01) << "k1, L/D " << ld;  // H4: 1 % at ~1000 panels
    EXPECT_NEAR(c1014.k2 / ref.k2, 1.0, 0.01) << "k2, L/D " << ld;  // H4: 1 % at ~1000 panels
    // Rotational k' (beyond H4): measured -0.85 % (L/D 2) and -0.8 % (L/D 4) at 1014 panels.
    EXPECT_NEAR(c1014.kp / ref.kp, 1.0, 0.02) << "k', L/D " << ld;
    for (size_t k = 1; k < cube.size(); ++k) {  // monotone convergence from below
      EXPECT_GT(cube[k].k1, cube[k - 1].k1);
      EXPECT_GT(cube[k].k2, cube[k - 1].k2);
      EXPECT_LT(cube[k].k1, ref.k1);
      EXPECT_LT(cube[k].k2, ref.k2);
    }
    // Observed order of the k1, k2 errors between 384 and 1536 panels (h ratio 2): about 2.
    const double o1 = std::log((ref.k1 - cube[0].k1) / (ref.k1 - cube[2].k1)) / std::log(2.0);
    const double o2 = std::log((ref.k2 - cube[0].k2) / (ref.k2 - cube[2].k2)) / std::log(2.0);
    std::printf("[H4] L/D %.0f cube: observed order k1 %.2f, k2 %.2f\n", ld, o1, o2);
    EXPECT_GT(o1, 1.5);
    EXPECT_GT(o2, 1.5);
    std::vector<Coefficients> ll;
    for (int n : {16, 24, 32}) ll.push_back(Spheroid(MakeSpheroidMesh(a, b, n, n), a, b));
    for (const auto& c : ll)
      std::printf("[H4] L/D %.0f latlong %4d panels: k1 %.5f (%+.2f %%)  k2 %.5f (%+.2f %%)  k' %.4f\n",
                  ld, c.panels, c.k1, 100 * (c.k1 / ref.k1 - 1), c.k2, 100 * (c.k2 / ref.k2 - 1),
                  c.kp);
    EXPECT_NEAR(ll[2].k1 / ref.k1, 1.0, 0.015) << "lat-long k1, L/D " << ld;  // measured ~1 %
    EXPECT_NEAR(ll[2].k2 / ref.k2, 1.0, 0.01) << "lat-long k2, L/D " << ld;
    for (size_t k = 1; k < ll.size(); ++k) EXPECT_GT(ll[k].k1, ll[k - 1].k1);
  }
}

// Bad input and numerical failure come back as a Status, never as NaN or an exception.
TEST(ClosedBodySolverStatus, BadInputIsReported) {
  PanelMesh mesh = MakeCubeSphereMesh(1.0, 2);
  mesh.nodes[mesh.panels[3].nodes[2]] = mesh.nodes[mesh.panels[3].nodes[0]];  // collapse a diagonal
  mesh.nodes[mesh.panels[3].nodes[3]] = mesh.nodes[mesh.panels[3].nodes[1]];
  ClosedBodySolver zero_area(mesh);
  EXPECT_EQ(zero_area.status().code, StatusCode::kInvalidInput) << zero_area.status().message;
  Eigen::MatrixXd phi;
  EXPECT_FALSE(zero_area.Solve(Eigen::MatrixXd::Zero(24, 1), &phi).ok());

  PanelMesh nan_mesh = MakeCubeSphereMesh(1.0, 2);
  nan_mesh.nodes[0].x() = std::nan("");
  EXPECT_EQ(ClosedBodySolver(nan_mesh).status().code, StatusCode::kInvalidInput);

  ClosedBodySolver good(MakeCubeSphereMesh(1.0, 2));
  ASSERT_TRUE(good.status().ok());
  Eigen::MatrixXd sigma = Eigen::MatrixXd::Zero(good.size(), 1);
  sigma(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(good.Solve(sigma, &phi).code, StatusCode::kInvalidInput);
  Eigen::Matrix<double, 6, 6> m;
  EXPECT_EQ(AddedMassMatrix(zero_area, 1000.0, Vec3::Zero(), &m).code, StatusCode::kInvalidInput);
}

}  // namespace
}  // namespace hf
