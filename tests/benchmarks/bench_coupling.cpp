// Coupling budgets (Release, one core: run with OMP_NUM_THREADS=1):
// - BM_LumpedAddedMassAndDamping4119: lumped added mass and damping of DTMB 4119 at 40x20 panels
//   (with hub) beyond the BEM solve: C = A^-1 B from the steady solver's LU, the velocity matrices
//   A_xi, B_xi and the surface-gradient term of QC, and the HRZ lumping; budget < 2 s;
// - BM_SteadyHydroelastic4119: the whole steady hydroelastic analysis (rigid BEM, coupling
//   matrices, static response, deformed-blade iteration, dry, wet lumped and consistent wet modes,
//   6 modes, 30-mode consistent basis) at 40x20; budget < 10 s.
// Peak RSS is the process maximum so far.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>

#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/coupling/propeller_evaluation.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace {

struct Case {
  hf::PanelMesh raw, mesh;
  hf::SolidMesh solid;
};

Case Make4119(int nc, int mr) {
  const hf::PropellerSurface surf(hf::test::Dtmb4119());
  hf::MeshOptions o;
  o.chordwise_panels = nc;
  o.spanwise_panels = mr;
  o.spanwise_spacing = hf::Spacing::kHalfCosineTip;
  o.hub.enabled = true;
  o.root_cap = false;
  o.wake.revolutions = 3.0;
  o.wake.panel_angle_deg = 6.0;
  Case c;
  c.raw = hf::BuildPanelMesh(surf, o);
  c.solid = hf::BuildSolidMesh(surf, c.raw, o);
  (void)hf::RepanelWake(c.raw, hf::WakeRepanelOptions{}, &c.mesh);
  return c;
}

double PeakRssMb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024.0;
}

void BM_LumpedAddedMassAndDamping4119(benchmark::State& state) {
  const Case c = Make4119(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const hf::SteadyPropellerSolver solver(c.mesh, 0.3048);
  hf::OpenWaterPoint p;
  if (!solver.Solve(0.833, hf::SteadyOptions{}, &p).ok()) state.SkipWithError("BEM solve failed");
  std::vector<hf::Vec3> v_in(solver.lifting().size(), hf::Vec3(1, 0, 0));
  double t_c = 0, t_d = 0, t_l = 0;
  for (auto _ : state) {
    hf::WettedSurface ws;
    if (!hf::MakeWettedSurface(c.mesh, solver.lifting().layout().unknown_panel, c.solid, {}, &ws).ok())
      state.SkipWithError("wetted surface");
    hf::HydroelasticMatrices h;
    if (!hf::MakeLiftingMatrices(solver.lifting(), ws, 1000.0, p.flow, v_in, {}, &h).ok()) state.SkipWithError("matrices");
    const hf::LumpedHydro lh = hf::LumpHydroMatrices(h);
    benchmark::DoNotOptimize(lh);
    t_c = h.seconds_c;
    t_d = h.seconds_damping;
    t_l = lh.seconds;
  }
  state.counters["C_s"] = t_c;
  state.counters["damping_s"] = t_d;
  state.counters["lumping_s"] = t_l;
  state.counters["unknowns"] = solver.lifting().size();
  state.counters["peak_rss_MB"] = PeakRssMb();
}
BENCHMARK(BM_LumpedAddedMassAndDamping4119)->Args({40, 20})->Args({60, 30})->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_SteadyHydroelastic4119(benchmark::State& state) {
  const Case c = Make4119(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const hf::IsotropicMaterial mat(75e9, 0.33, 2800);
  hf::PropellerEvaluationOptions o;  // the steady hydroelastic analysis
  o.stages.deformed_iteration = true;
  o.stages.dry_modes = true;
  o.stages.wet_modes = true;
  o.stages.consistent_basis = 30;
  o.measure_pitch = true;
  o.rpm = 1050;
  o.diameter = 0.3048;
  o.modal.num_modes = 6;
  hf::PropellerEvaluation r;
  for (auto _ : state) {
    r = hf::EvaluatePropeller(c.raw, c.solid, mat, o);
    if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
  }
  state.counters["bem_s"] = r.timings.bem;
  state.counters["coupling_s"] = r.timings.hydro_matrices;
  state.counters["static_s"] = r.timings.structure;
  state.counters["modes_s"] = r.timings.modes;
  state.counters["iterations"] = static_cast<double>(r.iterations.size() - 1);
  state.counters["f1_wet_hz"] = r.wet.frequencies_hz.size() ? r.wet.frequencies_hz[0] : 0.0;
  state.counters["peak_rss_MB"] = PeakRssMb();
}
BENCHMARK(BM_SteadyHydroelastic4119)->Args({40, 20})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
