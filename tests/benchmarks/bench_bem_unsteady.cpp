// Unsteady BEM budgets (Release, one core: run with OMP_NUM_THREADS=1):
// - BM_Unsteady4119/40/20/6: DTMB 4119, 3 blades, 40 x 20 panels with hub, 6 deg steps, exactly 4
//   revolutions in the representative 3-cycle wake (set-up + stepping); budget < 5 s;
// - BM_Unsteady4119/80/40/5: 80 x 40 panels, 5 deg steps, 1 revolution after the steady start:
//   time per step < 0.3 s and peak memory < 1.5 GB (PROPAN: 2.0 s per step, 2.0 GB on this machine).
// Wake panels: one per step over 2 revolutions (the wake columns are folded modulo a revolution).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/unsteady_solver.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace {

hf::WakeField ThreeCycle() {
  hf::WakeHarmonics x{{1.0, 0.0, 0.0, -0.16}, {0.0, 0.0, 0.0, 0.0}}, zero{{0.0}, {0.0}};
  return hf::WakeField::FromHarmonics({0.5}, {std::vector<hf::WakeHarmonics>{x}, {zero}, {zero}});
}

void BM_Unsteady4119(benchmark::State& state) {
  const int nc = static_cast<int>(state.range(0)), mr = static_cast<int>(state.range(1));
  const double step = static_cast<double>(state.range(2));
  const int revolutions = state.range(3) > 0 ? static_cast<int>(state.range(3)) : 1;
  const hf::PropellerSurface surf(hf::test::Dtmb4119());
  hf::MeshOptions o;
  o.chordwise_panels = nc;
  o.spanwise_panels = mr;
  o.spanwise_spacing = hf::Spacing::kHalfCosineTip;
  o.hub.enabled = true;
  o.root_cap = false;
  o.wake.revolutions = 2.0;
  o.wake.panel_angle_deg = step;
  const hf::PanelMesh mesh = hf::BuildPanelMesh(surf, o);
  hf::UnsteadyOptions uo;
  uo.step_deg = step;
  uo.min_revolutions = revolutions;
  uo.max_revolutions = revolutions;
  hf::UnsteadyResult r;
  for (auto _ : state) {
    const hf::UnsteadyPropellerSolver solver(mesh, 0.3048, uo);
    r = solver.Solve(0.833, ThreeCycle());
    benchmark::DoNotOptimize(r);
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  state.counters["setup_s"] = r.seconds_setup;
  state.counters["steps"] = r.total_steps;
  state.counters["s_per_step"] = r.seconds_steps / std::max(1, r.total_steps);
  state.counters["mean_KT"] = r.mean_kt;
  state.counters["peak_rss_MB"] = ru.ru_maxrss / 1024.0;
}
BENCHMARK(BM_Unsteady4119)->Args({40, 20, 6, 4})->Args({80, 40, 5, 1})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
