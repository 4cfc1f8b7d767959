// docs/validation.md, case E3: the cost of contact in a 3D impact step. Two elastic steel blocks,
// 32 x 16 x 16 particles each (16 384 in all, 1 mm spacing), meet face on at 2 x 50 m/s; the steps
// are timed while the faces are loaded (after the first contact force, for 100 steps: the contact
// lasts 2 L / c_L = 10.8 us, about 170 steps). Three set-ups of the same bodies:
//   contact:       two continua with [[contacts]] (the contact pairs are listed in the SPH
//                  search's cell pass, contact/body_contact.hpp adds the forces),
//   no_interaction: two continua without contact (the blocks pass through each other: the
//                  baseline that contact adds to),
//   one_continuum: one continuum (SPH sums across the interface).
// The presentation reports about 10 % extra CPU time for contact in 3D.

#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "gas_lattice.hpp"
#include "shard/case/case_reader.hpp"
#include "shard/contact/body_contact.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard::bench {
namespace {

enum class Interface { contact, no_interaction, one_continuum };

std::string blocks_case(Interface interface) {
  const std::string continuum =
      interface == Interface::one_continuum ? "continuum = \"steel\"\n" : "";
  std::string text = R"(
[run]
dimension = 3
end_time = 1.0
[[materials]]
name = "steel"
eos = "linear"
strength = "elastic"
parameters = { density = 7850, linear.bulk_modulus = 1.75e11, elastic.shear_modulus = 8.077e10 }
[[bodies]]
name = "left"
material = "steel"
shape = { type = "box", min = [-0.0325, 0.0, 0.0], max = [-0.0005, 0.016, 0.016] }
spacing = 1.0e-3
velocity = [50.0, 0.0, 0.0]
)" + continuum + R"(
[[bodies]]
name = "right"
material = "steel"
shape = { type = "box", min = [0.0005, 0.0, 0.0], max = [0.0325, 0.016, 0.016] }
spacing = 1.0e-3
velocity = [-50.0, 0.0, 0.0]
)" + continuum;
  if (interface == Interface::contact) text += "[[contacts]]\nbodies = [\"left\", \"right\"]\n";
  return text;
}

void BM_ImpactStep3D(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const auto interface = static_cast<Interface>(state.range(0));
  Simulation<3> simulation(build_model<3>(read_case_string(blocks_case(interface), "bench.toml")));
  // Step until the faces are loaded: 1 mm of gap closes at 100 m/s in 10 us (about 150 steps);
  // the same number of steps for every set-up, so that all time the same stage of the impact.
  for (int k = 0; k < 170; ++k)
    simulation.step();
  for (auto _ : state)
    simulation.step();
  state.counters["contact pairs"] = static_cast<double>(simulation.contact_pairs().pair_entries());
  state.counters["contact force"] =
      simulation.package<BodyContact<3>>().empty()
          ? 0.0
          : -simulation.package<BodyContact<3>>().interaction_forces()[0][0];
  report_throughput(state, simulation.particles().size(), simulation.pairs(), "particle-steps/s");
}
BENCHMARK(BM_ImpactStep3D)
    ->ArgsProduct({{0, 1, 2}, {1, 2}})
    ->ArgNames({"interface", "threads"})
    ->Iterations(100)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The contact package's own work in the same state: BodyContact::add_rates over the contact
/// pairs of the contact set-up above, to compare with its whole step (less noisy than the
/// difference of two step timings on a shared machine).
void BM_ContactForces3D(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Simulation<3> simulation(
      build_model<3>(read_case_string(blocks_case(Interface::contact), "bench.toml")));
  for (int k = 0; k < 170; ++k)
    simulation.step();
  Particles<3> particles = simulation.particles();
  BodyContact<3> contact = simulation.package<BodyContact<3>>();
  const PairList pairs = simulation.contact_pairs();
  for (auto _ : state) {
    contact.add_rates(particles, pairs, simulation.last_vote().dt);
    benchmark::DoNotOptimize(particles.a.data());
  }
  state.counters["contact pairs"] = static_cast<double>(pairs.pair_entries());
  report_throughput(state, particles.size(), simulation.pairs(), "particle-steps/s");
}
BENCHMARK(BM_ContactForces3D)
    ->ArgsProduct({{1, 2}})
    ->ArgNames({"threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace shard::bench
