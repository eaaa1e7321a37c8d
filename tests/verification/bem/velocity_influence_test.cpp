// Folded key-blade velocity-influence matrices A_xi, B_xi, W_xi (velocity_influence.hpp;
// docs/theory.md 1.5, 7.1; paper eqs. 25-27): (a) off-surface consistency with central differences of the
// folded discrete potential, (b) on-surface values on DTMB 4119 (normal component vs sigma,
// tangential vs the grid-line surface velocity of surface_velocity.hpp), (c) Z = 1 folding vs the
// closed-body AssembleVelocityInfluence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/influence.hpp"
#include "solver/bem/steady_solver.hpp"
#include "solver/bem/velocity_influence.hpp"
#include "tests/support/blade_fixtures.hpp"
#include "tests/support/dtmb4119_panels.hpp"
#include "tests/support/dtmb4119_mesh.hpp"

namespace hf {
namespace {

PanelMesh Mesh4119(int nc, int mr, int blades = 3, double revolutions = 3.0) {
  return test::Dtmb4119Mesh(nc, mr, false, revolutions, blades);
}

/// A solved DTMB 4119 case at J = 0.833 (pressure Kutta), with its velocity matrices.
struct Solved {
  PanelMesh mesh;
  std::unique_ptr<SteadyPropellerSolver> solver;
  OpenWaterPoint point;
  KeyBladeVelocityMatrices vel;
  std::vector<Vec3> v_in;  ///< inflow at the collocation points, as SteadyPropellerSolver
};

const Solved& Solve4119(int nc, int mr) {
  static std::unique_ptr<Solved> cache[2];
  const int slot = nc == 20 ? 0 : 1;
  if (cache[slot]) return *cache[slot];
  auto s = std::make_unique<Solved>();
  s->mesh = Mesh4119(nc, mr);
  const double diameter = 0.3048, J = 0.833;
  s->solver = std::make_unique<SteadyPropellerSolver>(s->mesh, diameter);
  EXPECT_TRUE(s->solver->status().ok()) << s->solver->status().message;
  EXPECT_TRUE(s->solver->Solve(J, SteadyOptions{}, &s->point).ok()) << s->point.status.message;
  const Status st = AssembleKeyBladeVelocity(s->mesh, s->solver->lifting().layout(), &s->vel);
  EXPECT_TRUE(st.ok()) << st.message;
  std::printf("DTMB 4119 %dx%d: N = %d unknowns, %zu mesh panels, %lld velocity kernel evaluations\n", nc, mr,
              s->solver->lifting().size(), s->mesh.panels.size(), s->vel.evaluations);
  // V_in = V_A e_x - Omega x x, Omega = -2 pi n e_x, n = 10 rev/s (steady_solver.cpp).
  const double n_rps = 10.0, va = J * n_rps * diameter;
  const Vec3 big_omega(-2 * kPi * n_rps, 0, 0);
  for (const Vec3& p : s->solver->lifting().matrices().points)
    s->v_in.push_back(Vec3(va, 0, 0) - big_omega.cross(p));
  cache[slot] = std::move(s);
  return *cache[slot];
}

/// Folded discrete potential phi(P) = (1/4 pi)[sum D_j phi_j - sum S_j sigma_j + sum W_m dphi_m]
/// at P (no self term: P off the surface), every panel's kernel method chosen from `base` with the
/// kAuto rule (exact below 3 diagonals of the area centroid), so that P = base +- h straddles no
/// switch.
double FoldedPotential(const PanelMesh& mesh, const KeyBladeLayout& l, const std::vector<PanelGeometry>& g,
                       const SteadyFlow& f, const Vec3& base, const Vec3& p) {
  double sum = 0;
  for (std::size_t q = 0; q < mesh.panels.size(); ++q) {
    if (l.fold[q] < 0 && l.wake_strip[q] < 0) continue;
    const double r = (base - g[q].area_centroid).norm();
    const KernelMethod method = r < kExactBelowDiagonals * g[q].diagonal ? KernelMethod::kExact : KernelMethod::kSecondMoment;
    const PanelInfluenceResult k = PanelInfluence(g[q], p, false, method);
    if (l.fold[q] >= 0)
      sum += k.dipole * f.phi[l.fold[q]] - k.source * f.sigma[l.fold[q]];
    else
      sum += k.dipole * f.delta_phi[l.wake_strip[q]];
  }
  return sum / (4 * kPi);
}

// (a) For P = c_i + eps n_i (eps = 1e-3 of panel i's diagonal d, every 2nd unknown), grad phi
// from the matrices equals the 4th-order central difference (step h = 1e-5 d) of the folded
// potential (the solved J = 0.833 phi, sigma, delta_phi). The potential is smooth on a scale
// between eps and d there (the own panel's kink is at eps; on a twisted panel the two-triangle
// dipole surface lies ~twist ~ 1e-3 d from the centre, i.e. possibly ~ eps from P): the 2nd-order
// stencil left 5e-6 (truncation, scaling as h^2) at h = 1e-5 d and crossed a triangle at
// h = 1e-4 d; the 4th-order one gives max 3e-7 (round-off ~ 1e-16 sum|terms| / h).
TEST(VelocityInfluence, OffSurfaceGradientMatchesFiniteDifferences) {
  const Solved& s = Solve4119(20, 10);
  const KeyBladeLayout& l = s.solver->lifting().layout();
  const SteadyFlow& f = s.point.flow;
  const std::vector<PanelGeometry> g = MakePanelGeometries(s.mesh);
  std::vector<Vec3> pts;
  std::vector<double> step;
  for (int u = 0; u < l.size(); u += 2) {
    const PanelGeometry& gu = g[l.unknown_panel[u]];
    pts.push_back(gu.center + 1e-3 * gu.diagonal * gu.normal);
    step.push_back(1e-5 * gu.diagonal);
  }
  KeyBladeVelocityMatrices vm;
  ASSERT_TRUE(AssembleKeyBladeVelocityAt(s.mesh, l, pts, {}, &vm).ok());
  const std::vector<Vec3> grad = CollocationVelocity(vm, f);
  double worst = 0, mean = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    Vec3 fd;
    for (int k = 0; k < 3; ++k) {
      Vec3 e = Vec3::Zero();
      e[k] = step[i];
      auto pot = [&](double a) { return FoldedPotential(s.mesh, l, g, f, pts[i], pts[i] + a * e); };
      fd[k] = (8 * (pot(1) - pot(-1)) - (pot(2) - pot(-2))) / (12 * step[i]);
    }
    const double rel = (grad[i] - fd).norm() / grad[i].norm();
    worst = std::max(worst, rel);
    mean += rel / pts.size();
  }
  std::printf("(a) off-surface grad phi vs central FD of the folded potential, %zu points: mean %.2e max %.2e (rel.)\n",
              pts.size(), mean, worst);
  // Reference 0 (same discrete potential); tolerance 1e-6 relative per point.
  EXPECT_LT(worst, 1e-6);
}

/// Mean / max of |n.grad phi - sigma| / |V_in| over the key blade's surface panels.
struct NormalError {
  double mean = 0, max = 0;          ///< all surface panels
  double mid_mean = 0, mid_max = 0;  ///< mid-chord panels of strips 1..MR-2 (as in b2)
};

NormalError NormalComponentError(const Solved& s) {
  const KeyBladeLayout& l = s.solver->lifting().layout();
  const std::vector<Vec3> grad = CollocationVelocity(s.vel, s.point.flow);
  NormalError e;
  int count = 0;
  int mc = 0;
  for (std::size_t gi = 0; gi < l.grid.size(); ++gi) {
    const int u = l.grid[gi];
    const int k = static_cast<int>(gi) % l.ring, j = static_cast<int>(gi) / l.ring, kk = l.ring;
    const Vec3& n = s.mesh.panels[l.unknown_panel[u]].normal;
    const double err = std::abs(n.dot(grad[u]) - s.point.flow.sigma[u]) / s.v_in[u].norm();
    const bool mid = j >= 1 && j < l.spanwise - 1 && ((k >= kk / 8 && k < 3 * kk / 8) || (k >= 5 * kk / 8 && k < 7 * kk / 8));
    if (mid) {
      e.mid_mean += err;
      e.mid_max = std::max(e.mid_max, err);
      ++mc;
    }
    e.mean += err;
    e.max = std::max(e.max, err);
    ++count;
  }
  e.mean /= count;
  e.mid_mean /= mc;
  return e;
}

// (b1) n . grad phi at the collocation points vs sigma = dphi/dn. The on-surface normal derivative
// of the discrete potential is hypersingular (docs/theory.md 2.6): with the fluid-side self terms the
// own panel gives exactly sigma_i / 2, the other half must come from the neighbours' vortex rings,
// whose constant-strength discretisation error is O(panel size x curvature of phi) locally.
// Measured (|V_in| units): all panels mean 0.0083 / 0.0082 (20x10 / 40x20), max 0.10 / 0.15 (at
// the tip strip j = MR-1, the half-cosine tip panels of aspect ratio >> 1, and the LE: the max does
// not converge); mid-chord interior mean 0.0024 -> 0.0021, max 0.019 / 0.067.
// Tolerances: overall mean < 1 % of |V_in|; interior mean < 0.5 % and falling with refinement;
// max < 0.2 (a regression bound, not a convergence statement).
TEST(VelocityInfluence, Dtmb4119NormalComponentConvergesToSigma) {
  const NormalError c = NormalComponentError(Solve4119(20, 10));
  const NormalError f = NormalComponentError(Solve4119(40, 20));
  std::printf("(b) |n.grad phi - sigma| / |V_in|: 20x10 mean %.4f max %.4f (mid-chord %.4f / %.4f) | 40x20 mean %.4f "
              "max %.4f (mid-chord %.4f / %.4f)\n",
              c.mean, c.max, c.mid_mean, c.mid_max, f.mean, f.max, f.mid_mean, f.mid_max);
  EXPECT_LT(c.mean, 0.01);
  EXPECT_LT(f.mean, 0.01);
  EXPECT_LT(f.mid_mean, c.mid_mean);  // reference: converges with refinement (interior)
  EXPECT_LT(f.mid_mean, 0.005);
  EXPECT_LT(f.max, 0.2);
}

// (b2) Tangential velocity vs the grid-line surface velocity q (SurfaceVelocity = SteadyFlow::
// velocity, whose perturbation part is grad_s phi) on the surface panels away from the LE, TE, root
// and tip (ring indices K/8..3K/8 and 5K/8..7K/8, strips 1..MR-2).
// Finding: with the docs/theory.md 1.5 self term (grad D_ii = vortex-ring value) the matrices give
// the principal value of the tangential dipole velocity: at the centroid the two vortex lines on
// opposite edges of a panel induce no tangential velocity, so the local jump term
// (1/2) grad_s phi of the dipole sheet (strength phi) is absent. Measured: (grad phi)_t . grad_s phi
// / |grad_s phi|^2 = 0.33 (20x10), 0.45 (40x20) -> 1/2; V_in,t + (grad phi)_t differs from q by
// 5.0 % of |q| in the mean (both meshes; 55-72 % of the perturbation velocity), while
// V_in,t + (grad phi)_t + (1/2) grad_s phi agrees with q to 1.1 % / 0.47 % of |q| (26 % / 6.6 % of
// the perturbation). Tolerances: raw mean < 6 % of |q| (regression of the documented PV
// convention), with the jump term < 2 % and its perturbation error falling with refinement.
TEST(VelocityInfluence, Dtmb4119TangentialVelocityMatchesSurfaceVelocity) {
  double corrected_pert[2] = {0, 0};
  for (int level : {0, 1}) {
    const Solved& s = level == 0 ? Solve4119(20, 10) : Solve4119(40, 20);
    const KeyBladeLayout& l = s.solver->lifting().layout();
    const std::vector<Vec3> grad = CollocationVelocity(s.vel, s.point.flow);
    const int kk = l.ring, mr = l.spanwise;
    double raw = 0, raw_max = 0, raw_pert = 0, ratio = 0, corr = 0;
    int count = 0;
    for (int j = 1; j < mr - 1; ++j)
      for (int k = 0; k < kk; ++k) {
        const bool mid = (k >= kk / 8 && k < 3 * kk / 8) || (k >= 5 * kk / 8 && k < 7 * kk / 8);
        if (!mid) continue;
        const int u = l.grid[static_cast<std::size_t>(j) * kk + k];
        const Vec3& n = s.mesh.panels[l.unknown_panel[u]].normal;
        const Vec3 q_sv = s.point.flow.velocity[u];
        const Vec3 grad_s = q_sv - (s.v_in[u] - n.dot(s.v_in[u]) * n);  // grad_s phi
        const Vec3 gt = grad[u] - n.dot(grad[u]) * n;
        const Vec3 q_m = s.v_in[u] - n.dot(s.v_in[u]) * n + gt;
        raw += (q_m - q_sv).norm() / q_sv.norm();
        raw_max = std::max(raw_max, (q_m - q_sv).norm() / q_sv.norm());
        raw_pert += (q_m - q_sv).norm() / grad_s.norm();
        ratio += gt.dot(grad_s) / grad_s.squaredNorm();
        corr += (q_m + 0.5 * grad_s - q_sv).norm() / q_sv.norm();
        corrected_pert[level] += (q_m + 0.5 * grad_s - q_sv).norm() / grad_s.norm();
        ++count;
      }
    raw /= count;
    raw_pert /= count;
    ratio /= count;
    corr /= count;
    corrected_pert[level] /= count;
    std::printf("(b) %s tangential, %d mid-chord panels: |q_m - q| / |q| mean %.4f max %.4f (/|grad_s phi| %.4f); "
                "(grad phi)_t.grad_s phi/|grad_s phi|^2 %.4f; with +grad_s phi/2: /|q| %.4f, /|grad_s phi| %.4f\n",
                level == 0 ? "20x10" : "40x20", count, raw, raw_max, raw_pert, ratio, corr, corrected_pert[level]);
    EXPECT_LT(raw, 0.06);
    EXPECT_NEAR(ratio, 0.5, 0.2);
    EXPECT_LT(corr, 0.02);
  }
  EXPECT_LT(corrected_pert[1], corrected_pert[0]);
}

// (c) Folding: with Z = 1 every unknown has one panel and every wake strip its own panels, so the
// folded matrices equal the closed-body AssembleVelocityInfluence of the key-blade panels (at the
// same collocation points with self terms) and the per-strip sums of that of the wake panels.
TEST(VelocityInfluence, SingleBladeFoldingEqualsUnfoldedAssembly) {
  const PanelMesh mesh = Mesh4119(10, 6, 1, 1.0);
  KeyBladeLayout l;
  ASSERT_TRUE(MakeKeyBladeLayout(mesh, &l).ok());
  KeyBladeVelocityMatrices vm;
  ASSERT_TRUE(AssembleKeyBladeVelocity(mesh, l, &vm).ok());
  const std::vector<PanelGeometry> body = MakePanelGeometries(mesh, l.unknown_panel);
  std::vector<int> wake_ids, self(l.size());
  for (std::size_t p = 0; p < mesh.panels.size(); ++p)
    if (l.wake_strip[p] >= 0) wake_ids.push_back(static_cast<int>(p));
  for (int u = 0; u < l.size(); ++u) self[u] = u;
  const std::vector<Vec3> pts = ControlPoints(body);
  const VelocityMatrices vb = AssembleVelocityInfluence(pts, body, self);
  const VelocityMatrices vw = AssembleVelocityInfluence(pts, MakePanelGeometries(mesh, wake_ids));
  double worst_a = 0, worst_b = 0, worst_w = 0;
  for (int k = 0; k < 3; ++k) {
    worst_a = std::max(worst_a, (vm.dipole[k] - vb.dipole[k]).cwiseAbs().maxCoeff() / vb.dipole[k].cwiseAbs().maxCoeff());
    worst_b = std::max(worst_b, (vm.source[k] - vb.source[k]).cwiseAbs().maxCoeff() / vb.source[k].cwiseAbs().maxCoeff());
    Eigen::MatrixXd w = Eigen::MatrixXd::Zero(l.size(), l.strips());
    for (std::size_t c = 0; c < wake_ids.size(); ++c) w.col(l.wake_strip[wake_ids[c]]) += vw.dipole[k].col(c);
    worst_w = std::max(worst_w, (vm.wake[k] - w).cwiseAbs().maxCoeff() / w.cwiseAbs().maxCoeff());
  }
  for (int u = 0; u < l.size(); ++u) EXPECT_EQ((vm.points[u] - pts[u]).norm(), 0.0);
  std::printf("(c) Z = 1 folded vs unfolded, max |diff| / max |entry|: A %.1e B %.1e W %.1e\n", worst_a, worst_b, worst_w);
  // Reference: the unfolded matrices; tolerance 1e-12 (same kernels, summation order only).
  EXPECT_LT(worst_a, 1e-12);
  EXPECT_LT(worst_b, 1e-12);
  EXPECT_LT(worst_w, 1e-12);
}

}  // namespace
}  // namespace hf
