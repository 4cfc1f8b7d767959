// One full time step of 3D stress-point SPH (formulations/stress_point.hpp): an elastic steel
// cube of n^3 cells, velocity particles on the nodes and stress particles at the 8 Gauss points
// of each cell, with a small random velocity field; particle-steps per second (both sets
// counted), 1 and 2 threads, without and with the zero-energy-mode viscosity (its default).

#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>

#include "gas_lattice.hpp"
#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/linear_eos.hpp"
#include "shard/preprocessor/staggered_fill.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard::bench {
namespace {

Model<3> steel_cube(int cells, bool hourglass) {
  constexpr double dx = 1.0e-3, rho0 = 7850.0;
  const auto fill = stagger_box<3>(Vec<3>::Zero(), Vec<3>::Constant(cells * dx), dx, 2);
  Model<3> model;
  model.formulation = FormulationKind::stress_point;
  model.formulation_settings.viscosity.type = ArtificialViscosityType::von_neumann_richtmyer;
  if (!hourglass) model.formulation_settings.stress_point_hourglass_viscosity = 0.0;
  Material steel;
  steel.name = "steel";
  steel.eos = std::make_shared<LinearEos>(LinearEosParameters{rho0, 160e9});
  steel.strength = std::make_shared<ElasticStrength>(ElasticParameters{80e9});
  steel.reference_density = rho0;
  model.materials = {steel};
  auto& p = model.particles;
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto add = [&](const Vec<3>& x, double volume, bool stress) {
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.x[i] = x;
    p.m[i] = rho0 * volume;
    p.rho[i] = rho0;
    p.T[i] = 293.0;
    p.stress_point[i] = stress ? 1 : 0;
    p.id[i] = static_cast<std::int64_t>(i);
    if (!stress) p.v[i] = Vec<3>(u(random), u(random), u(random));
  };
  for (std::size_t k = 0; k < fill.velocity_x.size(); ++k)
    add(fill.velocity_x[k], fill.velocity_volume[k], false);
  for (const Vec<3>& x : fill.stress_x)
    add(x, fill.stress_volume, true);
  model.end_time = 1.0;
  return model;
}

void BM_StressPointStep3D(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Simulation<3> simulation(steel_cube(static_cast<int>(state.range(0)), state.range(2) != 0));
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
BENCHMARK(BM_StressPointStep3D)
    ->ArgsProduct({{12, 24}, {1, 2}, {0, 1}})
    ->ArgNames({"cells", "threads", "hourglass"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace shard::bench
