// Prescribed velocities (boundaries/prescribed_velocity.hpp): clamped particles stay exactly where
// they are and driven ones move exactly at their velocity while the rest of the body responds;
// a roller prescribes one component only.
#include <gtest/gtest.h>

#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/linear_eos.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

constexpr double rho0 = 1000.0, K = 2e6, G = 1e6, dx = 0.01;

/// A 2D elastic strip 0.2 x 0.04 m; particles with x < 0.03 form set 1, x > 0.17 set 2.
Model<2> strip(const PrescribedVelocity<2>& left, const PrescribedVelocity<2>& right) {
  Model<2> model;
  const auto fill = fill_box<2>(Vec<2>(0.0, 0.0), Vec<2>(0.2, 0.04), dx);
  auto& p = model.particles;
  p.resize(fill.x.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = fill.x[i];
    p.m[i] = rho0 * fill.particle_volume;
    p.rho[i] = rho0;
    p.id[i] = static_cast<std::int64_t>(i);
    p.constraint[i] = p.x[i][0] < 0.03 ? 1 : (p.x[i][0] > 0.17 ? 2 : 0);
  }
  model.materials = {{"gel", std::make_shared<LinearEos>(LinearEosParameters{rho0, K}),
                      std::make_shared<ElasticStrength>(ElasticParameters{G}), rho0}};
  model.formulation = FormulationKind::cnsph;
  model.boundaries.prescribed = {left, right};
  model.end_time = 0.02;
  return model;
}

TEST(PrescribedVelocity, ClampedParticlesStayAndDrivenOnesMoveExactly) {
  PrescribedVelocity<2> clamp;
  clamp.name = "clamp";
  PrescribedVelocity<2> pull;
  pull.name = "pull";
  pull.velocity = Vec<2>(0.5, 0.0);
  const Model<2> model = strip(clamp, pull);
  Simulation<2> simulation(model);
  while (!simulation.finished())
    simulation.step();
  const auto& p = simulation.particles();
  double interior_motion = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto id = static_cast<std::size_t>(p.id[i]);
    const Vec<2> moved = p.x[i] - model.particles.x[id];
    if (p.constraint[i] == 1) {
      EXPECT_EQ(moved.norm(), 0.0) << "clamped particle id " << id;
      EXPECT_EQ(p.v[i].norm(), 0.0);
    } else if (p.constraint[i] == 2) {
      EXPECT_NEAR(moved[0], 0.5 * simulation.time(), 1e-14) << "driven particle id " << id;
      EXPECT_NEAR(moved[1], 0.0, 1e-14);
    } else {
      interior_motion = std::max(interior_motion, moved.norm());
    }
  }
  EXPECT_GT(interior_motion, 1e-4) << "the free part responds to the pull";
}

TEST(PrescribedVelocity, ARollerPrescribesOneComponent) {
  PrescribedVelocity<2> roller;  // v_y = 0, x free
  roller.prescribed = {false, true};
  PrescribedVelocity<2> push;
  push.velocity = Vec<2>(-0.5, 0.0);
  const Model<2> model = strip(roller, push);
  Simulation<2> simulation(model);
  while (!simulation.finished())
    simulation.step();
  const auto& p = simulation.particles();
  double roller_x_motion = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.constraint[i] != 1) continue;
    const auto id = static_cast<std::size_t>(p.id[i]);
    EXPECT_EQ(p.x[i][1], model.particles.x[id][1]) << "roller particle id " << id;
    roller_x_motion = std::max(roller_x_motion, std::abs(p.x[i][0] - model.particles.x[id][0]));
  }
  EXPECT_GT(roller_x_motion, 1e-5) << "the roller slides along x under the push";
}

TEST(PrescribedVelocity, RefusesAConstraintThatNamesNoSet) {
  Model<2> model = strip(PrescribedVelocity<2>{}, PrescribedVelocity<2>{});
  model.particles.constraint[0] = 3;
  EXPECT_THROW(Simulation<2>{model}, std::invalid_argument);
}

}  // namespace
}  // namespace shard
