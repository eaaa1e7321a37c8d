// Mesh generation benchmarks (budget: both meshes of DTMB 4119 at NC = 60, MR = 30 in
// under 50 ms). Run: build/tests/benchmarks/bench_mesh
#include <benchmark/benchmark.h>

#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace {

void BM_Dtmb4119BothMeshes(benchmark::State& state) {
  const hf::PropellerSurface s(hf::test::Dtmb4119());
  hf::MeshOptions o;
  o.chordwise_panels = static_cast<int>(state.range(0));
  o.spanwise_panels = static_cast<int>(state.range(1));
  std::size_t panels = 0, nodes = 0;
  for (auto _ : state) {
    const hf::PanelMesh pm = hf::BuildPanelMesh(s, o);
    const hf::SolidMesh sm = hf::BuildSolidMesh(s, pm, o);
    panels = pm.panels.size();
    nodes = sm.nodes.size();
    benchmark::DoNotOptimize(sm.nodes.data());
  }
  state.counters["panels"] = static_cast<double>(panels);
  state.counters["solid_nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_Dtmb4119BothMeshes)->Args({40, 20})->Args({60, 30})->Unit(benchmark::kMillisecond);

void BM_Dtmb4119JacobianCheck(benchmark::State& state) {
  const hf::PropellerSurface s(hf::test::Dtmb4119());
  hf::MeshOptions o;
  o.chordwise_panels = 60;
  o.spanwise_panels = 30;
  const hf::PanelMesh pm = hf::BuildPanelMesh(s, o);
  const hf::SolidMesh sm = hf::BuildSolidMesh(s, pm, o);
  for (auto _ : state) benchmark::DoNotOptimize(hf::CheckJacobians(sm).min_det);
}
BENCHMARK(BM_Dtmb4119JacobianCheck)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
