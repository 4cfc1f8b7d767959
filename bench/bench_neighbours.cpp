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
  report_throughput(state, p.size(), search.pairs(), "particles/s");
}
BENCHMARK(BM_NeighbourBuild3D)->Apply(sizes_and_threads);

}  // namespace
}  // namespace shard::bench
