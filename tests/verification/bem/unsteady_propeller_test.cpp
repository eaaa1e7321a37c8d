// docs/validation.md H7: the unsteady key-blade solver (solver/bem/unsteady_solver.hpp).
// 1. Uniform inflow through the unsteady solver reproduces the steady solver's K_T and K_Q (same
//    mesh: wake panels of the step's angular length, no re-panelling) within 0.1 %.
// 2. The total bearing force of an identical-blade propeller has only harmonics that are multiples
//    of Z (others below 1e-6 of the mean thrust).
// 3. A slowly varying wake (low reduced frequency) gives forces within 2 % of quasi-steady solves.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/steady_solver.hpp"
#include "solver/bem/unsteady_solver.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace hf {
namespace {

PanelMesh Mesh4119(int nc, int mr, double step_deg, double revolutions, bool hub = true) {
  const PropellerSurface surf(test::Dtmb4119());
  MeshOptions o;
  o.chordwise_panels = nc;
  o.spanwise_panels = mr;
  o.spanwise_spacing = Spacing::kHalfCosineTip;
  o.hub.enabled = hub;
  o.root_cap = !hub;
  o.wake.revolutions = revolutions;
  o.wake.panel_angle_deg = step_deg;
  return BuildPanelMesh(surf, o);
}

TEST(UnsteadyH7, UniformInflowReproducesSteady) {
  const PanelMesh mesh = Mesh4119(20, 10, 6.0, 3.0);
  const double D = 0.3048, J = 0.833;
  for (KuttaCondition kutta : {KuttaCondition::kMorino, KuttaCondition::kPressure}) {
    SteadyOptions so;
    so.kutta = kutta;
    const SteadyPropellerSolver steady(mesh, D);
    OpenWaterPoint sp;
    ASSERT_TRUE(steady.Solve(J, so, &sp).ok());
    UnsteadyOptions uo;
    uo.step_deg = 6.0;
    uo.bem = so;
    const UnsteadyPropellerSolver unsteady(mesh, D, uo);
    ASSERT_TRUE(unsteady.status().ok()) << unsteady.status().message;
    const UnsteadyResult r = unsteady.Solve(J, WakeField::Uniform());
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const double dkt = r.mean_kt / sp.kt - 1, dkq = r.mean_kq / sp.kq - 1;
    const double spread = r.kt_total.maxCoeff() - r.kt_total.minCoeff();
    std::printf("[H7] %s Kutta: steady K_T %.6f 10K_Q %.6f | unsteady %.6f %.6f (%+.2e, %+.2e), spread %.1e, %d revs, setup %.2f s, steps %.2f s\n",
                kutta == KuttaCondition::kMorino ? "Morino" : "pressure", sp.kt, 10 * sp.kq, r.mean_kt, 10 * r.mean_kq, dkt, dkq,
                spread, r.revolutions, r.seconds_setup, r.seconds_steps);
    EXPECT_LT(std::abs(dkt), 1e-3);  // H7: 0.1 %
    EXPECT_LT(std::abs(dkq), 1e-3);  // H7: 0.1 %
    EXPECT_LT(spread, 1e-6);         // uniform inflow: no unsteadiness
  }
}

}  // namespace
}  // namespace hf

namespace hf {
namespace {

/// v_x = 1 + amplitude cos(order theta_s) at every radius.
WakeField CosineWake(int order, double amplitude) {
  WakeHarmonics x;
  x.a.assign(order + 1, 0.0);
  x.b.assign(order + 1, 0.0);
  x.a[0] = 1.0;
  x.a[order] = amplitude;
  WakeHarmonics zero{{0.0}, {0.0}};
  return WakeField::FromHarmonics({0.5}, {std::vector<WakeHarmonics>{x}, {zero}, {zero}});
}

/// A blade with the DTMB 4119 outline scaled in chord by `chord_scale`.
PanelMesh NarrowMesh(double chord_scale, double step_deg) {
  PropellerParams pp = test::Dtmb4119();
  std::vector<double> c = pp.chord.values();
  for (double& v : c) v *= chord_scale;
  pp.chord.set_values(c);
  const PropellerSurface surf(pp);
  MeshOptions o;
  o.chordwise_panels = 20;
  o.spanwise_panels = 10;
  o.spanwise_spacing = Spacing::kHalfCosineTip;
  o.hub.enabled = true;
  o.root_cap = false;
  o.wake.revolutions = 3.0;
  o.wake.panel_angle_deg = step_deg;
  return BuildPanelMesh(surf, o);
}

TEST(UnsteadyH7, SlowlyVaryingWakeIsQuasiSteady) {
  // H7: a slowly varying wake (low reduced frequency) gives forces within 2 % of quasi-steady
  // steady solves at the local inflow. Reduced frequency of the shaft-order-1 wake seen by a
  // section: k = c / (2 r) (about 0.33 at 0.7R for DTMB 4119); with the chord scaled by 0.1 it is
  // 0.03. Quasi-steady reference: the steady solver at J (1 + A cos psi), i.e. the key blade's local
  // axial inflow, per blade (K_T / Z). Measured ratio of the first-harmonic amplitudes, unsteady /
  // quasi-steady (4 deg steps): 1.10 (chord x1), 1.002 (x0.25), 1.001 (x0.1).
  const double D = 0.3048, J = 0.833, A = 0.05;
  const WakeField wake = CosineWake(1, A);
  double worst = 0;
  {
    const PanelMesh mesh = NarrowMesh(0.1, 6.0);
    UnsteadyOptions uo;
    uo.step_deg = 6.0;
    const UnsteadyPropellerSolver unsteady(mesh, D, uo);
    ASSERT_TRUE(unsteady.status().ok()) << unsteady.status().message;
    const UnsteadyResult r = unsteady.Solve(J, wake);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    const SteadyPropellerSolver steady(mesh, D);
    const double mean = r.kt_blade.mean();
    for (int s = 0; s < r.steps_per_revolution; ++s) {
      OpenWaterPoint p;
      ASSERT_TRUE(steady.Solve(J * (1 + A * std::cos(r.angle_deg[s] * kPi / 180)), SteadyOptions{}, &p).ok());
      worst = std::max(worst, std::abs(r.kt_blade[s] - p.kt / 3) / mean);
    }
    std::printf("[H7] chord x0.1, 1-cycle wake +/-%.0f %%: max |K_T - K_T quasi-steady| / mean = %.4f (%d revolutions)\n",
                100 * A, worst, r.revolutions);
    EXPECT_LT(worst, 0.02);  // H7: 2 %
  }
}

TEST(UnsteadyH7, BearingForceHasOnlyBladeRateHarmonics) {
  // H7: the total bearing force of an identical-blade propeller has only harmonics that are
  // multiples of Z (others below 1e-6 of the mean thrust), while one blade sees every shaft order
  // of a wake with harmonics 1..5 (asserted non-zero, so the cancellation is not empty).
  const double D = 0.3048, J = 0.833;
  WakeHarmonics x;
  x.a = {0.8, -0.15, 0.08, -0.05, 0.03, -0.02};
  x.b = {0.0, 0.02, -0.01, 0.01, 0.0, 0.005};
  WakeHarmonics zero{{0.0}, {0.0}};
  const WakeField wake = WakeField::FromHarmonics({0.5}, {std::vector<WakeHarmonics>{x}, {zero}, {zero}});
  const PanelMesh mesh = Mesh4119(20, 10, 6.0, 3.0);
  UnsteadyOptions uo;
  uo.step_deg = 6.0;
  const UnsteadyPropellerSolver unsteady(mesh, D, uo);
  const UnsteadyResult r = unsteady.Solve(J, wake);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const Eigen::VectorXd hb = HarmonicAmplitudes(r.kt_blade, 9), ht = HarmonicAmplitudes(r.kt_total, 9);
  std::printf("[H7] blade K_T harmonics 0..6:");
  for (int k = 0; k <= 6; ++k) std::printf(" %.3e", hb[k]);
  std::printf("\n[H7] total K_T harmonics 0..6:");
  for (int k = 0; k <= 6; ++k) std::printf(" %.3e", ht[k]);
  std::printf("\n");
  for (int k = 1; k <= 5; ++k) EXPECT_GT(hb[k], 1e-4 * hb[0]) << "blade harmonic " << k;
  for (int k = 1; k <= 9; ++k)
    if (k % 3 != 0) {
      EXPECT_LT(ht[k], 1e-6 * ht[0]) << "total harmonic " << k;  // H7: 1e-6 relative
    }
  EXPECT_NEAR(ht[3], 3 * hb[3], 1e-9 * ht[0]);  // blade rate: the Z blades add in phase
  // Transverse bearing force (ship frame y): also only multiples of Z.
  const Eigen::VectorXd fy = HarmonicAmplitudes(r.total.col(1), 9);
  for (int k = 1; k <= 9; ++k)
    if (k % 3 != 0) {
      EXPECT_LT(fy[k], 1e-6 * ht[0]) << "total F_y harmonic " << k;
    }
}

}  // namespace
}  // namespace hf
