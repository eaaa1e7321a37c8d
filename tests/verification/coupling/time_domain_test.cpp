// Time-domain hydroelastic response (solver/coupling/time_domain.hpp, propeller_evaluation.hpp, the time-domain stage;
// Young (2007) eqs. 45-47, docs/validation.md C4).
// 1. A constant load gives the static deflection at every step (periodic start, HHT keeps it).
// 2. C4: with the DTMB 4119 blade (20 x 10 panels) in a wake with shaft orders 1-5, the stiff
//    aluminium blade (E = 75 GPa, first wet mode ~ 40 shaft orders up) has elastic and rigid force
//    harmonics that differ little at low orders; lowering E until the first wet mode lies 6 % above
//    the 4th shaft harmonic amplifies that harmonic of the tip displacement (against the
//    quasi-static E-scaling) and of the force, and the displacement oscillates 4 times a revolution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/bem/unsteady_solver.hpp"
#include "solver/coupling/propeller_evaluation.hpp"
#include "solver/fem/assembler.hpp"
#include "solver/fem/static_solver.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace hf {
namespace {

struct Blade {
  PanelMesh panels;
  SolidMesh solid;
};

Blade Dtmb4119Coarse(double step_deg) {
  const PropellerSurface surf(test::Dtmb4119());
  MeshOptions o;
  o.chordwise_panels = 20;
  o.spanwise_panels = 10;
  o.spanwise_spacing = Spacing::kHalfCosineTip;
  o.hub.enabled = true;
  o.root_cap = false;
  o.wake.revolutions = 2.0;
  o.wake.panel_angle_deg = step_deg;
  Blade b;
  b.panels = BuildPanelMesh(surf, o);
  b.solid = BuildSolidMesh(surf, b.panels, o);
  return b;
}

WakeField MultiHarmonicWake() {
  WakeHarmonics x;
  x.a = {0.8, -0.15, 0.08, -0.05, 0.04, -0.02};
  x.b = {0.0, 0.02, -0.01, 0.01, 0.0, 0.005};
  WakeHarmonics zero{{0.0}, {0.0}};
  return WakeField::FromHarmonics({0.5}, {std::vector<WakeHarmonics>{x}, {zero}, {zero}});
}

TEST(TimeDomain, ConstantLoadGivesTheStaticDeflection) {
  const Blade b = Dtmb4119Coarse(6.0);
  const IsotropicMaterial mat(75e9, 0.33, 2800);
  const Assembler as(b.solid, mat);
  const SparseMatrix K = as.Stiffness(), M = as.Mass();
  const Eigen::VectorXd f = as.CentrifugalLoad(110.0, Eigen::Vector3d::UnitX());
  const StaticResult st = SolveStatic(K, f);
  ASSERT_TRUE(st.status.ok());
  const Eigen::VectorXd m = Eigen::VectorXd::Constant(as.dofs().num_total(), 1e-3);
  const TimeDomainResult r = RunTimeDomain(as, K, M, m, {}, std::vector<Eigen::VectorXd>(60, f), 1e-3,
                                           b.panels.BladeNode(0, b.panels.spanwise_panels), TimeDomainOptions{});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  double worst = 0;
  for (const Eigen::VectorXd& d : r.displacement)
    worst = std::max(worst, (as.dofs().Restrict(d) - st.u).norm() / st.u.norm());
  EXPECT_LT(worst, 1e-9);  // the static solution is a fixed point of HHT
}

TEST(TimeDomainC4, LowStiffnessNearAShaftHarmonicAmplifiesIt) {
  const Blade b = Dtmb4119Coarse(6.0);
  const WakeField wake = MultiHarmonicWake();
  PropellerEvaluationOptions o;  // as the hydroelastic analysis with coupling.time_domain runs it
  o.stages.time_domain = true;
  o.repanel_wake = false;
  o.steady_in_mean_wake = true;
  o.accept_unconverged_bem = true;
  o.modal.num_modes = 3;
  o.wake = &wake;
  o.rpm = 1050;
  o.diameter = 0.3048;
  o.unsteady.step_deg = 6.0;
  o.time.stresses = false;
  const double n = o.rpm / 60.0;
  auto run = [&](double e) {
    const IsotropicMaterial mat(e, 0.33, 2800);
    return EvaluatePropeller(b.panels, b.solid, mat, o);
  };
  const double e0 = 75e9;
  const PropellerEvaluation stiff = run(e0);
  ASSERT_TRUE(stiff.status.ok()) << stiff.status.message;
  const int k = 4;  // target shaft order
  // Stiff blade: elastic and rigid K_T harmonics differ little at orders 1..3.
  const Eigen::VectorXd hr = HarmonicAmplitudes(-stiff.rigid_coefficients.col(0), 6), he = HarmonicAmplitudes(-stiff.elastic_coefficients.col(0), 6);
  for (int q = 1; q <= 3; ++q) {
    std::printf("[C4] E 75 GPa: K_T harmonic %d rigid %.4e elastic %.4e (%+.2f %%)\n", q, hr[q], he[q], 100 * (he[q] / hr[q] - 1));
    EXPECT_LT(std::abs(he[q] / hr[q] - 1), 0.02);
  }
  // Soft blade: first wet mode 6 % above k n (E scaled twice: f ~ sqrt(E), plus rotation effects).
  double e = e0;
  PropellerEvaluation soft = stiff;
  for (int it = 0; it < 2; ++it) {
    e *= std::pow(1.06 * k * n / soft.wet.frequencies_hz[0], 2);
    soft = run(e);
  }
  ASSERT_TRUE(soft.status.ok()) << soft.status.message;
  EXPECT_NEAR(soft.wet.frequencies_hz[0] / (k * n), 1.06, 0.01);
  std::printf("[C4] stiff: wet f1 %.1f Hz (%.1f shaft orders); soft E %.3g Pa: wet f1 %.2f Hz = %.3f x %d n\n",
              stiff.wet.frequencies_hz[0], stiff.wet.frequencies_hz[0] / n, e, soft.wet.frequencies_hz[0],
              soft.wet.frequencies_hz[0] / (k * n), k);
  // Tip displacement normal to the blade: its harmonic k against the quasi-static E scaling.
  auto tip_harmonics = [&](const PropellerEvaluation& r) {
    Eigen::VectorXd best = Eigen::VectorXd::Zero(7);
    for (int c = 0; c < 3; ++c) {
      const Eigen::VectorXd h = HarmonicAmplitudes(r.response.tip_displacement.col(c), 6);
      best = best.cwiseMax(h);
    }
    return best;
  };
  const Eigen::VectorXd us = tip_harmonics(stiff), uf = tip_harmonics(soft);
  const double amplification = uf[k] / (us[k] * e0 / e);
  std::printf("[C4] tip displacement harmonic %d: stiff %.3e m, soft %.3e m, amplification over quasi-static %.2f\n", k, us[k],
              uf[k], amplification);
  EXPECT_GT(amplification, 3.0);  // near resonance (static would be 1)
  int dominant = 1;
  for (int q = 2; q <= 6; ++q)
    if (uf[q] > uf[dominant]) dominant = q;
  EXPECT_EQ(dominant, k);  // the displacement oscillates k times a revolution
  const Eigen::VectorXd sr = HarmonicAmplitudes(-soft.rigid_coefficients.col(0), 6), se = HarmonicAmplitudes(-soft.elastic_coefficients.col(0), 6);
  std::printf("[C4] soft: K_T harmonic %d rigid %.4e elastic %.4e (%+.1f %%)\n", k, sr[k], se[k], 100 * (se[k] / sr[k] - 1));
  EXPECT_GT(std::abs(se[k] / sr[k] - 1), 0.1);  // the hydroelastic force changes that harmonic
}

}  // namespace
}  // namespace hf
