// Google Benchmark: assembly, factorisation and the 10 lowest modes of one-layer Hex20R plate
// meshes of about 15,000 and 60,000 DOFs (issue 3 performance target: < 0.5 s and < 3 s on one
// core). Run: OMP_NUM_THREADS=1 ./bench_fem_modal
#include <benchmark/benchmark.h>

#include "solver/fem/assembler.hpp"
#include "solver/fem/box_mesh.hpp"
#include "solver/fem/modal.hpp"

namespace {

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

const hf::IsotropicMaterial kAlu(75e9, 0.33, 2800.0);

// n = 30 -> ~15,000 DOFs; n = 60 -> ~60,000 DOFs.
void BM_AssembleStiffness(benchmark::State& state) {
  const hf::SolidMesh mesh = Plate(static_cast<int>(state.range(0)));
  const hf::Assembler as(mesh, kAlu);
  for (auto _ : state) benchmark::DoNotOptimize(as.Stiffness());
  state.counters["dofs"] = as.dofs().num_free();
}

void BM_Factorize(benchmark::State& state) {
  const hf::SolidMesh mesh = Plate(static_cast<int>(state.range(0)));
  const hf::Assembler as(mesh, kAlu);
  const hf::SparseMatrix K = as.Stiffness();
  for (auto _ : state) {
    hf::CholmodLlt llt;
    benchmark::DoNotOptimize(llt.Compute(K));
  }
  state.counters["dofs"] = as.dofs().num_free();
}

void BM_TenModes(benchmark::State& state) {
  const hf::SolidMesh mesh = Plate(static_cast<int>(state.range(0)));
  const hf::Assembler as(mesh, kAlu);
  const hf::SparseMatrix K = as.Stiffness(), M = as.Mass();
  for (auto _ : state) {
    const hf::ModalResult r = hf::SolveModal(K, M, {.num_modes = 10});
    if (!r.status.ok()) state.SkipWithError(r.status.message.c_str());
    benchmark::DoNotOptimize(r.eigenvalues.data());
  }
  state.counters["dofs"] = as.dofs().num_free();
}

}  // namespace

BENCHMARK(BM_AssembleStiffness)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Factorize)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TenModes)->Arg(30)->Arg(60)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
