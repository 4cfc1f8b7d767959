// What the energy balance's boundary work costs a step with walls or prescribed velocities
// (boundaries/constraint_work.hpp): the velocities copied before a constraint and the sum
// m (v' - v) . v' after it, twice a step. Particles per second of one such pass; against
// BM_StandardSphStep3D's particle-steps per second it gives the share of a step.

#include <benchmark/benchmark.h>
#include <omp.h>

#include <vector>

#include "gas_lattice.hpp"
#include "shard/boundaries/constraint_work.hpp"

namespace shard::bench {
namespace {

void BM_ConstraintWork3D(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const Model<3> model = gas_cube(state.range(0));
  Particles<3> p = model.particles;
  std::vector<Vec<3>> before;
  before.reserve(p.size());
  double work = 0.0;
  for (auto _ : state) {
    before.assign(p.v.begin(), p.v.end());
    p.v[0][0] += 1e-9;  // a constraint's change, so the sum is not of zeros alone
    work += constraint_work<3>(p, before, p.v);
    benchmark::DoNotOptimize(work);
  }
  state.counters["particles"] = static_cast<double>(p.size());
  state.counters["particles/s"] =
      benchmark::Counter(static_cast<double>(p.size()) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ConstraintWork3D)->Apply(sizes_and_threads);

}  // namespace
}  // namespace shard::bench
