// Build cost of the supercavity cells' influences (SteadyCavityHost::wake_matrices,
// solver/bem/steady_cavity_wake.cpp) on the DTMB 4119 with hub, default wake extent 2, at one and
// two OpenMP threads.
//   BM_WakeMatrices  a fresh SteadyCavityHost on an existing propeller solver + wake_matrices()
// Counters: cells, unknowns N, matrix_MB (response, dipole, source: N x cells each; wake, wake
// source), peak_rss_MB (process maximum so far, the propeller solver included).
// Run in Release:
//   build/tests/benchmarks/bench_bem_cavity_wake
//
// Measured (2 cores, Release, g++, Eigen single-threaded; means of 5 / 2 iterations, 3 runs):
//   grid    N     cells  matrix_MB  1 thread [s]  2 threads [s]
//   40x20  1108    416     12.5       0.11          0.056
//   80x40  3688   1073    104.5       1.46          0.82-0.84
// Peak RSS of the process 476 MB at 80 x 40, mostly the propeller solver itself (451 MB in
// bench_bem_cavity); the S^w block at the body points (N x cells, 32 MB) is transient. On one
// thread about half of the 80 x 40 build is the back-substitution A^-1 S^w (2 N^2 cells flops);
// it runs in 64-column blocks over the OpenMP threads.
#include <benchmark/benchmark.h>
#include <omp.h>
#include <sys/resource.h>

#include <Eigen/Core>
#include <chrono>

#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/steady_cavity.hpp"
#include "tests/support/dtmb4119_panels.hpp"

namespace {

double PeakRssMb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024.0;
}

void BM_WakeMatrices(benchmark::State& state) {
  const int nc = static_cast<int>(state.range(0)), mr = static_cast<int>(state.range(1));
  omp_set_num_threads(static_cast<int>(state.range(2)));
  hf::PanelMesh mesh;
  if (!hf::test::Dtmb4119Panels(nc, mr, true, &mesh).ok()) state.SkipWithError("wake repanelling failed");
  const hf::SteadyPropellerSolver prop(mesh, 0.3048);
  if (!prop.status().ok()) state.SkipWithError("propeller solver failed");
  int cells = 0, n = 0, ns = 0;
  for (auto _ : state) {
    hf::SteadyCavityHost host(prop.lifting());
    const hf::CavityWakeMatrices* m = host.wake_matrices();
    if (!m) state.SkipWithError("wake matrices failed");
    benchmark::DoNotOptimize(m);
    cells = host.cavity_wake()->size();
    n = host.size();
    ns = prop.lifting().layout().strips();
  }
  state.counters["cells"] = cells;
  state.counters["unknowns"] = n;
  state.counters["matrix_MB"] = 8e-6 * (3.0 * n * cells + static_cast<double>(cells) * (ns + cells));
  state.counters["peak_rss_MB"] = PeakRssMb();
}

}  // namespace

int main(int argc, char** argv) {
  Eigen::setNbThreads(1);
  for (int threads : {1, 2}) {
    benchmark::RegisterBenchmark("BM_WakeMatrices", BM_WakeMatrices)
        ->ArgNames({"NC", "MR", "threads"})
        ->Args({40, 20, threads})
        ->Iterations(5)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark("BM_WakeMatrices", BM_WakeMatrices)
        ->ArgNames({"NC", "MR", "threads"})
        ->Args({80, 40, threads})
        ->Iterations(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
