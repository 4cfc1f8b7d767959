// One full time step of 3D standard SPH (ideal gas, Monaghan viscosity, variable h):
// particle-steps per second, 1e4 to 1e6 particles, 1 and 2 threads.

#include <benchmark/benchmark.h>
#include <omp.h>

#include "gas_lattice.hpp"
#include "shard/formulations/formulation.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard::bench {
namespace {

void BM_StandardSphStep3D(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Simulation<3> simulation(gas_cube(state.range(0)));
  simulation.step();  // warm-up: scratch arrays allocated once
  const long rebuilds_before = simulation.neighbour_rebuilds();
  const long steps_before = simulation.step_index();
  for (auto _ : state)
    simulation.step();
  state.counters["rebuilds/step"] =
      static_cast<double>(simulation.neighbour_rebuilds() - rebuilds_before) /
      static_cast<double>(simulation.step_index() - steps_before);
  report_throughput(state, simulation.particles().size(), simulation.pairs(), "particle-steps/s");
}
BENCHMARK(BM_StandardSphStep3D)->Apply(sizes_and_threads);

}  // namespace
}  // namespace shard::bench

namespace shard::bench {
namespace {

/// The pair loops alone: rates of 3D standard SPH on a fixed pair list (no neighbour rebuilds),
/// the hot loop the per-core throughput target of docs/architecture.md, "Performance rules" is
/// about.
void BM_StandardSphRates3D(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Simulation<3> simulation(gas_cube(state.range(0)));
  Particles<3> particles = simulation.particles();
  const PairList pairs = simulation.pairs();
  auto formulation = make_formulation<3>(FormulationKind::standard, FormulationSettings{});
  for (auto _ : state) {
    formulation->compute_rates(particles, pairs);
    benchmark::DoNotOptimize(particles.a.data());
  }
  report_throughput(state, particles.size(), pairs, "particle-steps/s");
}
BENCHMARK(BM_StandardSphRates3D)->Apply(sizes_and_threads);

}  // namespace
}  // namespace shard::bench
