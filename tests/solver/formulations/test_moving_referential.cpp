// The moving-referential formulation (formulations/moving_referential.hpp): Galilean invariance,
// the referential term and the control-volume dilation, and the conservation of the stress pair
// forces.

#include "shard/formulations/moving_referential.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "shard/neighbours/neighbour_search.hpp"
#include "support/lattice.hpp"

namespace shard {
namespace {

template <int Dim>
FormulationSettings settings(bool variable_h,
                             ContinuityForm continuity = ContinuityForm::mass_weighted) {
  FormulationSettings s;
  s.viscosity.type = ArtificialViscosityType::none;
  s.velocity_gradient = true;
  s.variable_smoothing_length = variable_h;
  s.moving_referential_continuity = continuity;
  return s;
}

template <int Dim>
void compute(Particles<Dim>& p, bool variable_h,
             ContinuityForm continuity = ContinuityForm::mass_weighted) {
  NeighbourSearch<Dim> search;
  search.rebuild(p);
  MovingReferentialSph<Dim> formulation(settings<Dim>(variable_h, continuity));
  formulation.compute_rates(p, search.pairs());
}

/// A jittered block with random pressures and densities (masses from the lattice).
template <int Dim>
Particles<Dim> random_gas(unsigned seed) {
  auto p = testing::lattice_particles<Dim>(Dim == 3 ? 6 : (Dim == 2 ? 10 : 30), 0.01, 1.3);
  testing::jitter(p, 0.002, 0.1, seed);
  std::mt19937_64 random(seed + 1);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.p[i] = 1e5 * u(random);
    p.rho[i] *= u(random);
  }
  return p;
}

// A uniform velocity changes none of the rates: v enters only through v_j - v_i.
template <int Dim>
void expect_galilean_invariance() {
  auto at_rest = random_gas<Dim>(3);
  auto moving = at_rest;
  Vec<Dim> u;
  for (int d = 0; d < Dim; ++d)
    u[d] = 120.0 - 70.0 * d;
  for (auto& v : moving.v)
    v = u;
  compute(at_rest, true);
  compute(moving, true);
  for (std::size_t i = 0; i < at_rest.size(); ++i) {
    EXPECT_LT((moving.a[i] - at_rest.a[i]).norm(), 1e-9 * at_rest.a[i].norm() + 1e-9);
    EXPECT_NEAR(moving.drho[i], at_rest.drho[i], 1e-9);
    EXPECT_NEAR(moving.de[i], at_rest.de[i], 1e-9);
  }
}

TEST(MovingReferential, AUniformVelocityChangesNoRate) {
  expect_galilean_invariance<1>();
  expect_galilean_invariance<2>();
  expect_galilean_invariance<3>();
}

// At rest the referential term vanishes and the stress pair forces are antisymmetric: the total
// force is zero to round-off on a random gas.
template <int Dim>
void expect_momentum_conserved_at_rest() {
  auto p = random_gas<Dim>(7);
  compute(p, false);
  Vec<Dim> total = Vec<Dim>::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    total += p.m[i] * p.a[i];
    scale += p.m[i] * p.a[i].norm();
  }
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(total.norm(), 1e-13 * scale) << Dim << "D";
}

TEST(MovingReferential, StressForcesConserveMomentum) {
  expect_momentum_conserved_at_rest<1>();
  expect_momentum_conserved_at_rest<2>();
  expect_momentum_conserved_at_rest<3>();
}

// A pressureless homologous expansion v = alpha x (no stress, no viscosity): only the referential
// term acts. With a constant h it is a_i = -alpha^2 sum_j V_j (x_ij . grad W_ij) x_ij, nonzero
// where the neighbourhood is lopsided (near the faces). With a variable h the control volume
// dilates at delta_i = dh_i/dt / h_i = div v_i / Dim (div v from the continuity rate), so
// v_R = (delta_i - alpha) x_ij and a_i = (1 - delta_i / alpha) times the constant-h value,
// particle by particle; where the continuity rate gives div v = Dim alpha (the lattice interior,
// to the kernel's first-moment error) the term is cancelled.
template <int Dim>
void expect_dilation_cancels_the_referential_term() {
  const int n = Dim == 3 ? 10 : (Dim == 2 ? 16 : 40);
  const double dx = 0.01, alpha = 50.0, centre = 0.5 * n * dx;
  auto fixed = testing::lattice_particles<Dim>(n, dx, 1.3);
  for (std::size_t i = 0; i < fixed.size(); ++i)
    fixed.v[i] = alpha * (fixed.x[i] - Vec<Dim>::Constant(centre));
  auto variable = fixed;
  compute(fixed, false);
  compute(variable, true);
  double largest = 0.0, interior_ratio = 0.0;
  for (std::size_t i = 0; i < fixed.size(); ++i) {
    const double delta = -variable.drho[i] / (Dim * variable.rho[i]);
    const Vec<Dim> expected = (1.0 - delta / alpha) * fixed.a[i];
    EXPECT_LT((variable.a[i] - expected).norm(), 1e-9 * (fixed.a[i].norm() + alpha * alpha * dx))
        << Dim << "D particle " << i;
    largest = std::max(largest, fixed.a[i].norm());
    const Vec<Dim> from_centre = fixed.x[i] - Vec<Dim>::Constant(centre);
    if (from_centre.cwiseAbs().maxCoeff() < centre - 3.5 * dx)
      interior_ratio = std::max(interior_ratio, std::abs(1.0 - delta / alpha));
  }
  EXPECT_GT(largest, 0.1 * alpha * alpha * dx) << Dim << "D";
  // The first-moment error of the cubic spline at h = 1.3 dx: 2 % in 1D, below 1 % in 2D and 3D.
  EXPECT_LT(interior_ratio, 0.025) << Dim << "D";
}

TEST(MovingReferential, ADilatingControlVolumeCancelsTheReferentialTermOfAHomologousExpansion) {
  expect_dilation_cancels_the_referential_term<1>();
  expect_dilation_cancels_the_referential_term<2>();
  expect_dilation_cancels_the_referential_term<3>();
}

// A density jump at equal spacing (Sod's tube: masses 8 to 1) in a uniform expansion v = alpha x,
// h = 2 dx (the 1D cubic spline's moments exact on the lattice): the volume-weighted continuity
// gives every particle its own relative rate, drho_i/dt = -rho_i alpha, at the jump too; the
// mass-weighted one gives the light particles beside the jump their heavy neighbours' rate
// (measured: a light particle's rate off by 3.5 times its own; the volume-weighted 3e-15).
TEST(MovingReferential, TheVolumeWeightedContinuityKeepsADensityJumpsRelativeRates) {
  constexpr int n = 80;
  constexpr double dx = 0.01, alpha = 50.0;
  auto mass = testing::lattice_particles<1>(n, dx, 2.0);
  for (std::size_t i = 0; i < mass.size(); ++i) {
    if (mass.x[i][0] > 0.5 * n * dx) {
      mass.rho[i] = 0.125;
      mass.m[i] = 0.125 * dx;
    }
    mass.v[i][0] = alpha * mass.x[i][0];
  }
  auto volume = mass;
  compute(mass, true, ContinuityForm::mass_weighted);
  compute(volume, true, ContinuityForm::volume_weighted);
  double volume_error = 0.0, light_error = 0.0;
  for (std::size_t i = 0; i < mass.size(); ++i) {
    const double x = mass.x[i][0];
    if (x < 4.5 * dx || x > (n - 4.5) * dx) continue;  // beyond the ends' reach
    const double exact = -mass.rho[i] * alpha;
    volume_error = std::max(volume_error, std::abs(volume.drho[i] / exact - 1.0));
    if (mass.rho[i] < 1.0)
      light_error = std::max(light_error, std::abs(mass.drho[i] / exact - 1.0));
  }
  std::printf(
      "density jump: volume-weighted largest relative rate error %.1e, mass-weighted on the "
      "light side %.2f\n",
      volume_error, light_error);
  EXPECT_LT(volume_error, 1e-9);
  EXPECT_GT(light_error, 1.0);
}

}  // namespace
}  // namespace shard
