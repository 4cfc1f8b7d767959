// One full time step of 3D total-Lagrangian SPH (formulations/total_lagrangian.hpp): a cube of the
// Taylor bar's copper (preset taylor-bar-copper: elastic-plastic, linear EOS) on a cubic lattice,
// Monaghan viscosity (alpha 0.2, beta 0.5, as samples/taylor-bar), with a uniform compression
// plus a small random velocity field; particle-steps per second, 1e4 and 1e5 particles, 1 and 2
// threads, with the hourglass control's elastic spring (plastic = 0) and, with every particle
// already past the plastic threshold, its viscous control in plastic flow (plastic = 1, the
// Taylor bar's foot).

#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>

#include "gas_lattice.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard::bench {
namespace {

Model<3> copper_cube(long particles, bool plastic) {
  const int n = static_cast<int>(std::lround(std::cbrt(static_cast<double>(particles))));
  const double dx = 1.0e-3;
  const auto fill = fill_box<3>(Vec<3>::Zero(), Vec<3>::Constant(n * dx), dx);
  const MaterialPreset& copper = find_material_preset("taylor-bar-copper");
  Model<3> model;
  model.formulation = FormulationKind::total_lagrangian;
  model.formulation_settings.viscosity.monaghan = {0.2, 0.5};
  model.formulation_settings.plastic_hourglass = PlasticHourglass::viscous;
  Material material;
  material.name = copper.name;
  material.eos = make_equation_of_state(copper);
  material.strength = make_strength_model(copper);
  material.reference_density = copper.density;
  model.materials = {material};
  auto& p = model.particles;
  p.resize(fill.x.size());
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec<3> centre = Vec<3>::Constant(0.5 * n * dx);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = fill.x[i];
    // 1e4 / s of compression: the viscosity acts on every bond, as in an impact.
    p.v[i] = -1.0e4 * (fill.x[i] - centre) + Vec<3>(u(random), u(random), u(random));
    p.m[i] = copper.density * fill.particle_volume;
    p.rho[i] = copper.density;
    p.T[i] = copper.initial_temperature;
    p.eps_p[i] = plastic ? 0.01 : 0.0;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  model.end_time = 1.0;
  return model;
}

void BM_TotalLagrangianStep3D(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Simulation<3> simulation(copper_cube(state.range(0), state.range(2) != 0));
  simulation.step();  // warm-up: the reference configuration and the scratch arrays
  for (auto _ : state)
    simulation.step();
  report_throughput(state, simulation.particles().size(), simulation.pairs(), "particle-steps/s");
}
BENCHMARK(BM_TotalLagrangianStep3D)
    ->ArgsProduct({{10000, 100000}, {1, 2}, {0, 1}})
    ->ArgNames({"n", "threads", "plastic"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace shard::bench
