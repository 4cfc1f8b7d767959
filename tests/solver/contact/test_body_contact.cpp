// The contact package in a running Simulation (contact/body_contact.hpp): two particles that
// bounce off each other conserve momentum to round-off and energy (kinetic + contact potential)
// to the time integration's accuracy; friction heats what it takes from the sliding; and two
// identical elastic bars that collide end on follow the exact solution of uniaxial strain: each
// carries a compression wave of stress rho c_L V (V the impact speed of each bar) to its free end
// and back, so the contact lasts 2 L / c_L and the bars leave with their velocities reversed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "shard/contact/body_contact.hpp"
#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/linear_eos.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/preprocessor/staggered_fill.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

constexpr double rho0 = 7850.0, K = 1.75e11, G = 8.077e10;  // steel

Material steel() {
  return {"steel", std::make_shared<LinearEos>(LinearEosParameters{rho0, K}),
          std::make_shared<ElasticStrength>(ElasticParameters{G}), rho0};
}

/// Two single-particle bodies (separate continua) of a 2D unit-volume lattice cell (dp = 1 mm),
/// at x_a and x_b with velocities v_a and v_b, in contact.
Model<2> two_particles(const Vec<2>& x_a, const Vec<2>& v_a, const Vec<2>& x_b, const Vec<2>& v_b,
                       CoulombFriction friction = {}) {
  Model<2> model;
  auto& p = model.particles;
  p.resize(2);
  const double dp = 1e-3;
  p.x = {x_a, x_b};
  p.v = {v_a, v_b};
  for (int i = 0; i < 2; ++i) {
    p.m[i] = rho0 * dp * dp;
    p.rho[i] = rho0;
    p.body[i] = p.continuum[i] = i;
    p.id[i] = i;
  }
  model.materials = {steel()};
  model.body_names = {"a", "b"};
  model.formulation_settings.viscosity.monaghan = {0.0, 0.0};
  ContactDefinition contact;
  contact.body_a = 0;
  contact.body_b = 1;
  contact.friction = friction;
  model.contacts = {contact};
  model.end_time = 6e-5;  // they meet after about 15 us (V = 50 m/s) and part again
  return model;
}

TEST(BodyContact, TwoParticlesBounceBackWithTheirKineticEnergy) {
  const double V = 50.0;
  Simulation<2> simulation(
      two_particles(Vec<2>(-1.5e-3, 0), Vec<2>(V, 0), Vec<2>(1.5e-3, 0), Vec<2>(-V, 0)));
  const Diagnostics start = simulation.diagnostics();
  double closest = 1.0, largest_energy_error = 0.0, largest_contact_energy = 0.0;
  while (!simulation.finished()) {
    simulation.step();
    const auto& p = simulation.particles();
    closest = std::min(closest, (p.x[0] - p.x[1]).norm());
    const Diagnostics d = simulation.diagnostics();
    largest_contact_energy =
        std::max(largest_contact_energy, simulation.package<BodyContact<2>>().energy());
    largest_energy_error =
        std::max(largest_energy_error,
                 std::abs(d.total_energy() - start.total_energy()) / start.kinetic_energy);
    EXPECT_NEAR(d.momentum[0], 0.0, 1e-15 * d.momentum_scale);
  }
  const auto& p = simulation.particles();
  std::printf(
      "closest approach %.4g dp, largest contact energy %.6g of the kinetic %.6g J/m, velocity "
      "after %.6g m/s, largest energy error %.2e\n",
      closest / 1e-3, largest_contact_energy, start.kinetic_energy, p.v[0][0],
      largest_energy_error);
  // At the closest approach they stand still: all the kinetic energy is in the contact (to the
  // step's resolution of the turning point).
  EXPECT_NEAR(largest_contact_energy, start.kinetic_energy, 1e-3 * start.kinetic_energy);
  EXPECT_GT(closest, 0.5e-3) << "no interpenetration below half a spacing";
  // Out of reach again (2 h_c = 2.6 mm): the contact energy is given back.
  ASSERT_GT((p.x[0] - p.x[1]).norm(), 2.6e-3);
  EXPECT_NEAR(p.v[0][0], -V, 1e-3 * V);
  EXPECT_NEAR(p.v[1][0], V, 1e-3 * V);
  EXPECT_LT(largest_energy_error, 1e-3) << "kinetic + contact energy, leapfrog accuracy";
  EXPECT_EQ(p.v[0][1], 0.0) << "a central force";
}

TEST(BodyContact, FrictionTurnsSlidingIntoHeatAndConservesEnergy) {
  // An oblique meeting: a closing speed of 20 m/s and a sliding speed of 40 m/s.
  Simulation<2> simulation(two_particles(Vec<2>(-1.5e-3, -1e-3), Vec<2>(10, 20),
                                         Vec<2>(1.5e-3, 1e-3), Vec<2>(-10, -20),
                                         CoulombFriction{0.3, 0.3, 0.0}));
  const Diagnostics start = simulation.diagnostics();
  while (!simulation.finished())
    simulation.step();
  const Diagnostics end = simulation.diagnostics();
  const auto& p = simulation.particles();
  std::printf("sliding velocity after %.5g m/s (40 before), heat %.4g J/m of %.4g J/m\n",
              (p.v[0] - p.v[1])[1], end.internal_energy, start.kinetic_energy);
  EXPECT_LT((p.v[0] - p.v[1])[1], 40.0 - 0.1) << "friction slowed the sliding";
  EXPECT_GT(end.internal_energy, 1e-2 * start.kinetic_energy) << "and heated the particles";
  EXPECT_NEAR(end.total_energy(), start.total_energy(), 1e-3 * start.kinetic_energy);
  EXPECT_NEAR(end.momentum[0], 0.0, 1e-15 * end.momentum_scale);
  EXPECT_NEAR(end.momentum[1], 0.0, 1e-15 * end.momentum_scale);
}

struct BarCollision {
  double contact_time = 0.0;       ///< s, while the interface stress exceeds rho c_L V / 2
  double interface_stress = 0.0;   ///< Pa, mean over the middle 80 % of the contact
  double rebound_velocity = 0.0;   ///< m/s, the left bar's mean velocity at the end (-V exact)
  double energy_error = 0.0;       ///< largest |E - E0| / E0 over the run
  double momentum_error = 0.0;     ///< largest |P| / sum m|v|
  double closest = 0.0;            ///< m, closest approach of particles of the two bars
  long contact_limited_steps = 0;  ///< steps whose time step the contact's Courant limit set
  /// Stress-point bars: the farthest a stress particle got past its bar's face node (m, <= 0
  /// while every stress particle stays inside its bar).
  double stress_particle_overshoot = -1.0;
};

/// Two 1D elastic bars of length L at +-V, dp = L / 100; Monaghan alpha; the potential's exponent
/// n. Collocated bars have their particles at the cell centres, the faces dp apart; stress-point
/// bars (`stress_point`: velocity particles on the cells' nodes, stress particles at the centres,
/// the von Neumann-Richtmyer viscosity instead of Monaghan's) have their face nodes 2 dp apart,
/// as far as the collocated bars' end particles.
BarCollision collide_bars(double alpha, double V = 10.0, double n = 4.0,
                          std::optional<double> stiffness = std::nullopt,
                          bool stress_point = false) {
  const double L = 0.1, dp = 1e-3;
  Model<1> model;
  auto& p = model.particles;
  for (int bar = 0; bar < 2; ++bar) {
    Particles<1> added;
    const auto add = [&](double x, double volume, bool stress) {
      const std::size_t i = added.size();
      added.resize(i + 1);
      added.x[i][0] = x;
      added.v[i][0] = bar == 0 ? V : -V;
      added.m[i] = rho0 * volume;
      added.rho[i] = rho0;
      added.stress_point[i] = stress ? 1 : 0;
      added.body[i] = added.continuum[i] = bar;
      added.id[i] = static_cast<std::int64_t>(p.size() + i);
    };
    if (stress_point) {
      const double lo = bar == 0 ? -L - dp : dp;
      const auto fill = stagger_box<1>(Vec<1>(lo), Vec<1>(lo + L), dp);
      for (std::size_t k = 0; k < fill.velocity_x.size(); ++k)
        add(fill.velocity_x[k][0], fill.velocity_volume[k], false);
      for (const Vec<1>& x : fill.stress_x)
        add(x[0], fill.stress_volume, true);
    } else {
      const double lo = bar == 0 ? -L - 0.5 * dp : 0.5 * dp;
      const auto fill = fill_box<1>(Vec<1>(lo), Vec<1>(lo + L), dp);
      for (const Vec<1>& x : fill.x)
        add(x[0], fill.particle_volume, false);
    }
    p.append(added);
  }
  if (stress_point) {
    model.formulation = FormulationKind::stress_point;
    model.formulation_settings.viscosity.type = ArtificialViscosityType::von_neumann_richtmyer;
  }
  model.materials = {steel()};
  model.body_names = {"left", "right"};
  model.formulation_settings.viscosity.monaghan = {alpha, 0.0};
  model.contacts = {ContactDefinition{0, 1}};
  model.contacts[0].exponent = n;
  model.contacts[0].stiffness = stiffness;
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  model.end_time = 4.0 * L / c_L;

  Simulation<1> simulation(std::move(model));
  const Diagnostics start = simulation.diagnostics();
  BarCollision result;
  result.closest = 1.0;
  double first = -1.0, last = -1.0;
  std::vector<std::pair<double, double>> history;
  while (!simulation.finished()) {
    simulation.step();
    const double force =
        -simulation.package<BodyContact<1>>().interaction_forces()[0][0];  // on the left bar
    if (force > 0.5 * rho0 * c_L * V) {
      if (first < 0.0) first = simulation.time();
      last = simulation.time();
    }
    history.emplace_back(simulation.time(), force);
    if (simulation.last_vote().limit == TimeStepLimit::contact) ++result.contact_limited_steps;
    const Diagnostics d = simulation.diagnostics();
    result.energy_error =
        std::max(result.energy_error,
                 std::abs(d.total_energy() - start.total_energy()) / start.total_energy());
    result.momentum_error =
        std::max(result.momentum_error, std::abs(d.momentum[0]) / d.momentum_scale);
    const auto& q = simulation.particles();
    double left_face = -1.0, right_face = 1.0, left_stress = -1.0, right_stress = 1.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      double& left = q.stress_point[i] != 0 ? left_stress : left_face;
      double& right = q.stress_point[i] != 0 ? right_stress : right_face;
      if (q.body[i] == 0) left = std::max(left, q.x[i][0]);
      if (q.body[i] == 1) right = std::min(right, q.x[i][0]);
    }
    result.closest = std::min(result.closest, right_face - left_face);
    if (stress_point)
      result.stress_particle_overshoot = std::max(
          {result.stress_particle_overshoot, left_stress - left_face, right_face - right_stress});
  }
  result.contact_time = last - first;  // while the stress exceeds half of rho c_L V
  int samples = 0;
  for (const auto& [t, force] : history) {
    if (t > first + 0.1 * result.contact_time && t < last - 0.1 * result.contact_time) {
      result.interface_stress += force;  // 1D: the force per unit area is the stress
      ++samples;
    }
  }
  result.interface_stress /= samples;
  double momentum = 0.0, mass = 0.0;
  const auto& q = simulation.particles();
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.body[i] != 0 || q.stress_point[i] != 0) continue;  // stress particles carry no momentum
    momentum += q.m[i] * q.v[i][0];
    mass += q.m[i];
  }
  result.rebound_velocity = momentum / mass;
  return result;
}

// The contact time is the time the interface stress exceeds half of rho c_L V (the width of the
// force pulse at half its exact height): the potential contact is diffuse (it acts from 2 h_c on),
// so its first and last touch are not sharp. At an impact Mach number V / c_L = 0.017 (100 m/s in
// steel) the interface is as stiff as the bars; at 0.0017 (10 m/s) the contact pressure rho c_L V
// holds the bars 1.5 spacings apart, where the potential is softer than the material, and the
// stress plateau is lower (measured 0.88 rho c_L V; the pulse width and rebound stay within 4 %).
TEST(BodyContact, TwoElasticBarsCollideAsTheExactSolutionSays) {
  const double L = 0.1, dp = 1e-3;
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  for (const double V : {100.0, 10.0}) {
    const BarCollision bars = collide_bars(1.0, V);
    std::printf(
        "V = %g m/s: contact time %.4g us (exact %.4g), interface stress %.4g Pa (exact %.4g), "
        "rebound %.4g m/s (exact %.4g), closest approach %.3g dp, energy error %.2e, momentum "
        "error %.2e\n",
        V, bars.contact_time * 1e6, 2e6 * L / c_L, bars.interface_stress, rho0 * c_L * V,
        bars.rebound_velocity, -V, bars.closest / dp, bars.energy_error, bars.momentum_error);
    // The tolerances of docs/validation.md, case E2: contact time and rebound within 5 %; the
    // stress too at 100 m/s.
    EXPECT_NEAR(bars.contact_time, 2.0 * L / c_L, 0.05 * 2.0 * L / c_L) << V;
    EXPECT_NEAR(bars.rebound_velocity, -V, 0.05 * V) << V;
    EXPECT_NEAR(bars.interface_stress, rho0 * c_L * V, (V > 50 ? 0.05 : 0.15) * rho0 * c_L * V)
        << V;
    EXPECT_GT(bars.closest, 0.5 * dp) << V;
    EXPECT_LT(bars.momentum_error, 1e-13) << V;
    EXPECT_LT(bars.energy_error, 3e-3) << "kinetic + internal + contact energy, V = " << V;
  }
}

// The contact's own Courant limit: with the stiffness rule it hardly ever sets the step (the
// rule's modulus is the bars' rho c^2, so it equals the material's Courant step up to the
// difference of h_c and the particles' current h: measured 1 step of about 800); with a stiffness
// 100 times the rule's it sets the step while the bars touch, and the collision stays stable and
// as accurate.
TEST(BodyContact, AStifferContactLimitsTheTimeStepItself) {
  const double L = 0.1, V = 100.0;
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  const BarCollision rule = collide_bars(1.0, V);
  EXPECT_LE(rule.contact_limited_steps, 8) << "at most 1 % of the steps";
  const double rule_stiffness =
      contact_stiffness_rule<1>(rho0 * c_L * c_L, 4.0, 1e-3, 1.3e-3, Kernel<1>());
  const BarCollision stiff = collide_bars(1.0, V, 4.0, 100.0 * rule_stiffness);
  EXPECT_GT(stiff.contact_limited_steps, 10 * std::max(rule.contact_limited_steps, 1L));
  std::printf(
      "stiffness x100: %ld steps limited by the contact, contact time %.4g us (exact %.4g), "
      "rebound %.4g m/s, energy error %.2e, closest %.3g dp\n",
      stiff.contact_limited_steps, stiff.contact_time * 1e6, 2e6 * L / c_L, stiff.rebound_velocity,
      stiff.energy_error, stiff.closest / 1e-3);
  EXPECT_LT(stiff.energy_error, 3e-3);
  EXPECT_NEAR(stiff.rebound_velocity, -V, 0.05 * V);
  EXPECT_NEAR(stiff.contact_time, 2.0 * L / c_L, 0.05 * 2.0 * L / c_L);
}

// Stress-point bars (Vignjevic, Campbell & Libersky 2000: the velocity particles on the faces
// meet through the contact; the stress particles follow them): the same exact solution. The
// stress particles take the contact's forces on their velocity particles through the
// formulation's complete_rates; when they did not, the end stress particle ran on at V while its
// face node was stopped.
TEST(BodyContact, StressPointBarsCollideAsTheExactSolutionSays) {
  const double L = 0.1, dp = 1e-3, V = 100.0;
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  const BarCollision bars = collide_bars(0.0, V, 4.0, std::nullopt, true);
  std::printf(
      "stress-point, V = %g m/s: contact time %.4g us (exact %.4g), interface stress %.4g Pa "
      "(exact %.4g), rebound %.4g m/s (exact %.4g), closest approach %.3g dp, stress particles "
      "%.3g dp inside the face nodes at least, energy error %.2e, momentum error %.2e\n",
      V, bars.contact_time * 1e6, 2e6 * L / c_L, bars.interface_stress, rho0 * c_L * V,
      bars.rebound_velocity, -V, bars.closest / dp, -bars.stress_particle_overshoot / dp,
      bars.energy_error, bars.momentum_error);
  EXPECT_NEAR(bars.contact_time, 2.0 * L / c_L, 0.05 * 2.0 * L / c_L);
  EXPECT_NEAR(bars.rebound_velocity, -V, 0.05 * V);
  EXPECT_NEAR(bars.interface_stress, rho0 * c_L * V, 0.05 * rho0 * c_L * V);
  EXPECT_GT(bars.closest, 0.5 * dp);
  EXPECT_LT(bars.stress_particle_overshoot, -0.25 * dp) << "the end stress particles stay inside";
  EXPECT_LT(bars.momentum_error, 1e-13);
  EXPECT_LT(bars.energy_error, 3e-3);
}

}  // namespace
}  // namespace shard
