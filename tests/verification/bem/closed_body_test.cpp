// docs/validation.md H2 (closed-body solid angles) and H3 (sphere in a uniform stream) for the Morino
// closed-body solver (solver/bem/closed_body.hpp) on cube-sphere meshes (docs/theory.md 1.6
// items 5 and 6).
//
// Sign convention of H3 (derived, docs/theory.md 0): the body is at rest in a uniform stream
// U; the perturbation potential phi satisfies dphi/dn = -U.n on the body (n into the fluid, i.e.
// outward), and the exact solution is phi = U a^3 cos(theta) / (2 r^2), i.e. on the surface
// phi = +(U a / 2) cos(theta) with cos(theta) = (x . U) / (|x| |U|). The total velocity on the
// surface is U + grad_s phi (tangential), of magnitude 1.5 U sin(theta); C_p = 1 - |q|^2/U^2 =
// 1 - (9/4) sin^2(theta).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/support/body_meshes.hpp"
#include "solver/bem/closed_body.hpp"
#include "solver/bem/influence.hpp"

namespace hf {
namespace {

// H2: sum_j D_j(P) = -4 pi inside (the closed surface subtends the full sphere, seen against the
// outward normals) and 0 outside, to round-off with the exact kernels (docs/theory.md 1.6 item 5:
// -12.566370614359 and 1e-16). With the automatic kernel (far-field expansions beyond 3 d) the
// sums carry the expansion error instead (bound 2e-3, see below).
TEST(ClosedBodyH2, DipoleSumIsMinusFourPiInsideAndZeroOutside) {
  const PanelMesh mesh = MakeCubeSphereMesh(1.0, 12);  // 864 panels
  const auto panels = MakePanelGeometries(mesh);
  const std::vector<Vec3> inside = {Vec3(0, 0, 0), Vec3(0.3, -0.2, 0.5), Vec3(-0.8, 0.1, 0.2)};
  const std::vector<Vec3> outside = {Vec3(1.5, 0, 0), Vec3(0.9, 0.9, 0.9), Vec3(-3, 4, 1)};
  for (KernelMethod m : {KernelMethod::kExact, KernelMethod::kAuto}) {
    // kAuto: measured 2.1e-4 inside and 1.2e-3 outside at 864 panels. The point-dipole error
    // beyond 8 d (1.2e-3 A/R^2 at 10 d, docs/theory.md 1.4) is systematic in sign (the dropped
    // second-moment term), so it accumulates over the far panels instead of averaging out.
    const double tol = m == KernelMethod::kExact ? 1e-12 : 2e-3;
    const auto in = AssembleInfluence(inside, panels, {}, m);
    const auto out = AssembleInfluence(outside, panels, {}, m);
    for (int i = 0; i < 3; ++i) {
      const double s_in = in.dipole.row(i).sum(), s_out = out.dipole.row(i).sum();
      EXPECT_NEAR(s_in, -4.0 * kPi, tol) << "inside point " << i;  // -12.566370614359
      EXPECT_NEAR(s_out, 0.0, tol) << "outside point " << i;
      if (i == 0)
        std::printf("[H2] method %d: sum D inside %.15f (err %.1e), outside %.1e\n",
                    static_cast<int>(m), s_in, s_in + 4.0 * kPi, s_out);
    }
  }
}

// H2: at the control points sum_{j != i} D_ij -> -2 pi (the own panel supplies +2 pi from the
// fluid side). docs/theory.md 1.6 item 5: mean -6.2890 at 864 cube-sphere panels; it tends to
// -2 pi = -6.2832 under refinement (the control points lie inside the polyhedron, by O(h^2)).
TEST(ClosedBodyH2, RowSumsAtControlPointsTendToMinusTwoPi) {
  double prev_dev = 1e9;
  for (int n : {4, 8, 12}) {
    const PanelMesh mesh = MakeCubeSphereMesh(1.0, n);
    const auto m = AssembleInfluence(MakePanelGeometries(mesh), KernelMethod::kExact);
    const Eigen::VectorXd off = m.dipole.rowwise().sum() - m.dipole.diagonal();
    const double mean = off.mean();
    const double dev = std::abs(mean + kTwoPi);
    // With the own panel's principal value (the cube-sphere panels are twisted) the full row sum
    // closes to -2 pi to round-off: the self term is consistent with the watertight surface.
    const Eigen::VectorXd full = m.dipole.rowwise().sum();
    const double closure = (full.array() + kTwoPi).abs().maxCoeff();
    std::printf("[H2] %4d panels: mean sum_{j!=i} D_ij = %.5f (min %.5f, max %.5f); "
                "max |sum_j D_ij + 2 pi| = %.1e\n",
                static_cast<int>(mesh.panels.size()), mean, off.minCoeff(), off.maxCoeff(), closure);
    EXPECT_LT(closure, 1e-11);
    EXPECT_LT(dev, prev_dev);  // converges monotonically to -2 pi
    prev_dev = dev;
    if (n == 12) {
      EXPECT_NEAR(mean, -6.2890, 2e-4);  // docs/theory.md 1.6-5 (equiangular cube-sphere)
    }
  }
}

struct SphereErrors {
  int panels;
  double h;          // sqrt(4 pi / N): mean panel size on the unit sphere
  double phi_max;    // max |phi - (U a/2) cos(theta)| / (U a)
  double speed_max;  // max ||q| - 1.5 U sin(theta)| / U
  double cp_max;     // max |C_p - (1 - 9/4 sin^2 theta)|
};

SphereErrors SolveSphere(int n, KernelMethod method = KernelMethod::kAuto) {
  const double a = 1.0;
  const Vec3 u = Vec3(1.0, 0.4, -0.3);  // generic direction, |U| != 1
  const double um = u.norm();
  const PanelMesh mesh = MakeCubeSphereMesh(a, n);
  ClosedBodySolver solver(mesh, method);
  EXPECT_TRUE(solver.status().ok()) << solver.status().message;
  const int np = solver.size();
  Eigen::MatrixXd sigma(np, 1);
  for (int i = 0; i < np; ++i) sigma(i, 0) = -u.dot(solver.panels()[i].normal);  // dphi/dn = -U.n
  Eigen::MatrixXd phi;
  const Status st = solver.Solve(sigma, &phi);
  EXPECT_TRUE(st.ok()) << st.message;
  const std::vector<Vec3> grad = SurfaceGradient(mesh, phi.col(0));
  SphereErrors e{np, std::sqrt(4.0 * kPi / np), 0.0, 0.0, 0.0};
  for (int i = 0; i < np; ++i) {
    const Vec3& c = solver.panels()[i].center;
    const Vec3& nn = solver.panels()[i].normal;
    const double cos_t = c.dot(u) / (c.norm() * um);
    const double sin2 = 1.0 - cos_t * cos_t;
    e.phi_max = std::max(e.phi_max, std::abs(phi(i, 0) - 0.5 * um * a * cos_t) / (um * a));
    const Vec3 q = (u - u.dot(nn) * nn) + grad[i];  // tangential total velocity
    e.speed_max = std::max(e.speed_max, std::abs(q.norm() - 1.5 * um * std::sqrt(sin2)) / um);
    const double cp = 1.0 - q.squaredNorm() / (um * um);
    e.cp_max = std::max(e.cp_max, std::abs(cp - (1.0 - 2.25 * sin2)));
  }
  return e;
}

// H3: sphere in a uniform stream, refinement 96 / 384 / 864 / 1536 panels. docs/theory.md 1.6 item 6
// quotes max phi errors 6.7e-3, 2.0e-3, 1.3e-3 (x U a) for 96 / 384 / 864 panels.
TEST(ClosedBodyH3, SphereInUniformStreamConverges) {
  std::vector<SphereErrors> runs;
  for (int n : {4, 8, 12, 16}) runs.push_back(SolveSphere(n));

  for (size_t k = 0; k < runs.size(); ++k) {
    const auto& r = runs[k];
    std::printf("[H3] %5d panels h %.4f: max|phi err| %.3e  max|speed err| %.3e  max|Cp err| %.3e",
                r.panels, r.h, r.phi_max, r.speed_max, r.cp_max);
    if (k > 0) {
      const auto& p = runs[k - 1];
      const double lh = std::log(p.h / r.h);
      std::printf("  orders %.2f %.2f %.2f", std::log(p.phi_max / r.phi_max) / lh,
                  std::log(p.speed_max / r.speed_max) / lh, std::log(p.cp_max / r.cp_max) / lh);
    }
    std::printf("\n");
  }
  // docs/theory.md 1.6 values (x 1.1): 6.7e-3 at 96 panels, 1.3e-3 at 864 (measured 6.65e-3, 8.6e-4).
  EXPECT_LT(runs[0].phi_max, 6.7e-3 * 1.1);
  EXPECT_LT(runs[2].phi_max, 1.3e-3 * 1.1);
  // Expected rate: second order in h for phi at the control points of constant-strength panels,
  // and for the surface speed from the quadratic least-squares gradient; measured 1.7-1.9.
  // Gate: observed order >= 1.5 between successive meshes.
  for (size_t k = 1; k < runs.size(); ++k) {
    const double lh = std::log(runs[k - 1].h / runs[k].h);
    EXPECT_GT(std::log(runs[k - 1].phi_max / runs[k].phi_max) / lh, 1.5) << runs[k].panels;
    EXPECT_GT(std::log(runs[k - 1].speed_max / runs[k].speed_max) / lh, 1.5) << runs[k].panels;
    EXPECT_GT(std::log(runs[k - 1].cp_max / runs[k].cp_max) / lh, 1.5) << runs[k].panels;
  }
  // ~1000 panels: speed within 0.6 % of U and C_p within 0.015 (measured at 864 panels).
  EXPECT_LT(runs[2].speed_max, 6e-3);
  EXPECT_LT(runs[2].cp_max, 1.5e-2);
}

// The far-field expansions of the automatic kernel change the sphere potential by much less than
// the discretisation error: max |phi_auto - phi_exact| at 864 panels, bound 1e-4 U a (the
// discretisation error there is 8.6e-4 U a).
TEST(ClosedBodyH3, FarFieldExpansionsBarelyChangeTheSolution) {
  const PanelMesh mesh = MakeCubeSphereMesh(1.0, 12);
  ClosedBodySolver exact(mesh, KernelMethod::kExact), automatic(mesh, KernelMethod::kAuto);
  Eigen::MatrixXd sigma(exact.size(), 1), phi_e, phi_a;
  for (int i = 0; i < exact.size(); ++i) sigma(i, 0) = -exact.panels()[i].normal.x();
  ASSERT_TRUE(exact.Solve(sigma, &phi_e).ok());
  ASSERT_TRUE(automatic.Solve(sigma, &phi_a).ok());
  const double diff = (phi_e - phi_a).cwiseAbs().maxCoeff();
  std::printf("[H3] 864 panels: max |phi_auto - phi_exact| = %.2e U a\n", diff);
  EXPECT_LT(diff, 1e-4);
}

}  // namespace
}  // namespace hf
