// Neighbour search: cell list + CSR pair list build, 3D, 1e4 to 1e6 particles, 1 and 2 threads.

#include <benchmark/benchmark.h>
#include <omp.h>

#include "gas_lattice.hpp"
#include "shard/neighbours/neighbour_search.hpp"

namespace shard::bench {
namespace {

void BM_NeighbourBuild3D(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  auto model = gas_cube(state.range(0));
  auto& p = model.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    p.h[i] = 1.3e-3;
  NeighbourSearch<3> search;
  for (auto _ : state) {
    search.rebuild(p);
    benchmark::DoNotOptimize(search.pairs().neighbours.data());
  }
  const double n = static_cast<double>(p.size());
  state.counters["particles"] = n;
  state.counters["neighbours"] = static_cast<double>(search.pairs().pair_entries()) / n;
  state.counters["particles/s"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_NeighbourBuild3D)
    ->ArgsProduct({{10000, 100000, 1000000}, {1, 2}})
    ->ArgNames({"n", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace shard::bench
