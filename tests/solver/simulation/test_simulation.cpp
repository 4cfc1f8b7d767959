// The time loop: conservation of mass, momentum and energy of gas dynamics, second-order energy
// error of the leapfrog, and the time-step vote.

#include "shard/simulation/simulation.hpp"

#include <gtest/gtest.h>

#include <random>

#include "shard/materials/ideal_gas.hpp"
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
    const double signal = p.c[i] + p.h[i] * std::abs(p.drho[i] / p.rho[i]) * (1.0 + 1.2 * 2.0);
    expected = std::min(expected, 0.25 * p.h[i] / signal);
  }
  const auto& vote = simulation.last_vote();
  EXPECT_EQ(vote.limit, TimeStepLimit::courant);
  EXPECT_DOUBLE_EQ(vote.dt, expected);
  EXPECT_EQ(p.id[vote.particle], vote.particle_id);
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
