// Dense influence assembly (solver/bem/influence.hpp): entries equal the kernels, self terms,
// thread-count independence, and the velocity matrices A_x, B_x (docs/theory.md 1.5).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/support/body_meshes.hpp"
#include "solver/bem/closed_body.hpp"
#include "solver/bem/influence.hpp"

namespace hf {
namespace {

TEST(Influence, EntriesEqualTheKernels) {
  const PanelMesh mesh = MakeCubeSphereMesh(1.0, 5);
  const auto panels = MakePanelGeometries(mesh);
  const auto m = AssembleInfluence(panels);
  const int n = static_cast<int>(panels.size());
  ASSERT_EQ(m.dipole.rows(), n);
  ASSERT_EQ(m.source.cols(), n);
  for (int i = 0; i < n; i += 7)
    for (int j = 0; j < n; j += 3) {
      const auto r = i == j ? PanelSelfInfluence(panels[j], false)
                            : PanelInfluence(panels[j], panels[i].center, false);
      EXPECT_EQ(m.dipole(i, j), r.dipole);  // bitwise: same kernel call
      EXPECT_EQ(m.source(i, j), r.source);
    }
  // The cube-sphere panels are slightly twisted (corners on the sphere), so D_ii is the small
  // non-zero principal value; closure of the watertight bilinear surface (docs/theory.md 1.3):
  // D_ii = -2 pi - sum_{j != i} D_ij, to round-off with the exact kernels.
  const auto ex = AssembleInfluence(panels, KernelMethod::kExact);
  double worst = 0.0, largest_pv = 0.0;
  for (int i = 0; i < n; ++i) {
    const double closure = -kTwoPi - (ex.dipole.row(i).sum() - ex.dipole(i, i));
    worst = std::max(worst, std::abs(ex.dipole(i, i) - closure));
    largest_pv = std::max(largest_pv, std::abs(ex.dipole(i, i)));
  }
  std::printf("[infl] 150-panel cube-sphere: max |D_ii| %.3e, max |D_ii - closure| %.1e\n",
              largest_pv, worst);
  EXPECT_GT(largest_pv, 1e-3);  // the panels are twisted: PV != 0
  EXPECT_LT(worst, 1e-12);      // closure to round-off
  // Off-body points: no self terms.
  const std::vector<Vec3> pts = {Vec3(2, 0, 0), Vec3(0.1, 0.2, 0.3)};
  const auto off = AssembleInfluence(pts, panels);
  EXPECT_EQ(off.dipole(1, 4), PanelInfluence(panels[4], pts[1], false).dipole);
}

TEST(Influence, IndependentOfTheThreadCount) {
  const auto panels = MakePanelGeometries(MakeCubeSphereMesh(1.0, 7));
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = AssembleInfluence(panels);
  omp_set_num_threads(2);
  const auto two = AssembleInfluence(panels);
  omp_set_num_threads(saved);
  EXPECT_EQ((one.dipole - two.dipole).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((one.source - two.source).cwiseAbs().maxCoeff(), 0.0);
}

// docs/theory.md 1.5 (paper eqs. 25-27): grad phi(P) = (1/4 pi)[A phi - B sigma] at points in the fluid, with
// phi, sigma the sphere-in-a-stream solution. (a) against central differences (h = 1e-6 a) of the
// potential reconstructed from the D, S rows, phi(P) = (1/4 pi)[D(P) phi - S(P) sigma]: 1e-6;
// (b) against the exact perturbation velocity of the sphere at r = 1.5 a: discretisation error,
// bound 1 % of U at 864 panels; (c) at the control points (self terms = fluid-side limits) the
// normal component reproduces the boundary condition sigma on average.
TEST(Influence, VelocityMatricesMatchFiniteDifferencesAndTheSphere) {
  const double a = 1.0;
  const Vec3 u(1.0, 0.0, 0.0);
  const PanelMesh mesh = MakeCubeSphereMesh(a, 12);
  ClosedBodySolver solver(mesh);
  ASSERT_TRUE(solver.status().ok());
  const int n = solver.size();
  Eigen::MatrixXd sigma(n, 1), phi;
  for (int i = 0; i < n; ++i) sigma(i, 0) = -u.dot(solver.panels()[i].normal);
  ASSERT_TRUE(solver.Solve(sigma, &phi).ok());
  const Eigen::VectorXd ph = phi.col(0), sg = sigma.col(0);

  std::vector<Vec3> pts;
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 1), Vec3(-0.3, 0.8, -0.5)})
    for (double r : {1.1, 1.5, 3.0}) pts.push_back(r * a * d.normalized());
  const auto vel = AssembleVelocityInfluence(pts, solver.panels());
  const double h = 1e-6 * a;
  double worst_fd = 0.0, worst_exact = 0.0;
  for (size_t p = 0; p < pts.size(); ++p) {
    Vec3 g, fd;
    for (int k = 0; k < 3; ++k) {
      g[k] = (vel.dipole[k].row(p).dot(ph) - vel.source[k].row(p).dot(sg)) / (4.0 * kPi);
      Vec3 dp = Vec3::Zero();
      dp[k] = h;
      const Eigen::VectorXd f = solver.PotentialAt({pts[p] + dp, pts[p] - dp}, ph, sg);
      fd[k] = (f[0] - f[1]) / (2.0 * h);
    }
    worst_fd = std::max(worst_fd, (g - fd).norm() / u.norm());
    const double r = pts[p].norm();
    if (std::abs(r - 1.5 * a) < 1e-12) {
      // phi = U a^3 x / (2 r^3): grad = (U a^3 / 2)(e_x / r^3 - 3 x X / r^5)
      const Vec3& x = pts[p];
      const Vec3 exact = 0.5 * a * a * a * (u / std::pow(r, 3) - 3.0 * x.x() * x / std::pow(r, 5));
      worst_exact = std::max(worst_exact, (g - exact).norm() / u.norm());
    }
  }
  std::printf("[vel] off-body grad phi: vs FD of reconstructed phi %.2e U, vs exact (r = 1.5a) %.2e U\n",
              worst_fd, worst_exact);
  EXPECT_LT(worst_fd, 1e-6);
  EXPECT_LT(worst_exact, 1e-2);

  std::vector<int> self(n);
  for (int i = 0; i < n; ++i) self[i] = i;
  const auto on = AssembleVelocityInfluence(ControlPoints(solver.panels()), solver.panels(), self);
  double mean_err = 0.0, max_err = 0.0;
  for (int i = 0; i < n; ++i) {
    Vec3 g;
    for (int k = 0; k < 3; ++k)
      g[k] = (on.dipole[k].row(i).dot(ph) - on.source[k].row(i).dot(sg)) / (4.0 * kPi);
    const double e = std::abs(g.dot(solver.panels()[i].normal) - sg[i]);
    mean_err += e / n;
    max_err = std::max(max_err, e);
  }
  std::printf("[vel] control points: normal velocity vs sigma: mean %.2e U, max %.2e U\n", mean_err,
              max_err);
  EXPECT_LT(mean_err, 0.05);  // the on-surface BIE derivative converges slowly (docs/theory.md 2.6)
}

}  // namespace
}  // namespace hf
