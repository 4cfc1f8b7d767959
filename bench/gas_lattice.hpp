#pragma once
// A 3D ideal-gas cube on a cubic lattice with a small random velocity field: the benchmark
// workload (about 60-75 neighbours per particle at h = 1.3 dx).

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "shard/materials/ideal_gas.hpp"
#include "shard/neighbours/pair_list.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/simulation/model.hpp"

namespace shard::bench {

inline Model<3> gas_cube(long particles) {
  const int n = static_cast<int>(std::lround(std::cbrt(static_cast<double>(particles))));
  const double dx = 1.0e-3;
  const auto fill = fill_box<3>(Vec<3>::Zero(), Vec<3>::Constant(n * dx), dx);
  Model<3> model;
  auto& p = model.particles;
  p.resize(fill.x.size());
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const IdealGas gas({1.4});
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = fill.x[i];
    p.v[i] = Vec<3>(u(random), u(random), u(random));
    p.m[i] = 1.0 * fill.particle_volume;
    p.rho[i] = 1.0;
    p.e[i] = gas.specific_energy_for_pressure(1.0, 1.0e5);
    p.id[i] = static_cast<std::int64_t>(i);
  }
  model.materials = {{"air", std::make_shared<IdealGas>(IdealGasParameters{1.4})}};
  model.end_time = 1.0;
  return model;
}

/// The counters every benchmark reports: particle count, listed neighbours per particle and the
/// throughput, per iteration one pass over all particles (`rate_name`: "particle-steps/s" or
/// "particles/s").
inline void report_throughput(benchmark::State& state, std::size_t particles, const PairList& pairs,
                              const char* rate_name) {
  const double n = static_cast<double>(particles);
  state.counters["particles"] = n;
  state.counters["neighbours"] = static_cast<double>(pairs.pair_entries()) / n;
  state.counters[rate_name] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/// The sizes and thread counts of docs/architecture.md, "Performance rules": 1e4 to 1e6 particles,
/// 1 and 2 threads.
inline void sizes_and_threads(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
      ->ArgNames({"n", "threads"})
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

}  // namespace shard::bench
