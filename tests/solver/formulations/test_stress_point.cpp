// The stress-point formulation's operators (formulations/stress_point.hpp) on a staggered 2D
// block with jittered particles: the velocity gradient at the stress particles is exact for a
// linear velocity field (patch test), the forces on the velocity particles sum to zero (linear
// momentum) and their power balances the stress power (energy), and the stress particles move
// with the interpolated velocity. Also the staggered fill's volumes.

#include "shard/formulations/stress_point.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "shard/neighbours/neighbour_search.hpp"
#include "shard/preprocessor/staggered_fill.hpp"

namespace shard {
namespace {

constexpr double dx = 1e-3, rho0 = 2700.0;

/// The staggered sets of a 12 x 8 mm block, every particle moved by up to 0.15 dx, h = 1.3 dx.
Particles<2> staggered_block(unsigned seed, int points = 1) {
  const auto fill = stagger_box<2>(Vec<2>(0.0, 0.0), Vec<2>(12e-3, 8e-3), dx, points);
  Particles<2> p;
  const auto add = [&](const Vec<2>& x, double volume, bool stress) {
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.x[i] = x;
    p.m[i] = rho0 * volume;
    p.rho[i] = rho0;
    p.h[i] = 1.3 * dx;
    p.stress_point[i] = stress ? 1 : 0;
    p.id[i] = static_cast<std::int64_t>(i);
  };
  for (std::size_t k = 0; k < fill.velocity_x.size(); ++k)
    add(fill.velocity_x[k], fill.velocity_volume[k], false);
  for (const Vec<2>& x : fill.stress_x)
    add(x, fill.stress_volume, true);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& x : p.x)
    x += 0.15 * dx * Vec<2>(u(random), u(random));
  return p;
}

/// The rates of p, without viscosity, with the zero-energy-mode viscosity `hourglass`; returns
/// the formulation (for complete_rates).
StressPointSph<2> compute(
    Particles<2>& p, double hourglass = FormulationSettings{}.stress_point_hourglass_viscosity) {
  NeighbourSearch<2> search;
  search.rebuild(p);
  FormulationSettings settings;
  settings.viscosity.type = ArtificialViscosityType::none;
  settings.stress_point_hourglass_viscosity = hourglass;
  StressPointSph<2> formulation(settings);
  formulation.compute_rates(p, search.pairs());
  return formulation;
}

TEST(StaggeredFill, BothSetsFillTheBoxWithNodesOnItsFaces) {
  const auto fill = stagger_box<2>(Vec<2>(0.0, 0.0), Vec<2>(12e-3, 8e-3), dx);
  EXPECT_EQ(fill.stress_x.size(), 12u * 8u);
  EXPECT_EQ(fill.velocity_x.size(), 13u * 9u);
  double nodal = 0.0;
  for (const double v : fill.velocity_volume)
    nodal += v;
  EXPECT_NEAR(nodal, 96e-6, 1e-18);
  EXPECT_NEAR(fill.stress_volume * static_cast<double>(fill.stress_x.size()), 96e-6, 1e-18);
  EXPECT_EQ(fill.velocity_x.front(), Vec<2>(0.0, 0.0));
  EXPECT_EQ(fill.velocity_x.back(), Vec<2>(12e-3, 8e-3));
}

TEST(StaggeredFill, GaussPointStressParticlesQuarterEachCell) {
  const auto fill = stagger_box<2>(Vec<2>(0.0, 0.0), Vec<2>(12e-3, 8e-3), dx, 2);
  EXPECT_EQ(fill.stress_x.size(), 4u * 12u * 8u);
  EXPECT_NEAR(fill.stress_volume * static_cast<double>(fill.stress_x.size()), 96e-6, 1e-18);
  const double offset = dx / (2.0 * std::sqrt(3.0));
  EXPECT_NEAR(fill.stress_x.front()[0], 0.5 * dx - offset, 1e-15);
  EXPECT_NEAR(fill.stress_x.front()[1], 0.5 * dx - offset, 1e-15);
  EXPECT_THROW(stagger_box<2>(Vec<2>(0.0, 0.0), Vec<2>(1.0, 1.0), 0.1, 3), std::invalid_argument);
}

class StressPointPatch : public ::testing::TestWithParam<int> {};

TEST_P(StressPointPatch, TheVelocityGradientIsExactForALinearField) {
  Particles<2> p = staggered_block(3, GetParam());
  Mat<2> grad;
  grad << 120.0, -40.0, 25.0, -60.0;
  const Vec<2> translation(3.0, -1.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.stress_point[i] == 0) p.v[i] = translation + grad * p.x[i];
  compute(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.stress_point[i] == 0) continue;
    EXPECT_LT((p.L[i] - grad).norm(), 1e-9 * grad.norm()) << "stress particle " << i;
    // It moves with the interpolated (here: the exact, linear) velocity.
    EXPECT_LT((p.v[i] - (translation + grad * p.x[i])).norm(), 1e-10) << i;
    EXPECT_NEAR(p.drho[i], -rho0 * grad.trace(), 1e-9 * rho0 * grad.norm());
  }
}

INSTANTIATE_TEST_SUITE_P(CellCentresAndGaussPoints, StressPointPatch, ::testing::Values(1, 2));

TEST(StressPoint, ForcesConserveMomentumAndBalanceTheStressPower) {
  Particles<2> p = staggered_block(5);
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.stress_point[i] == 0) {
      p.v[i] = Vec<2>(u(random), u(random));
    } else {
      p.p[i] = 1e8 * u(random);
      p.S[i] << 1e7 * u(random), 2e7 * u(random), 0.0, 1e7 * u(random);
      p.S[i](1, 0) = p.S[i](0, 1);
    }
  }
  compute(p);
  Vec<2> momentum = Vec<2>::Zero();
  double force_scale = 0.0, force_power = 0.0, stress_power = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.stress_point[i] == 0) {
      momentum += p.m[i] * p.a[i];
      force_scale += p.m[i] * p.a[i].norm();
      force_power += p.m[i] * p.a[i].dot(p.v[i]);
      EXPECT_EQ(p.de[i], 0.0);
    } else {
      stress_power += p.m[i] * p.de[i];  // = V_s sigma_s : L_s
    }
  }
  EXPECT_GT(force_scale, 0.0);
  EXPECT_LT(momentum.norm(), 1e-12 * force_scale);
  EXPECT_NEAR(force_power + stress_power, 0.0, 1e-12 * std::abs(stress_power));
}

// A stress particle whose velocity neighbours lie on one line (a column of nodes beside it,
// farther from it than its h, as after a large distortion): the moments of its linear reproducing
// kernel are singular, though their rcond estimate is not small. It takes Shepard's weights then.
// Solving the singular system instead gave psi = 0 (measured in the stress-point rings): the
// particle stopped while its body moved on, and its forces did not sum to zero.
TEST(StressPoint, AStressParticleBesideALineOfVelocityParticlesMovesWithThem) {
  Particles<2> p;
  p.resize(4);
  const double column[3] = {-dx, 0.0, 1.5 * dx};  // unevenly spaced: no symmetry helps
  for (int k = 0; k < 3; ++k) {
    p.x[k] = Vec<2>(0.0, column[k]);
    p.m[k] = rho0 * dx * dx;
    p.stress_point[k] = 0;
  }
  p.x[3] = Vec<2>(1.0 * dx, 0.2 * dx);  // one spacing off, more than its h (set below)
  p.m[3] = rho0 * dx * dx / 4.0;
  p.stress_point[3] = 1;
  p.p[3] = 1e8;
  p.S[3] << 1e7, 2e7, 2e7, -1e7;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.rho[i] = rho0;
    p.h[i] = (p.stress_point[i] != 0 ? 0.65 : 1.3) * dx;  // a Gauss point's quarter volume
    p.v[i] = Vec<2>(3.0, -1.0);
    p.id[i] = static_cast<std::int64_t>(i);
  }
  compute(p);
  EXPECT_NEAR((p.v[3] - Vec<2>(3.0, -1.0)).norm(), 0.0, 1e-12);
  Vec<2> momentum = Vec<2>::Zero();
  double force_scale = 0.0;
  for (int k = 0; k < 3; ++k) {
    momentum += p.m[k] * p.a[k];
    force_scale += p.m[k] * p.a[k].norm();
  }
  EXPECT_GT(force_scale, 0.0);
  EXPECT_LT(momentum.norm(), 1e-12 * force_scale);
}

// Forces added to the velocity particles after the rates (contact, gravity) reach the stress
// particles through complete_rates: a uniform extra acceleration of the velocity particles is
// the stress particles' too (the interpolation reproduces constants).
TEST(StressPoint, CompleteRatesPassesLaterForcesOnToTheStressParticles) {
  Particles<2> p = staggered_block(13, 2);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.stress_point[i] != 0) p.p[i] = 1e7 * std::sin(1e3 * p.x[i].x());
  StressPointSph<2> formulation = compute(p);
  const std::vector<Vec<2>> before = p.a;
  const Vec<2> extra(250.0, -40.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.stress_point[i] == 0) p.a[i] += extra;
  formulation.complete_rates(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.stress_point[i] == 0) continue;
    EXPECT_NEAR((p.a[i] - before[i] - extra).norm(), 0.0, 1e-9 * extra.norm()) << i;
  }
}

// follow_velocities: the stress particles take v_s = sum_I psi_sI v_I from velocities that a
// constraint set after the rates (here a linear field, which the moving-least-squares psi
// reproduce exactly, at the boundary too), and leave the velocity particles' entries as they are.
TEST(StressPoint, FollowVelocitiesInterpolatesTheConstrainedVelocities) {
  Particles<2> p = staggered_block(13, 2);
  StressPointSph<2> formulation = compute(p);
  Mat<2> A;
  A << 3.0, -1.0, 0.5, 2.0;  // 1/s
  const Vec<2> b(0.7, -0.2);
  std::vector<Vec<2>> v(p.size(), Vec<2>::Constant(99.0));
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.stress_point[i] == 0) v[i] = A * p.x[i] + b;
  const std::vector<Vec<2>> nodes = v;
  formulation.follow_velocities(v);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2> expected = p.stress_point[i] != 0 ? Vec<2>(A * p.x[i] + b) : nodes[i];
    EXPECT_NEAR((v[i] - expected).norm(), 0.0, 1e-12) << i;
  }
}

/// Random velocities on the velocity particles of staggered_block(seed, 2), no stress, sound
/// speed `c` at the stress particles: only the zero-energy-mode viscosity acts.
Particles<2> randomly_moving_block(unsigned seed, double c) {
  Particles<2> p = staggered_block(seed, 2);
  std::mt19937_64 random(seed + 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.stress_point[i] == 0) p.v[i] = Vec<2>(u(random), u(random));
    p.c[i] = c;
  }
  return p;
}

// The zero-energy-mode viscosity acts on the misfit of the velocity to its weighted least-squares
// linear fit over each stencil, which is zero for a linear field: the rates are those without it.
TEST(StressPoint, TheZeroEnergyModeViscosityLeavesALinearFieldAlone) {
  Particles<2> with = staggered_block(17, 2);
  Mat<2> grad;
  grad << 120.0, -40.0, 25.0, -60.0;  // 1/s
  for (std::size_t i = 0; i < with.size(); ++i) {
    if (with.stress_point[i] == 0) with.v[i] = Vec<2>(3.0, -1.0) + grad * with.x[i];
    with.c[i] = 5000.0;
    if (with.stress_point[i] != 0) with.p[i] = 1e8 * std::sin(1e3 * with.x[i].x());
  }
  Particles<2> without = with;
  compute(with, 0.1);
  compute(without, 0.0);
  double scale = 0.0;
  for (std::size_t i = 0; i < with.size(); ++i)
    scale = std::max(scale, without.a[i].norm());
  ASSERT_GT(scale, 0.0);
  for (std::size_t i = 0; i < with.size(); ++i) {
    EXPECT_LT((with.a[i] - without.a[i]).norm(), 1e-9 * scale) << i;
    EXPECT_NEAR(with.de[i], without.de[i], 1e-9 * std::abs(without.de[i]) + 1e-12) << i;
  }
}

// On a velocity field that no linear field fits, the viscosity's forces on the velocity particles
// sum to zero and have no moment (the misfit is orthogonal to constants and to linear fields in
// the weights of the fit: linear and angular momentum), their power is negative, and what they
// take from the kinetic energy heats the stress particles (energy), each by a non-negative amount.
TEST(StressPoint, TheZeroEnergyModeViscosityConservesMomentumAndTurnsKineticEnergyIntoHeat) {
  Particles<2> p = randomly_moving_block(19, 5000.0);
  compute(p, 0.1);
  Vec<2> momentum = Vec<2>::Zero();
  double torque = 0.0, force_scale = 0.0, torque_scale = 0.0, power = 0.0, heating = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.stress_point[i] == 0) {
      const Vec<2> f = p.m[i] * p.a[i];
      momentum += f;
      torque += p.x[i].x() * f.y() - p.x[i].y() * f.x();
      force_scale += f.norm();
      torque_scale += p.x[i].norm() * f.norm();
      power += f.dot(p.v[i]);
    } else {
      EXPECT_GE(p.de[i], 0.0) << i;
      heating += p.m[i] * p.de[i];
    }
  }
  ASSERT_GT(force_scale, 0.0);
  EXPECT_LT(momentum.norm(), 1e-12 * force_scale);
  EXPECT_LT(std::abs(torque), 1e-12 * torque_scale);
  EXPECT_LT(power, 0.0);
  EXPECT_NEAR(power + heating, 0.0, 1e-12 * heating);
  // Proportional to alpha: twice the coefficient, twice the forces.
  Particles<2> doubled = randomly_moving_block(19, 5000.0);
  compute(doubled, 0.2);
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_LT((doubled.a[i] - 2.0 * p.a[i]).norm(), 1e-9 * force_scale / p.m[i]) << i;
}

TEST(StressPoint, RefusesANegativeZeroEnergyModeViscosity) {
  FormulationSettings settings;
  settings.viscosity.type = ArtificialViscosityType::none;
  settings.stress_point_hourglass_viscosity = -0.1;
  EXPECT_THROW(StressPointSph<2>{settings}, std::invalid_argument);
}

TEST(StressPoint, RefusesAModelWithOneParticleSetOnly) {
  Particles<2> p = staggered_block(7);
  for (auto& kind : p.stress_point)
    kind = 0;
  EXPECT_THROW(compute(p), std::invalid_argument);
}

TEST(StressPoint, RefusesMonaghanViscosity) {
  FormulationSettings settings;
  settings.viscosity.type = ArtificialViscosityType::monaghan;
  EXPECT_THROW(StressPointSph<2>{settings}, std::invalid_argument);
}

}  // namespace
}  // namespace shard
