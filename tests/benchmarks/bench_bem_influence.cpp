// Google Benchmark: dense influence-matrix assembly (S and D at the panel control points,
// solver/bem/influence.hpp) on cube-sphere meshes of N = 1014, 1944, 3174 panels (n = 13, 18, 23
// per cube face: the nearest 6 n^2 to 1000, 2000, 3200), with 1 and 2 OpenMP threads.
// Reports influence evaluations per second (one evaluation = S and D of one panel at one point)
// as the counter "evals/s". Run in Release, e.g.
//   build/tests/benchmarks/bench_bem_influence --benchmark_min_time=1
// Also: the same with the exact kernels everywhere (no far-field expansions), for reference.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "tests/support/body_meshes.hpp"
#include "solver/bem/influence.hpp"

namespace {

void BM_AssembleInfluence(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const auto method = state.range(2) ? hf::KernelMethod::kExact : hf::KernelMethod::kAuto;
  const auto panels = hf::MakePanelGeometries(hf::MakeCubeSphereMesh(1.0, n));
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  for (auto _ : state) {
    hf::InfluenceMatrices m = hf::AssembleInfluence(panels, method);
    benchmark::DoNotOptimize(m.dipole.data());
    benchmark::DoNotOptimize(m.source.data());
  }
  omp_set_num_threads(saved);
  const double np = static_cast<double>(panels.size());
  state.counters["panels"] = np;
  state.counters["evals/s"] =
      benchmark::Counter(np * np, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_AssembleInfluence)
    ->ArgNames({"n_face", "threads", "exact"})
    ->ArgsProduct({{13, 18, 23}, {1, 2}, {0}})
    ->Args({23, 1, 1})
    ->Args({23, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
