// Rigid planes (boundaries/rigid_plane.hpp): the velocity constraint against hand-computed
// values (normal velocity to reach the plane exactly, Coulomb reduction of the tangential
// velocity, moving planes), and an elastic bar striking a rigid wall in uniaxial strain, whose
// exact solution (a wave of stress rho c V running to the free end and back) gives the wall
// stress rho c_L V, the contact time 2 L / c_L and the rebound at V [computed].
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "shard/boundaries/rigid_plane.hpp"
#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/linear_eos.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

/// One 2D particle of unit volume at x with velocity v (it touches a plane at offset 0.5 m).
Particles<2> one_particle(const Vec<2>& x, const Vec<2>& v) {
  Particles<2> p;
  p.resize(1);
  p.x[0] = x;
  p.v[0] = v;
  p.m[0] = 1.0;
  p.rho[0] = 1.0;
  p.h[0] = 1.0;
  return p;
}

TEST(RigidPlane, TheDriftEndsExactlyAtThePlane) {
  RigidPlane<2> wall;  // y = 0, bodies above
  wall.offset = 0.5;
  wall.normal = Vec<2>(0.0, 1.0);
  const auto p = one_particle(Vec<2>(0.0, 0.6), Vec<2>(0.0, -1.0));  // gap 0.1 m
  std::vector<Vec<2>> v_half{p.v[0]};
  const double dt = 0.5;  // the free drift would go 0.5 m, past the plane
  const Vec<2> impulse = constrain_drift<2>(wall, p, v_half, 0.0, dt);
  EXPECT_DOUBLE_EQ(v_half[0][1], -0.2);  // -gap / dt
  EXPECT_DOUBLE_EQ(v_half[0][0], 0.0);
  EXPECT_DOUBLE_EQ(impulse[1], 1.0 * 0.8);  // m du_n, on the body, along +n
}

TEST(RigidPlane, LeavesParticlesThatDoNotReachIt) {
  RigidPlane<2> wall;
  wall.offset = 0.5;
  wall.normal = Vec<2>(0.0, 1.0);
  const auto p = one_particle(Vec<2>(0.0, 0.6), Vec<2>(3.0, -0.1));
  std::vector<Vec<2>> v_half{p.v[0]};
  constrain_drift<2>(wall, p, v_half, 0.0, 0.5);  // drifts 0.05 of the 0.1 m gap
  EXPECT_EQ(v_half[0], Vec<2>(3.0, -0.1));
  const auto leaving = one_particle(Vec<2>(0.0, 0.5), Vec<2>(0.0, 2.0));
  std::vector<Vec<2>> v_leaving{leaving.v[0]};
  constrain_drift<2>(wall, leaving, v_leaving, 0.0, 0.5);
  EXPECT_EQ(v_leaving[0], Vec<2>(0.0, 2.0)) << "a touching particle leaves freely";
}

// A particle that starts closer to the wall than a touching one (gap < 0, e.g. the centroid of a
// mesh cell on the wall) is held where it is, not thrown out at -gap / dt: that would be 0.02 m /
// 1e-9 s = 2e7 m/s here.
TEST(RigidPlane, AParticleInsideTheOffsetIsHeldNotThrownOut) {
  RigidPlane<2> wall;
  wall.offset = 0.5;
  wall.normal = Vec<2>(0.0, 1.0);
  const auto p = one_particle(Vec<2>(0.0, 0.48), Vec<2>(1.5, -3.0));  // gap -0.02 m
  std::vector<Vec<2>> v_half{p.v[0]};
  const Vec<2> impulse = constrain_drift<2>(wall, p, v_half, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(v_half[0][1], 0.0);
  EXPECT_DOUBLE_EQ(v_half[0][0], 1.5);  // frictionless: the slip stays
  EXPECT_DOUBLE_EQ(impulse[1], 3.0);
  // Moving away it is left free, and it leaves.
  const auto leaving = one_particle(Vec<2>(0.0, 0.48), Vec<2>(0.0, 2.0));
  std::vector<Vec<2>> v_leaving{leaving.v[0]};
  constrain_drift<2>(wall, leaving, v_leaving, 0.0, 1e-9);
  EXPECT_EQ(v_leaving[0], Vec<2>(0.0, 2.0));
}

TEST(RigidPlane, CoulombFrictionReducesTheSlipByMuTimesTheNormalChange) {
  RigidPlane<2> wall;
  wall.offset = 0.5;
  wall.normal = Vec<2>(0.0, 1.0);
  wall.friction = 0.3;
  const auto p = one_particle(Vec<2>(0.0, 0.5), Vec<2>(2.0, -1.0));  // touching, pressing
  std::vector<Vec<2>> v_half{p.v[0]};
  constrain_drift<2>(wall, p, v_half, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(v_half[0][1], 0.0);
  EXPECT_DOUBLE_EQ(v_half[0][0], 2.0 - 0.3 * 1.0);
  // Friction stops the slip but never reverses it.
  wall.friction = 5.0;
  std::vector<Vec<2>> stuck{p.v[0]};
  constrain_drift<2>(wall, p, stuck, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(stuck[0][0], 0.0);
}

TEST(RigidPlane, AMovingPlaneConstrainsTheRelativeVelocity) {
  RigidPlane<2> piston;  // x = 0 at t = 0, moving at +1 m/s, bodies on the +x side
  piston.offset = 0.5;
  piston.normal = Vec<2>(2.0, 0.0);  // not unit: normalised
  piston.velocity = Vec<2>(1.0, 0.0);
  auto p = one_particle(Vec<2>(1.5, 0.0), Vec<2>(0.0, 0.0));  // at t = 1 the plane is at x = 1
  EXPECT_NEAR(plane_gap(piston, p, 0, 1.0), 0.0, 1e-15);
  const Vec<2> impulse = constrain_contact_velocity(piston, p, 1.0);
  EXPECT_DOUBLE_EQ(p.v[0][0], 1.0) << "pushed along at the plane's speed";
  EXPECT_DOUBLE_EQ(impulse[0], 1.0);
}

TEST(RigidPlane, ActsOnlyOnItsBodies) {
  RigidPlane<2> wall;
  wall.offset = 0.5;
  wall.normal = Vec<2>(0.0, 1.0);
  wall.bodies = {1};
  auto p = one_particle(Vec<2>(0.0, 0.5), Vec<2>(0.0, -1.0));
  constrain_contact_velocity(wall, p, 0.0);
  EXPECT_DOUBLE_EQ(p.v[0][1], -1.0) << "body 0 passes";
  p.body[0] = 1;
  constrain_contact_velocity(wall, p, 0.0);
  EXPECT_DOUBLE_EQ(p.v[0][1], 0.0);
}

TEST(RigidPlane, RefusesAZeroNormalOrNegativeFriction) {
  RigidPlane<3> plane;
  plane.normal = Vec<3>::Zero();
  EXPECT_THROW(plane.validate(), std::invalid_argument);
  plane.normal = Vec<3>::UnitZ();
  plane.friction = -0.1;
  EXPECT_THROW(plane.validate(), std::invalid_argument);
  plane.friction = 0.0;
  plane.offset = -1e-3;
  EXPECT_THROW(plane.validate(), std::invalid_argument);
}

// ---- an elastic bar striking a rigid wall -------------------------------------------------

constexpr double rho0 = 7850.0, K = 160e9, G = 80e9;  // a steel
constexpr double V = 10.0, length = 0.2, dx = 1.0e-3;

struct BarOnWall {
  double wall_stress = 0.0;       ///< Pa, mean force / area over the middle 80 % of contact
  double contact_time = 0.0;      ///< s, from first to last touch
  double rebound_velocity = 0.0;  ///< m/s, the mean velocity after separation
  double energy_gain = 0.0;       ///< largest (E(t) - E(0)) / E(0) over the run
};

/// The bar of `length` at -V onto the wall x = 0, its first particle `shift` spacings nearer the
/// wall than a touching one (0: touching).
BarOnWall strike(const std::string& formulation, double alpha, double shift = 0.0) {
  Model<1> model;
  const auto fill = fill_box<1>(Vec<1>(0.0), Vec<1>(length), dx);
  auto& p = model.particles;
  p.resize(fill.x.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i][0] = fill.x[i][0] - shift * dx;
    p.v[i][0] = -V;
    p.m[i] = rho0 * fill.particle_volume;
    p.rho[i] = rho0;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  Material steel{"steel", std::make_shared<LinearEos>(LinearEosParameters{rho0, K}),
                 std::make_shared<ElasticStrength>(ElasticParameters{G}), rho0};
  model.materials = {steel};
  model.formulation = kFormulationNames.parse(formulation, "formulation");
  model.formulation_settings.viscosity.monaghan = {alpha, 0.0};
  RigidPlane<1> wall;  // x = 0, the bar on the +x side, touching it at half a spacing
  wall.offset = 0.5 * dx;
  model.boundaries.planes.push_back(wall);
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  model.end_time = 3.0 * length / c_L;  // contact lasts 2 L / c_L

  Simulation<1> simulation(std::move(model));
  BarOnWall result;
  const double energy0 = simulation.diagnostics().total_energy();
  double first_touch = -1.0, last_touch = -1.0;
  std::vector<std::pair<double, double>> history;  // (t, force per unit area: 1D)
  while (!simulation.finished()) {
    simulation.step();
    const double force = simulation.plane_forces()[0][0];
    if (force > 0.0) {
      if (first_touch < 0.0) first_touch = simulation.time();
      last_touch = simulation.time();
    }
    history.emplace_back(simulation.time(), force);
    result.energy_gain =
        std::max(result.energy_gain, (simulation.diagnostics().total_energy() - energy0) / energy0);
  }
  result.contact_time = last_touch - first_touch;
  std::vector<double> middle;
  for (const auto& [t, force] : history) {
    if (t > first_touch + 0.1 * result.contact_time && t < last_touch - 0.1 * result.contact_time)
      middle.push_back(force);
  }
  result.wall_stress = 0.0;
  for (const double force : middle)
    result.wall_stress += force / static_cast<double>(middle.size());
  double momentum = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < simulation.particles().size(); ++i) {
    momentum += simulation.particles().m[i] * simulation.particles().v[i][0];
    mass += simulation.particles().m[i];
  }
  result.rebound_velocity = momentum / mass;
  return result;
}

TEST(RigidPlane, AnElasticBarReboundsAfterTwoWaveTransits) {
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  for (const std::string formulation : {"standard", "cnsph"}) {
    const BarOnWall bar = strike(formulation, 1.0);
    std::printf(
        "%s: contact time %.4g us (exact %.4g), rebound %.4g m/s (exact %.4g), wall stress %.4g "
        "Pa (exact %.4g)\n",
        formulation.c_str(), bar.contact_time * 1e6, 2e6 * length / c_L, bar.rebound_velocity, V,
        bar.wall_stress, rho0 * c_L * V);
    EXPECT_NEAR(bar.contact_time, 2.0 * length / c_L, 0.03 * 2.0 * length / c_L) << formulation;
    // Measured (dx = 1 mm, 200 particles, alpha = 1): rebound 9.56 m/s (standard) and 9.50 m/s
    // (CNSPH): the kinematic constraint stops each particle that reaches the wall inelastically
    // and the SPH sums are not mirrored across it, which costs 5 % of the rebound velocity.
    EXPECT_NEAR(bar.rebound_velocity, V, 0.06 * V) << formulation;
    // The wall stress rho c_L V while the compression wave runs to the free end and back, as the
    // mean over the steps (the constraint's impulse is not spread evenly over them: the first
    // layer alternates between being stopped and being pushed back).
    EXPECT_NEAR(bar.wall_stress / (rho0 * c_L * V), 1.0, 0.03) << formulation;
  }
}

// The bar's first particle starts 0.3 spacings inside the wall's offset (as a mesh fill's cell
// centroids next to a wall can). It is held there, not thrown out at 0.3 dx / dt (about 3 km/s
// here, which gave the bar many times its kinetic energy): the run keeps its energy and the bar
// still rebounds at about V after two wave transits.
TEST(RigidPlane, ABarStartingInsideTheOffsetGainsNoEnergy) {
  const BarOnWall bar = strike("standard", 1.0, 0.3);
  std::printf("bar 0.3 dx inside the offset: energy gain %.3e, rebound %.4g m/s\n", bar.energy_gain,
              bar.rebound_velocity);
  EXPECT_LT(bar.energy_gain, 1e-3);
  EXPECT_NEAR(bar.rebound_velocity, V, 0.06 * V);
}

}  // namespace
}  // namespace shard
