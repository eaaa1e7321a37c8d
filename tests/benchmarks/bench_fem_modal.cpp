// Google Benchmark of the structural modal pipeline, phase by phase (performance target:
// the 10 lowest modes of a ~15,000-DOF one-layer Hex20R blade mesh in under 0.5 s on one core and
// of a ~60,000-DOF mesh in under 3 s, assembly reported separately, peak memory reported).
//
// Meshes: one-layer Hex20R plates 0.15 x 0.08 x 0.004 m (n x 2n/3 elements; n = 30 -> 13,050 DOFs,
// n = 60 -> 51,300 DOFs) and the DTMB 4119 blade (hf::test::Dtmb4119(), NC x MR = 48 x 30 ->
// 15,030 DOFs, 96 x 60 -> 60,300 DOFs), aluminium E 75 GPa, nu 0.33, rho 2800.
// Phases: Assembler construction (validation + sparsity pattern), K assembly, M assembly,
// CHOLMOD analyse + factorise, eigen-solve (Lanczos) and the whole SolveModal; BM_TenModes also
// reports SolveModal's own phase times (factor_s, eigen_s, post_s), the operator count and the
// process peak RSS (getrusage ru_maxrss, MB; cumulative over the benchmarks run before it, so run
// one benchmark per process for a per-case figure, e.g. --benchmark_filter='TenModes/blade/96').
//
// Run (one core): OMP_NUM_THREADS=1 build/tests/benchmarks/bench_fem_modal --benchmark_repetitions=3
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/fem/assembler.hpp"
#include "tests/support/box_mesh.hpp"
#include "solver/fem/modal.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace {

const hf::IsotropicMaterial kAlu(75e9, 0.33, 2800.0);

hf::SolidMesh Plate(int n) {
  hf::BoxMeshOptions o;
  o.length = 0.15;
  o.width = 0.08;
  o.height = 0.004;
  o.nx = n;
  o.ny = n * 2 / 3;
  o.nz = 1;
  o.element_kind = hf::FeElement::kHex20R;
  return hf::BuildBoxMesh(o);
}

hf::SolidMesh Blade(int nc, int mr) {
  static const hf::PropellerSurface surface(hf::test::Dtmb4119());
  hf::MeshOptions o;
  o.chordwise_panels = nc;
  o.spanwise_panels = mr;
  o.wake.enabled = false;
  o.fe_element = hf::FeElement::kHex20R;
  o.Validate();
  const hf::PanelMesh pm = hf::BuildPanelMesh(surface, o);
  return hf::BuildSolidMesh(surface, pm, o);
}

// Case = (kind, size): kind 0 plate (size n), kind 1 blade (size NC, MR = 5 NC / 8).
const hf::SolidMesh& Mesh(int kind, int size) {
  static std::map<std::pair<int, int>, std::unique_ptr<hf::SolidMesh>> cache;
  auto& m = cache[{kind, size}];
  if (!m) m = std::make_unique<hf::SolidMesh>(kind == 0 ? Plate(size) : Blade(size, size * 5 / 8));
  return *m;
}

double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // kB on Linux
}

void Counters(benchmark::State& state, const hf::Assembler& as) {
  state.counters["dofs"] = as.dofs().num_free();
  state.counters["elements"] = as.num_elements();
  state.counters["peak_rss_MB"] = PeakRssMb();
}

void BM_AssemblerSetup(benchmark::State& state) {
  const hf::SolidMesh& mesh = Mesh(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    const hf::Assembler as(mesh, kAlu);
    benchmark::DoNotOptimize(&as);
  }
  const hf::Assembler as(mesh, kAlu);
  Counters(state, as);
}

void BM_AssembleStiffness(benchmark::State& state) {
  const hf::Assembler as(Mesh(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))), kAlu);
  for (auto _ : state) benchmark::DoNotOptimize(as.Stiffness());
  Counters(state, as);
}

void BM_AssembleMass(benchmark::State& state) {
  const hf::Assembler as(Mesh(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))), kAlu);
  for (auto _ : state) benchmark::DoNotOptimize(as.Mass());
  Counters(state, as);
}

void BM_AnalyseFactorize(benchmark::State& state) {
  const hf::Assembler as(Mesh(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))), kAlu);
  const hf::SparseMatrix K = as.Stiffness();
  double lnz = 0, flops = 0;
  for (auto _ : state) {
    hf::CholmodLlt llt;
    const hf::Status s = llt.Compute(K, 1e-15);
    if (!s.ok()) state.SkipWithError(s.message.c_str());
    lnz = llt.factor_nonzeros();
    flops = llt.factor_flops();
  }
  Counters(state, as);
  state.counters["lnz"] = lnz;
  state.counters["factor_flops"] = flops;
}

void BM_TenModes(benchmark::State& state) {
  const hf::Assembler as(Mesh(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))), kAlu);
  const hf::SparseMatrix K = as.Stiffness(), M = as.Mass();
  hf::ModalResult r;
  for (auto _ : state) {
    r = hf::SolveModal(K, M, {.num_modes = 10});
    if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
    benchmark::DoNotOptimize(r.eigenvalues.data());
  }
  Counters(state, as);
  state.counters["factor_s"] = r.timings.factor_s;
  state.counters["analyse_s"] = r.timings.analyse_s;
  state.counters["eigen_s"] = r.timings.eigen_s;
  state.counters["post_s"] = r.timings.postprocess_s;
  state.counters["ops"] = r.operations;
  state.counters["max_residual"] = r.residuals.size() ? r.residuals.maxCoeff() : 0.0;
  state.counters["f1_Hz"] = r.frequencies_hz.size() ? r.frequencies_hz[0] : 0.0;
}

// Args: {kind, size}: plate n = 30, 60; blade NC = 48, 96 (MR = 30, 60).
void Cases(benchmark::internal::Benchmark* b) {
  b->ArgNames({"blade", "size"});
  b->Args({0, 30})->Args({0, 60})->Args({1, 48})->Args({1, 96});
  b->Unit(benchmark::kMillisecond);
  // Shared machine: the minimum over --benchmark_repetitions is the figure to quote.
  b->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

}  // namespace

BENCHMARK(BM_AssemblerSetup)->Apply(Cases);
BENCHMARK(BM_AssembleStiffness)->Apply(Cases);
BENCHMARK(BM_AssembleMass)->Apply(Cases);
BENCHMARK(BM_AnalyseFactorize)->Apply(Cases);
BENCHMARK(BM_TenModes)->Apply(Cases);
BENCHMARK_MAIN();
