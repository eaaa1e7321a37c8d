// The velocity operator of the hydrodynamic damping (solver/coupling/hydro_matrices.hpp; Young (2007)
// eqs. 25-27, 36, 44): QC sigma = q . grad phi_e at the collocation points with grad phi_e from the
// folded velocity matrices, C_xi = (A_xi C - B_xi)/(4 pi) + (1/2) G_s C. Reference: the same
// gradient by surface differentiation of phi_e = C sigma (docs/theory.md 2.6, the pressure path of the
// steady solver) plus the normal part sigma n: grad phi = G_s phi + sigma n. The two are
// different discretisations of one quantity (the principal-value A_xi self term converges to the
// half jump only under refinement, velocity_influence.hpp), so the reference is met within a
// tolerance that must fall with the grid. Also: the damping totals are conserved by the lumping.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/bem/surface_velocity.hpp"
#include "solver/coupling/hydro_matrices.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace hf {
namespace {

struct Result {
  double rms_rel = 0;         ///< full vector
  double rms_normal = 0;      ///< normal component vs sigma, relative to rms |ref|
  double rms_tangential = 0;  ///< tangential part vs G_s phi, relative to rms |ref|
  double lumped_total_rel = 0;
};

Result Compare(int nc, int mr) {
  const PropellerSurface surf(test::Dtmb4119());
  MeshOptions o;
  o.chordwise_panels = nc;
  o.spanwise_panels = mr;
  o.root_cap = true;
  o.wake.revolutions = 2.0;
  const PanelMesh mesh = BuildPanelMesh(surf, o);
  const SolidMesh solid = BuildSolidMesh(surf, mesh, o);
  const SteadyLiftingSolver solver(mesh);
  EXPECT_TRUE(solver.status().ok()) << solver.status().message;
  const int n = solver.size();
  WettedSurface ws;
  EXPECT_TRUE(MakeWettedSurface(mesh, solver.layout().unknown_panel, solid, {}, &ws).ok());
  // A smooth elastic normal velocity: the blade's first-bending-like field sigma = n . e_x r^2.
  Eigen::VectorXd sigma(n);
  for (int i = 0; i < n; ++i) sigma[i] = ws.elastic[i] ? ws.normal[i].x() * ws.center[i].squaredNorm() / 0.0232 : 0.0;
  Result r;
  std::vector<Vec3> grad(n, Vec3::Zero()), ref(n, Vec3::Zero());
  for (int k = 0; k < 3; ++k) {
    // Convecting velocity = unit vector e_k ("inflow" option), so QC sigma = e_k . grad phi_e.
    std::vector<Vec3> q(n, Vec3::Unit(k));
    LiftingHydroOptions ho;
    ho.velocity = DampingVelocity::kInflow;
    HydroelasticMatrices h;
    const Status st = MakeLiftingMatrices(solver, ws, 1000.0, SteadyFlow{}, q, ho, &h);
    EXPECT_TRUE(st.ok()) << st.message;
    const Eigen::VectorXd phi = h.C * sigma;
    const Eigen::VectorXd qc = h.R * phi - h.Bq * sigma;
    std::vector<Vec3> gs;
    EXPECT_TRUE(SurfaceVelocity(mesh, solver.layout(), phi, std::vector<Vec3>(n, Vec3::Zero()), &gs).ok());
    for (int i = 0; i < n; ++i) {
      grad[i][k] = qc[i];
      ref[i][k] = gs[i][k] + sigma[i] * ws.normal[i][k];
    }
    if (k == 0) {
      const LumpedHydro lh = LumpHydroMatrices(h);
      const Eigen::Vector3d lt = lh.damping.LumpedTotals();
      for (int d = 0; d < 3; ++d)
        if (!lh.damping.zeroed[d]) r.lumped_total_rel = std::max(r.lumped_total_rel, std::abs(lt[d] / lh.damping.total[d] - 1));
    }
  }
  double num = 0, den = 0, nn = 0, nt = 0;
  for (int i = 0; i < n; ++i) {
    if (mesh.panels[solver.layout().unknown_panel[i]].kind != PanelKind::kBlade) continue;  // caps: no G_s
    const Vec3 e = grad[i] - ref[i];
    const Vec3& nv = ws.normal[i];
    num += e.squaredNorm();
    den += ref[i].squaredNorm();
    nn += e.dot(nv) * e.dot(nv);
    nt += (e - e.dot(nv) * nv).squaredNorm();
  }
  r.rms_rel = std::sqrt(num / den);
  r.rms_normal = std::sqrt(nn / den);
  r.rms_tangential = std::sqrt(nt / den);
  return r;
}

TEST(DampingOperator, VelocityMatchesSurfaceDifferentiationUnderRefinement) {
  const Result coarse = Compare(20, 10), fine = Compare(40, 20);
  std::printf("[damping] rms |C_xi sigma - (G_s phi + sigma n)| / rms ref: 20x10 %.4f (normal %.4f, tangential %.4f), "
              "40x20 %.4f (normal %.4f, tangential %.4f)\n",
              coarse.rms_rel, coarse.rms_normal, coarse.rms_tangential, fine.rms_rel, fine.rms_normal, fine.rms_tangential);
  // Measured: 0.248 (20x10) -> 0.191 (40x20), the normal part 0.07 (the sigma/2 self term and the
  // hypersingular rest), the tangential part dominating (0.238 -> 0.177): the principal-value A_xi
  // self term approaches the half jump slowly (velocity_influence.hpp: 0.33, 0.45 -> 0.5), so the
  // paper's C_xi converges to the surface-differentiated velocity at about first order or less.
  // Asserted: the two converge towards each other, and a regression guard at the measured level.
  EXPECT_LT(fine.rms_rel, coarse.rms_rel);
  EXPECT_LT(fine.rms_tangential, coarse.rms_tangential);
  EXPECT_LT(fine.rms_rel, 0.21);
  EXPECT_LT(fine.lumped_total_rel, 1e-12);  // eq. 43 lumping conserves the damping total per direction
}

}  // namespace
}  // namespace hf
