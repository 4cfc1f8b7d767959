// The run's guards (simulation/run_guards.hpp) and the run loop's outcomes (simulation/run.hpp):
// each guard on a state that trips it and on one that does not, the diagnosis it gives, and the
// interrupt flag.

#include "shard/simulation/run_guards.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <limits>
#include <random>
#include <vector>

#include "shard/materials/ideal_gas.hpp"
#include "shard/materials/linear_eos.hpp"
#include "shard/simulation/run.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/lattice.hpp"

namespace shard {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A 2D ideal-gas square, 16 x 16 particles 1 cm apart, at 1 bar, converging on its centre at
/// `speed` m/s per 0.1 m: it compresses, so that its time step shrinks.
Model<2> converging_gas(double speed, double end_time) {
  Model<2> model;
  model.particles = testing::lattice_particles<2>(16, 0.01, 1.3);
  auto& p = model.particles;
  const IdealGas gas({1.4});
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.e[i] = gas.specific_energy_for_pressure(p.rho[i], 1.0e5);
    p.v[i] = -speed / 0.1 * (p.x[i] - Vec<2>(0.08, 0.08));
  }
  model.materials = {{"air", std::make_shared<IdealGas>(IdealGasParameters{1.4})}};
  model.body_names = {"square"};
  model.end_time = end_time;
  return model;
}

/// Runs to the end without observers; the outcome.
RunOutcome run_alone(Simulation<2>& simulation,
                     const volatile std::sig_atomic_t* interrupt = nullptr) {
  return run(simulation, std::span<Observer<2>* const>{}, interrupt);
}

TEST(ParticleFault, NamesTheFirstNonFiniteOrOutOfDomainField) {
  Particles<2> p = testing::lattice_particles<2>(2, 0.01, 1.3);
  for (std::size_t i = 0; i < p.size(); ++i)
    p.e[i] = 1.0e5;
  const EosDomain gas = IdealGas({1.4}).domain();
  EXPECT_FALSE(particle_fault(p, 0, gas));
  auto fault_after = [&](auto change) {
    Particles<2> q = p;
    change(q);
    return particle_fault(q, 0, gas);
  };
  EXPECT_EQ(fault_after([](auto& q) { q.x[0].y() = kNaN; }), GuardCriterion::non_finite_position);
  EXPECT_EQ(fault_after([](auto& q) { q.v[0].x() = INFINITY; }),
            GuardCriterion::non_finite_velocity);
  EXPECT_EQ(fault_after([](auto& q) { q.rho[0] = kNaN; }), GuardCriterion::non_finite_density);
  EXPECT_EQ(fault_after([](auto& q) { q.e[0] = -INFINITY; }), GuardCriterion::non_finite_energy);
  EXPECT_EQ(fault_after([](auto& q) { q.p[0] = kNaN; }), GuardCriterion::non_finite_stress);
  EXPECT_EQ(fault_after([](auto& q) { q.S[0](0, 1) = kNaN; }), GuardCriterion::non_finite_stress);
  EXPECT_EQ(fault_after([](auto& q) { q.rho[0] = -1.0; }), GuardCriterion::density_out_of_range);
  EXPECT_EQ(fault_after([](auto& q) { q.rho[0] = 0.0; }), GuardCriterion::density_out_of_range);
  // An ideal gas has no state below e = 0; an EOS without a lower bound takes any e.
  EXPECT_EQ(fault_after([](auto& q) { q.e[0] = -1.0; }), GuardCriterion::energy_out_of_range);
  Particles<2> cold = p;
  cold.e[0] = -1.0;
  EXPECT_FALSE(particle_fault(cold, 0, EosDomain{}));
  cold.e[0] = 0.0;
  EXPECT_FALSE(particle_fault(cold, 0, gas));
  // Several faults: the first in GuardCriterion's order.
  EXPECT_EQ(fault_after([](auto& q) {
              q.rho[0] = kNaN;
              q.v[0].y() = kNaN;
            }),
            GuardCriterion::non_finite_velocity);
}

TEST(RunGuards, AHealthyRunCompletes) {
  Simulation<2> simulation(converging_gas(20.0, 2.0e-4));
  const RunOutcome outcome = run_alone(simulation);
  EXPECT_EQ(outcome.status, RunStatus::completed);
  EXPECT_EQ(outcome.status_text(), "completed");
  EXPECT_GT(simulation.step_index(), 10);
}

TEST(RunGuards, ANonFiniteVelocityStopsTheRunWithADiagnosis) {
  Model<2> model = converging_gas(20.0, 2.0e-4);
  const std::size_t bad = 37;
  model.particles.v[bad].x() = kNaN;
  const std::int64_t id = model.particles.id[bad];
  Simulation<2> simulation(std::move(model));
  try {
    simulation.step();
    FAIL() << "the guard did not stop the step";
  } catch (const GuardStop& stop) {
    EXPECT_EQ(stop.trip().criterion, GuardCriterion::non_finite_velocity);
    EXPECT_EQ(simulation.particles().id[stop.trip().particle], id);
    const std::string what = stop.what();
    for (const std::string& part : std::vector<std::string>{
             "non-finite velocity: at step 0, t = 0 s", "particle id " + std::to_string(id),
             "of body 'square'", "material 'air'", "at x = (", "v = (nan",
             "rho = ", "e = ", "p = ", "c = ", "h = ", "neighbours"})
      EXPECT_NE(what.find(part), std::string::npos) << part << " not in: " << what;
  }
  // The state is the one the guard checked: no step was taken.
  EXPECT_EQ(simulation.step_index(), 0);
  // Through the run loop: stopped by the guard, with the diagnosis as the reason.
  Model<2> again = converging_gas(20.0, 2.0e-4);
  again.particles.v[bad].x() = kNaN;
  Simulation<2> second(std::move(again));
  const RunOutcome outcome = run_alone(second);
  EXPECT_EQ(outcome.status, RunStatus::stopped_by_guard);
  EXPECT_EQ(outcome.status_text().rfind("stopped by a guard: non-finite velocity", 0), 0u)
      << outcome.status_text();
}

/// The N of "N neighbours" in a guard's diagnosis.
std::size_t neighbours_named(const std::string& what) {
  const std::size_t end = what.rfind(" neighbours");
  const std::size_t begin = what.rfind(' ', end - 1) + 1;
  return std::stoul(what.substr(begin, end - begin));
}

/// The diagnosis of a run whose particle 37 has a non-finite velocity, in `formulation`.
std::string diagnosis_of_a_bad_velocity(FormulationKind formulation, std::size_t& listed) {
  Model<2> model = converging_gas(20.0, 2.0e-4);
  model.formulation = formulation;
  model.particles.v[37].x() = kNaN;
  Simulation<2> simulation(std::move(model));
  listed = simulation.pairs().pair_entries();
  try {
    simulation.step();
  } catch (const GuardStop& stop) {
    return stop.what();
  }
  ADD_FAILURE() << "the guard did not stop the step";
  return {};
}

// Total-Lagrangian SPH reads its bonds only: the Simulation keeps no pair list for it, and the
// diagnosis counts the particle's neighbours as the list would have had them.
TEST(RunGuards, WithoutAPairListTheDiagnosisCountsTheNeighboursAsTheListWould) {
  std::size_t standard_pairs = 0, tl_pairs = 0;
  const std::string standard =
      diagnosis_of_a_bad_velocity(FormulationKind::standard, standard_pairs);
  const std::string tl = diagnosis_of_a_bad_velocity(FormulationKind::total_lagrangian, tl_pairs);
  EXPECT_GT(standard_pairs, 0u);
  EXPECT_EQ(tl_pairs, 0u) << "a pair list kept for total-Lagrangian SPH";
  ASSERT_NE(standard.find(" neighbours"), std::string::npos) << standard;
  ASSERT_NE(tl.find(" neighbours"), std::string::npos) << tl;
  EXPECT_GT(neighbours_named(standard), 4u) << standard;
  EXPECT_EQ(neighbours_named(tl), neighbours_named(standard)) << tl;
}

TEST(RunGuards, AnEnergyOutsideTheEquationOfStatesDomainStopsTheRun) {
  Model<2> model = converging_gas(20.0, 2.0e-4);
  model.particles.e[5] = -10.0;  // an ideal gas below e = 0
  const std::int64_t id = model.particles.id[5];
  Simulation<2> simulation(std::move(model));
  try {
    simulation.step();
    FAIL() << "the guard did not stop the step";
  } catch (const GuardStop& stop) {
    EXPECT_EQ(stop.trip().criterion, GuardCriterion::energy_out_of_range);
    EXPECT_EQ(simulation.particles().id[stop.trip().particle], id);
  }
  // The same gas with e >= 0 everywhere runs (AHealthyRunCompletes).
}

/// The smallest dt / first dt over a run with the time-step guard off, before the end-time step.
double smallest_step_ratio(double speed, double end_time) {
  Model<2> model = converging_gas(speed, end_time);
  model.guards = {0.0, 0.0};
  Simulation<2> simulation(std::move(model));
  const double first = simulation.last_vote().dt;
  double smallest = 1.0;
  while (!simulation.finished()) {
    simulation.step();
    if (simulation.last_vote().limit != TimeStepLimit::end_time)
      smallest = std::min(smallest, simulation.last_vote().dt / first);
  }
  return smallest;
}

TEST(RunGuards, ATimeStepBelowTheFractionOfTheFirstStopsTheRun) {
  // The converging square compresses and heats: its step shrinks to `ratio` of the first.
  const double speed = 200.0, end_time = 3.0e-4;
  const double ratio = smallest_step_ratio(speed, end_time);
  ASSERT_LT(ratio, 0.9);
  {
    Model<2> model = converging_gas(speed, end_time);
    model.guards.min_time_step_fraction = 0.99 * ratio;
    Simulation<2> simulation(std::move(model));
    EXPECT_EQ(run_alone(simulation).status, RunStatus::completed);
  }
  Model<2> model = converging_gas(speed, end_time);
  model.guards.min_time_step_fraction = 1.01 * ratio;
  Simulation<2> simulation(std::move(model));
  const RunOutcome outcome = run_alone(simulation);
  EXPECT_EQ(outcome.status, RunStatus::stopped_by_guard);
  EXPECT_NE(outcome.reason.find("time step collapsed"), std::string::npos) << outcome.reason;
  EXPECT_NE(outcome.reason.find("run.min_time_step_fraction"), std::string::npos);
  EXPECT_NE(outcome.reason.find("particle id"), std::string::npos) << outcome.reason;
  EXPECT_LT(simulation.time(), end_time);
}

/// The largest |E - E0| / (K0 + |U0|) over a run with the energy guard off.
double largest_energy_error(double speed, double end_time) {
  Model<2> model = converging_gas(speed, end_time);
  model.guards = {0.0, 0.0};
  Simulation<2> simulation(std::move(model));
  const Diagnostics start = simulation.diagnostics();
  const double scale = start.kinetic_energy + std::abs(start.internal_energy);
  double largest = 0.0;
  while (!simulation.finished()) {
    simulation.step();
    largest = std::max(
        largest, std::abs(simulation.diagnostics().total_energy() - start.total_energy()) / scale);
  }
  return largest;
}

TEST(RunGuards, AnEnergyErrorAboveTheLimitStopsTheRun) {
  const double speed = 200.0, end_time = 3.0e-4;
  const double error = largest_energy_error(speed, end_time);
  ASSERT_GT(error, 1e-9);
  {
    Model<2> model = converging_gas(speed, end_time);
    model.guards = {0.0, 2.0 * error};
    Simulation<2> simulation(std::move(model));
    EXPECT_EQ(run_alone(simulation).status, RunStatus::completed);
  }
  Model<2> model = converging_gas(speed, end_time);
  model.guards = {0.0, 0.5 * error};
  Simulation<2> simulation(std::move(model));
  const RunOutcome outcome = run_alone(simulation);
  EXPECT_EQ(outcome.status, RunStatus::stopped_by_guard);
  EXPECT_NE(outcome.reason.find("total energy error"), std::string::npos) << outcome.reason;
  EXPECT_NE(outcome.reason.find("run.max_energy_error"), std::string::npos);
  // 0 turns the guard off.
  Model<2> off = converging_gas(speed, end_time);
  off.guards = {0.0, 0.0};
  Simulation<2> unguarded(std::move(off));
  EXPECT_EQ(run_alone(unguarded).status, RunStatus::completed);
}

/// Sets the interrupt flag after the given step, as a signal handler would during it.
class InterruptAfter final : public Observer<2> {
 public:
  InterruptAfter(long step, volatile std::sig_atomic_t& flag) : step_(step), flag_(flag) {}
  void on_step(const Simulation<2>& simulation) override {
    if (simulation.step_index() == step_) flag_ = SIGTERM;
  }
  void on_finish(const Simulation<2>&, const RunOutcome& outcome) override { told_ = outcome; }
  RunOutcome told_;

 private:
  long step_;
  volatile std::sig_atomic_t& flag_;
};

TEST(RunLoop, AnInterruptEndsTheRunAfterTheStepUnderWay) {
  volatile std::sig_atomic_t flag = 0;
  InterruptAfter observer(4, flag);
  Observer<2>* observers[] = {&observer};
  Simulation<2> simulation(converging_gas(20.0, 2.0e-4));
  const RunOutcome outcome = run(simulation, std::span<Observer<2>* const>(observers), &flag);
  EXPECT_EQ(outcome.status, RunStatus::interrupted);
  EXPECT_EQ(outcome.signal, SIGTERM);
  EXPECT_EQ(outcome.status_text(), "interrupted: SIGTERM");
  EXPECT_EQ(simulation.step_index(), 4);
  EXPECT_EQ(observer.told_.status, RunStatus::interrupted);  // the observers are told
}

}  // namespace
}  // namespace shard
