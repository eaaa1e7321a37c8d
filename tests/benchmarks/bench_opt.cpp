// Optimisation budgets (Release; run with OMP_NUM_THREADS=1 for the one-core figures):
// - BM_DesignEvaluation: one design evaluation of the frequency-avoidance study at its demo
//   resolution (DTMB 4119-based polymer blade, 40 x 20 panels with hub, 400 solid elements):
//   geometry and both meshes, steady BEM on the rigid blade (pressure Kutta to 1e-8), lumped added
//   mass, static centrifugal + hydrodynamic response with prestress, nodal stresses and KS, 6 wet
//   modes; budget < 3 s on one core. The counters give each stage's share.
// - BM_GradientEvaluation/threads: the finite-difference gradient of 3 variables (central, 6
//   perturbed designs, semi-analytic wet-frequency sensitivities: no eigen-solve at those points),
//   evaluated `threads` at a time.
// Peak RSS is the process maximum so far.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "optimizer/propeller/propeller_problem.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace {

hf::PropellerProblemSetup Study() {
  hf::PropellerProblemSetup s;
  hf::PropellerDesignSetup& d = s.design;
  d.baseline = hf::test::Dtmb4119();
  d.mesh.chordwise_panels = 40;
  d.mesh.spanwise_panels = 20;
  d.mesh.spanwise_spacing = hf::Spacing::kHalfCosineTip;
  d.mesh.hub.enabled = true;
  d.mesh.root_cap = false;
  d.youngs_modulus = 3.4e9;
  d.poisson_ratio = 0.38;
  d.density = 1250;
  d.rpm = 1050;
  d.modes = 6;
  using M = hf::BladeVariable::Mode;
  const auto var = hf::BladeDesignVariable;
  d.variables = {var("thickness", hf::BladeQuantity::kThickness, -1, M::kScale, 0.8, 1.5),
                 var("thickness_root", hf::BladeQuantity::kThickness, 0, M::kScale, 0.7, 1.6),
                 var("pitch", hf::BladeQuantity::kPitch, -1, M::kOffset, -0.05, 0.05)};
  s.kt.mode = hf::ThrustConstraint::Mode::kBand;
  s.ks_max_ratio = 1.05;
  s.frequencies = true;
  s.windows.shaft_orders = {1, 2};
  s.windows.blade_orders = {1, 2, 3, 4};
  s.windows.rpm_min = 1030;
  s.windows.rpm_max = 1070;
  s.windows.tracked_modes = {1, 2, 3};
  return s;
}

double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

void BM_DesignEvaluation(benchmark::State& state) {
  const hf::PropellerProblemSetup s = Study();
  Eigen::VectorXd x(3);
  x << 1.0, 1.0, 0.0;
  hf::DesignRequest req;
  hf::DesignTimings sum;
  int n = 0;
  for (auto _ : state) {
    const hf::DesignPoint p = hf::EvaluateDesign(s.design, x, req);
    if (!p.status.ok()) state.SkipWithError(p.status.message.c_str());
    sum.geometry += p.timings.geometry;
    sum.bem += p.timings.bem;
    sum.added_mass += p.timings.added_mass;
    sum.structure += p.timings.structure;
    sum.modes += p.timings.modes;
    ++n;
  }
  const double t = sum.Total();
  state.counters["share_geometry"] = sum.geometry / t;
  state.counters["share_bem"] = sum.bem / t;
  state.counters["share_added_mass"] = sum.added_mass / t;
  state.counters["share_structure"] = sum.structure / t;
  state.counters["share_modes"] = sum.modes / t;
  state.counters["seconds_per_evaluation"] = t / n;
  state.counters["peak_rss_MB"] = PeakRssMb();
}
BENCHMARK(BM_DesignEvaluation)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_GradientEvaluation(benchmark::State& state) {
  hf::PropellerProblemSetup s = Study();
  s.gradient.threads = static_cast<int>(state.range(0));
  hf::PropellerProblem problem(s);
  const Eigen::VectorXd x = problem.StartX();
  hf::Evaluation e;
  const hf::ProblemDefinition def = hf::ValidateProblem(problem);
  for (auto _ : state) {
    hf::PrepareEvaluation(def.n(), def.m(), def.p(), true, &e);
    const hf::Status st = problem.Evaluate(x, true, &e);
    if (!st.ok()) state.SkipWithError(st.message.c_str());
  }
  state.counters["peak_rss_MB"] = PeakRssMb();
}
BENCHMARK(BM_GradientEvaluation)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
