// Standard SPH: pair antisymmetry (docs/validation.md, case A6), conservation of momentum and
// energy by the rates.

#include "shard/formulations/standard_sph.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "shard/materials/ideal_gas.hpp"
#include "shard/materials/material.hpp"
#include "shard/neighbours/neighbour_search.hpp"
#include "support/lattice.hpp"
#include "support/rate_balance.hpp"

namespace shard {
namespace {

FormulationSettings settings_with(ArtificialViscosityType type) {
  FormulationSettings s;
  s.viscosity.type = type;
  return s;
}

/// Two particles with different mass, density, pressure, deviatoric stress, h and velocity.
template <int Dim>
Particles<Dim> two_particles() {
  Particles<Dim> p;
  p.resize(2);
  p.x[0] = Vec<Dim>::Constant(0.013);
  p.x[1] = Vec<Dim>::Constant(0.031);
  p.x[1][0] = -0.004;
  p.v[0] = Vec<Dim>::Constant(3.0);
  p.v[1] = Vec<Dim>::Constant(-1.5);
  p.m = {0.7, 1.9};
  p.rho = {1.1, 2.3};
  p.p = {2.0e5, 0.5e5};
  p.c = {400.0, 250.0};
  p.h = {0.03, 0.045};
  p.S[0] = Mat<Dim>::Identity() * 1.0e4;
  p.S[0](0, 0) = -3.0e4;
  p.S[1] = Mat<Dim>::Constant(-2.0e3);
  p.continuum = {0, 0};
  return p;
}

template <int Dim>
void expect_pair_antisymmetry(ArtificialViscosityType type) {
  auto p = two_particles<Dim>();
  NeighbourSearch<Dim> search;
  search.rebuild(p);
  ASSERT_EQ(search.pairs().pair_entries(), 2u);
  StandardSph<Dim> sph(settings_with(type));
  sph.compute_rates(p, search.pairs());
  const Vec<Dim> f_01 = p.m[0] * p.a[0];
  const Vec<Dim> f_10 = p.m[1] * p.a[1];
  ASSERT_GT(f_01.norm(), 0.0);
  EXPECT_LT((f_01 + f_10).norm(), 1e-14 * f_01.norm()) << Dim << "D";
  // Pairwise energy balance: work of the pair forces plus the change of internal energy is zero.
  const double power = f_01.dot(p.v[0]) + f_10.dot(p.v[1]);
  const double heating = p.m[0] * p.de[0] + p.m[1] * p.de[1];
  EXPECT_NEAR(power + heating, 0.0, 1e-12 * std::abs(power)) << Dim << "D";
  // The continuity rates are those of the pair: rho_i (m_j / rho_j) v_ij . grad W_ij.
  EXPECT_NE(p.drho[0], 0.0);
}

TEST(StandardSph, PairForcesAreAntisymmetricAndConserveEnergy) {
  for (const auto type : {ArtificialViscosityType::none, ArtificialViscosityType::monaghan,
                          ArtificialViscosityType::von_neumann_richtmyer}) {
    expect_pair_antisymmetry<1>(type);
    expect_pair_antisymmetry<2>(type);
    expect_pair_antisymmetry<3>(type);
  }
}

template <int Dim>
void expect_conserving_rates(ArtificialViscosityType type) {
  auto p = testing::lattice_particles<Dim>(Dim == 3 ? 8 : 16, 0.01, 1.3);
  testing::jitter(p, 0.002, 0.3, 11);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<Material> materials{
      {"gas", std::make_shared<IdealGas>(IdealGasParameters{1.4})}};
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < Dim; ++d)
      p.v[i][d] = 50.0 * u(random);
    p.rho[i] *= 1.0 + 0.2 * u(random);
    p.e[i] = 2.5e5 * (1.0 + 0.3 * u(random));
  }
  update_thermodynamic_state(materials, p);
  NeighbourSearch<Dim> search;
  search.rebuild(p);
  StandardSph<Dim> sph(settings_with(type));
  sph.compute_rates(p, search.pairs());
  Vec<Dim> force = Vec<Dim>::Zero();
  double force_scale = 0.0, power = 0.0, power_scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    force += p.m[i] * p.a[i];
    force_scale += p.m[i] * p.a[i].norm();
    power += p.m[i] * (p.v[i].dot(p.a[i]) + p.de[i]);
    power_scale += p.m[i] * (std::abs(p.v[i].dot(p.a[i])) + std::abs(p.de[i]));
  }
  EXPECT_LT(force.norm(), 1e-13 * force_scale) << Dim << "D";
  EXPECT_LT(std::abs(power), 1e-13 * power_scale) << Dim << "D";
}

TEST(StandardSph, RatesConserveMomentumAndEnergyOfARandomGas) {
  for (const auto type : {ArtificialViscosityType::none, ArtificialViscosityType::monaghan,
                          ArtificialViscosityType::von_neumann_richtmyer}) {
    expect_conserving_rates<1>(type);
    expect_conserving_rates<2>(type);
    expect_conserving_rates<3>(type);
  }
}

TEST(ArtificialStress, ActsOnlyOnTensilePrincipalStresses) {
  ArtificialStress stress;
  stress.epsilon = 0.3;
  const double rho = 2.0;
  // Compression in every direction: no artificial stress.
  EXPECT_TRUE(
      stress.particle_term<2>(Mat<2>(Eigen::Vector2d(-5.0, -1.0).asDiagonal()), rho).isZero(0.0));
  // Uniaxial tension of 8 Pa along the direction (cos 30, sin 30), compression across it: R is
  // -epsilon 8 / rho^2 n (x) n [computed: -0.6 n (x) n].
  const Eigen::Vector2d n(std::cos(std::numbers::pi / 6), std::sin(std::numbers::pi / 6)),
      t(-n[1], n[0]);
  const Mat<2> sigma = 8.0 * n * n.transpose() - 3.0 * t * t.transpose();
  const Mat<2> R = stress.particle_term<2>(sigma, rho);
  EXPECT_LT((R - (-0.3 * 8.0 / 4.0) * n * n.transpose()).norm(), 1e-14);
  // 3D, two tensile directions.
  const Mat<3> R3 =
      stress.particle_term<3>(Mat<3>(Eigen::Vector3d(4.0, -2.0, 1.0).asDiagonal()), 1.0);
  EXPECT_LT((R3 - Mat<3>(Eigen::Vector3d(-1.2, 0.0, -0.3).asDiagonal())).norm(), 1e-14);
}

TEST(StandardSph, ArtificialStressKeepsPairForcesAntisymmetricAndEnergyConserved) {
  auto p = testing::stressed_cluster(6, 0.2, 12, -2.0e5, 1.0e5);  // in tension
  NeighbourSearch<2> search;
  search.rebuild(p);
  FormulationSettings settings = settings_with(ArtificialViscosityType::monaghan);
  StandardSph<2> without(settings);
  auto q = p;
  without.compute_rates(q, search.pairs());
  settings.artificial_stress.enabled = true;
  StandardSph<2> with(settings);
  with.compute_rates(p, search.pairs());
  double change = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    change += (p.a[i] - q.a[i]).norm();
  const auto balance = testing::rate_balance(p);
  EXPECT_GT(change, 0.0) << "the artificial stress changed nothing";
  EXPECT_LT(balance.force.norm(), 1e-13 * balance.scale);
  EXPECT_LT(std::abs(balance.power), 1e-13 * balance.scale);
}

TEST(StandardSph, UniformStateAtRestStaysAtRestInTheInterior) {
  auto p = testing::lattice_particles<2>(20, 0.01, 1.3);
  for (auto& pi : p.p)
    pi = 1.0e5;
  NeighbourSearch<2> search;
  search.rebuild(p);
  StandardSph<2> sph(settings_with(ArtificialViscosityType::monaghan));
  sph.compute_rates(p, search.pairs());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool interior = (p.x[i].array() > 0.04).all() && (p.x[i].array() < 0.16).all();
    EXPECT_EQ(p.drho[i], 0.0);
    if (interior) {
      EXPECT_LT(p.a[i].norm(), 1e-9 * 1.0e5 / (1.0 * 0.01)) << i;
    }
  }
}

}  // namespace
}  // namespace shard
