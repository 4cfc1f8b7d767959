// The time loop: conservation of mass, momentum and energy of gas dynamics, second-order energy
// error of the leapfrog, and the time-step vote.

#include "shard/simulation/simulation.hpp"

#include <gtest/gtest.h>

#include <random>

#include "shard/case/case_reader.hpp"
#include "shard/materials/ideal_gas.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "support/lattice.hpp"

namespace shard {
namespace {

/// A 2D gas square with a Gaussian overpressure in the middle and a random velocity field: a
/// blast wave that expands into the free boundary.
Model<2> blast_model(double cfl, double end_time) {
  Model<2> model;
  model.particles = testing::lattice_particles<2>(24, 0.01, 1.3);
  auto& p = model.particles;
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const IdealGas gas({1.4});
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r2 = (p.x[i] - Vec<2>(0.12, 0.12)).squaredNorm();
    const double pressure = 1.0e5 * (1.0 + 4.0 * std::exp(-r2 / (0.03 * 0.03)));
    p.e[i] = gas.specific_energy_for_pressure(p.rho[i], pressure);
    p.v[i] = Vec<2>(5.0 * u(random), 5.0 * u(random));
  }
  model.materials = {{"air", std::make_shared<IdealGas>(IdealGasParameters{1.4})}};
  model.time_step.cfl = cfl;
  model.end_time = end_time;
  return model;
}

double energy_error(double cfl) {
  Simulation<2> simulation(blast_model(cfl, 2.0e-4));
  const double e0 = simulation.diagnostics().total_energy();
  while (!simulation.finished())
    simulation.step();
  return std::abs(simulation.diagnostics().total_energy() - e0) / e0;
}

TEST(Simulation, GasDynamicsConservesMassMomentumAndEnergy) {
  Simulation<2> simulation(blast_model(0.3, 2.0e-4));
  const auto start = simulation.diagnostics();
  while (!simulation.finished())
    simulation.step();
  const auto end = simulation.diagnostics();
  EXPECT_GT(simulation.step_index(), 30);
  EXPECT_DOUBLE_EQ(end.time, 2.0e-4);
  EXPECT_EQ(end.mass, start.mass);
  for (int d = 0; d < 2; ++d)
    EXPECT_LT(std::abs(end.momentum[d] - start.momentum[d]), 1e-12 * end.momentum_scale);
  // The blast has converted a good part of its internal energy to kinetic energy...
  EXPECT_GT(end.kinetic_energy, 3.0 * start.kinetic_energy);
  // ...and the total is conserved to the time-integration error.
  EXPECT_LT(std::abs(end.total_energy() - start.total_energy()), 1e-4 * start.total_energy());
}

TEST(Simulation, EnergyErrorIsSecondOrderInTheTimeStep) {
  // Measured relative errors: cfl 0.4: 9.7e-5, 0.2: 3.5e-5, 0.1: 1.0e-5, 0.05: 2.7e-6, i.e. the
  // ratio per halving tends to 4 (2.8, 3.5, 3.7): second order once dt is in the asymptotic range.
  const double coarse = energy_error(0.2);
  const double fine = energy_error(0.1);
  EXPECT_GT(coarse / fine, 3.0) << "coarse " << coarse << ", fine " << fine;
}

TEST(Simulation, TimeStepIsTheCourantLimitOfTheSlowestParticle) {
  auto model = blast_model(0.25, 1.0);
  Simulation<2> simulation(model);
  const auto& p = simulation.particles();
  double expected = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    // The signal speed with the particle's own motion (time_step.hpp).
    const double signal =
        p.c[i] + p.h[i] * std::abs(p.drho[i] / p.rho[i]) * (1.0 + 1.2 * 2.0) + p.v[i].norm();
    expected = std::min(expected, 0.25 * p.h[i] / signal);
  }
  const auto& vote = simulation.last_vote();
  EXPECT_EQ(vote.limit, TimeStepLimit::courant);
  EXPECT_DOUBLE_EQ(vote.dt, expected);
  EXPECT_EQ(p.id[vote.particle], vote.particle_id);
}

// A rubber block (the rubber preset: c0 = 852 m/s) thrown at 1e7 m/s onto its mirror image (a
// symmetry plane: two blocks colliding head on at 2e7 m/s). With the Courant step of c alone,
// dt = 0.3 h / c made it move 4.6 m (3500 h) in its first step, through the plane; with the
// particle's speed in the signal speed, no particle moves more than cfl h a step, and the
// collision turns the kinetic energy into internal energy with the total conserved. Measured:
// energy error 1.8e-3 of the initial total at 4e-10 s (43 steps; 43 % of the kinetic energy
// turned into heat) and at 9.1e-10 s (93 % turned; there the linear EOS's unbounded compression
// collapses the step and the guard stops the run); 1 % accepted.
TEST(Simulation, ARubberBlockAt1e7MetresPerSecondConservesEnergy) {
  const CaseSpec spec = read_case_string(R"(
[run]
dimension = 2
end_time = 4e-10

[[materials]]
name = "rubber"
preset = "rubber"

[[bodies]]
name = "block"
material = "rubber"
shape = { type = "box", min = [-0.005, 0.0005], max = [0.005, 0.0105] }
spacing = 0.001
velocity = [0.0, -1e7]

[[boundaries]]
type = "symmetry-plane"
point = [0.0, 0.0]
normal = [0.0, 1.0]
)",
                                         "rubber-block.toml");
  Simulation<2> simulation(build_model<2>(spec));
  const Diagnostics start = simulation.diagnostics();
  const double cfl = simulation.model().time_step.cfl;
  double largest_move = 0.0;  // the largest |v| dt / h of a step, over the run
  while (!simulation.finished()) {
    const auto& p = simulation.particles();
    double fastest = 0.0;  // 1/s, the largest |v| / h at the step's start
    for (std::size_t i = 0; i < p.size(); ++i)
      fastest = std::max(fastest, p.v[i].norm() / p.h[i]);
    simulation.step();
    largest_move = std::max(largest_move, fastest * simulation.last_vote().dt);
  }
  const Diagnostics end = simulation.diagnostics();
  EXPECT_LE(largest_move, cfl * (1.0 + 1e-12));
  EXPECT_LT(end.kinetic_energy, 0.8 * start.kinetic_energy);  // the collision has begun
  EXPECT_LT(std::abs(end.total_energy() - start.total_energy()), 1e-2 * start.total_energy())
      << "energy error " << (end.total_energy() - start.total_energy()) / start.total_energy();
}

TEST(Simulation, ReorderingKeepsParticleIdentity) {
  Simulation<2> simulation(blast_model(0.3, 1.0e-4));
  while (!simulation.finished())
    simulation.step();
  const auto& p = simulation.particles();
  std::vector<std::int64_t> ids(p.id.begin(), p.id.end());
  std::sort(ids.begin(), ids.end());
  for (std::size_t k = 0; k < ids.size(); ++k)
    ASSERT_EQ(ids[k], static_cast<std::int64_t>(k));
}

TEST(Simulation, UnknownFormulationIsRefused) {
  auto model = blast_model(0.3, 1.0e-4);
  model.formulation = static_cast<FormulationKind>(99);  // no such kind
  EXPECT_THROW(Simulation<2>{std::move(model)}, std::invalid_argument);
}

}  // namespace
}  // namespace shard
