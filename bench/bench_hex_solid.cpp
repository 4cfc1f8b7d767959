// The explicit FE part's step (fe/hex_solid.hpp): a steel block of 40 x 40 x 40 one-point
// hexahedra (64 000 elements, 68 921 nodes) in free vibration from a smooth stretching velocity,
// elastic-plastic (von Mises), with the stiffness-form hourglass control and the bulk viscosity,
// timed on 1 and 2 threads in element-steps per second (docs/performance.md, "FE parts").

#include <benchmark/benchmark.h>
#include <omp.h>

#include <vector>

#include "shard/fe/hex_solid.hpp"
#include "shard/materials/material_library.hpp"

namespace shard::bench {
namespace {

HexSolid steel_block(int n) {
  HexMesh mesh = box_hex_mesh(n, n, n, 0.04, 0.04, 0.04);
  for (std::size_t k = 0; k < mesh.node_count(); ++k)
    mesh.v[k] = 10.0 * (mesh.X[k] - Vec<3>(0.02, 0.02, 0.02)) / 0.02;  // up to 10 m/s outward
  MaterialPreset steel = find_material_preset("4340-steel");
  std::vector<Material> materials{make_material(steel, "steel")};
  HexSolid part(std::move(mesh), materials, std::vector<std::int32_t>(n * n * n, 0));
  part.start();
  return part;
}

void BM_HexSolidStep(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  HexSolid part = steel_block(40);
  const double dt = part.stable_time_step();
  for (int k = 0; k < 10; ++k)
    part.step(dt);
  for (auto _ : state)
    part.step(dt);
  const double elements = static_cast<double>(part.mesh().element_count());
  state.counters["elements"] = elements;
  state.counters["element-steps/s"] =
      benchmark::Counter(elements, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_HexSolidStep)
    ->Arg(1)
    ->Arg(2)
    ->ArgNames({"threads"})
    ->Iterations(40)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace shard::bench
