// Full steady solve of DTMB 4119 (budgets: 40x20 < 0.2 s, 60x30 < 0.7 s, 80x40 < 2.5 s and
// < 900 MB, one thread): key-blade influence of 3 blades + wakes, LU, Morino start + pressure
// Kutta, forces at J = 0.833, with the hub (8 x 8 x 8 sector panels, MeshOptions defaults); the last
// case is the root-cap mesh of the verification tests. Run with OMP_NUM_THREADS=1. Peak RSS is
// the process maximum so far (cases run in order of size).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>

#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/steady_solver.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace {

void BM_SteadySolve4119(benchmark::State& state) {
  const int nc = static_cast<int>(state.range(0)), mr = static_cast<int>(state.range(1));
  const hf::PropellerSurface surf(hf::test::Dtmb4119());
  hf::MeshOptions o;
  o.chordwise_panels = nc;
  o.spanwise_panels = mr;
  o.spanwise_spacing = hf::Spacing::kHalfCosineTip;
  o.hub.enabled = state.range(2) != 0;  // the budgets are for the solve with hub
  o.root_cap = !o.hub.enabled;
  o.wake.revolutions = 3.0;
  o.wake.panel_angle_deg = 6.0;  // as the verification test (re-panelled below anyway)
  const hf::PanelMesh raw = hf::BuildPanelMesh(surf, o);
  hf::PanelMesh mesh;
  if (!hf::RepanelWake(raw, hf::WakeRepanelOptions{}, &mesh).ok()) state.SkipWithError("wake");
  double kt = 0, assembly = 0, factor = 0, solve = 0;
  long long evals = 0;
  int unknowns = 0;
  for (auto _ : state) {
    hf::SteadyPropellerSolver solver(mesh, 0.3048);
    hf::OpenWaterPoint p;
    const auto t0 = std::chrono::steady_clock::now();
    if (!solver.Solve(0.833, hf::SteadyOptions{}, &p).ok()) state.SkipWithError("solve failed");
    solve = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Not DoNotOptimize(double): GCC's "+m,r" alternative garbles a double lvalue (the KT counter
    // printed 6.9e-310); the struct goes through memory.
    benchmark::DoNotOptimize(p);
    kt = p.kt_inviscid;
    assembly = solver.lifting().assembly_seconds();
    factor = solver.lifting().factor_seconds();
    evals = solver.lifting().matrices().evaluations;
    unknowns = solver.lifting().size();
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  state.counters["KT"] = kt;
  state.counters["assembly_s"] = assembly;
  state.counters["lu_s"] = factor;
  state.counters["kutta_forces_s"] = solve;
  state.counters["Mevals_per_s"] = evals / assembly * 1e-6;
  state.counters["peak_rss_MB"] = ru.ru_maxrss / 1024.0;
  state.counters["unknowns"] = unknowns;
}

BENCHMARK(BM_SteadySolve4119)
    ->ArgNames({"NC", "MR", "hub"})
    ->Args({40, 20, 1})
    ->Args({60, 30, 1})
    ->Args({80, 40, 1})
    ->Args({80, 40, 0})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
