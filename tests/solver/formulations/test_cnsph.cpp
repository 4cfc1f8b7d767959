// Corrected normalised SPH: the patch test (docs/validation.md, case A2), pair antisymmetry (A6),
// conservation of linear and angular momentum over a free-body run (A3) and of energy, no stress
// from a rigid rotation (A4).

#include "shard/formulations/cnsph.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <numbers>
#include <random>

#include "shard/materials/ideal_gas.hpp"
#include "shard/materials/strength_update.hpp"
#include "shard/neighbours/neighbour_search.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/elastic_material.hpp"
#include "support/lattice.hpp"
#include "support/rate_balance.hpp"

namespace shard {
namespace {

/// A2: on a box with free faces, edges and corners (lattice, then jittered, h varying), the
/// corrected gradient reproduces the gradient of a constant and of a linear field at every
/// particle, and the Shepard-normalised kernel sums to one.
template <int Dim>
void expect_patch_test(bool jittered) {
  auto p = testing::lattice_particles<Dim>(Dim == 3 ? 7 : 12, 0.01, 1.3);
  if (jittered) testing::jitter(p, 0.002, 0.2, 17);
  NeighbourSearch<Dim> search;
  search.rebuild(p);
  KernelCorrection<Dim> correction(KernelType::cubic_spline);
  correction.update(p, search.pairs());
  ASSERT_EQ(correction.uncorrected_count(), 0u);
  Vec<Dim> a;
  for (int d = 0; d < Dim; ++d)
    a[d] = 1.5 - 0.7 * d;  // f(x) = a . x + 3
  auto f = [&](const Vec<Dim>& x) { return a.dot(x) + 3.0; };
  const Kernel<Dim> W(KernelType::cubic_spline);
  for (std::size_t i = 0; i < p.size(); ++i) {
    Vec<Dim> grad_linear = Vec<Dim>::Zero(), grad_constant = Vec<Dim>::Zero();
    double shepard = p.m[i] / p.rho[i] * W.value(0.0, p.h[i]);
    for (const auto j : search.pairs().of(i)) {
      const Vec<Dim> x_ij = p.x[i] - p.x[j];
      const double r = x_ij.norm(), h_ij = 0.5 * (p.h[i] + p.h[j]);
      const double V_j = p.m[j] / p.rho[j];
      const Vec<Dim> G = correction.gradient(i, x_ij, r, h_ij);
      grad_linear += V_j * (f(p.x[j]) - f(p.x[i])) * G;
      grad_constant += V_j * (3.0 - 3.0) * G;
      shepard += V_j * W.value(r, h_ij);
    }
    EXPECT_LT((grad_linear - a).norm(), 1e-10 * a.norm()) << Dim << "D particle " << i;
    EXPECT_EQ(grad_constant.norm(), 0.0);
    EXPECT_NEAR(shepard / correction.shepard_sum(i), 1.0, 1e-12);
  }
}

TEST(Cnsph, PatchTestOnALatticeWithFreeSurfacesAndCorners) {
  expect_patch_test<1>(false);
  expect_patch_test<2>(false);
  expect_patch_test<3>(false);
}

TEST(Cnsph, PatchTestOnJitteredParticlesWithVariableH) {
  expect_patch_test<1>(true);
  expect_patch_test<2>(true);
  expect_patch_test<3>(true);
}

/// A gas block with a random velocity field plus a rigid spin, a Gaussian overpressure and
/// variable density: every pair term is exercised.
template <int Dim>
Model<Dim> free_body(const std::string& viscosity) {
  Model<Dim> model;
  model.particles = testing::lattice_particles<Dim>(Dim == 3 ? 8 : 16, 0.01, 1.3);
  testing::jitter(model.particles, 0.001, 0.0, 23);
  auto& p = model.particles;
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const IdealGas gas({1.4});
  const Vec<Dim> centre = Vec<Dim>::Constant(0.5 * (Dim == 3 ? 8 : 16) * 0.01);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<Dim> r = p.x[i] - centre;
    for (int d = 0; d < Dim; ++d)
      p.v[i][d] = 3.0 * u(random);
    if constexpr (Dim >= 2) {
      p.v[i][0] += -40.0 * r[1];  // rigid spin about the centre, 40 rad/s
      p.v[i][1] += 40.0 * r[0];
    }
    const double pressure = 1.0e5 * (1.0 + 2.0 * std::exp(-r.squaredNorm() / 4e-4));
    p.e[i] = gas.specific_energy_for_pressure(p.rho[i], pressure);
  }
  model.materials = {{"air", std::make_shared<IdealGas>(IdealGasParameters{1.4})}};
  model.formulation = FormulationKind::cnsph;
  model.formulation_settings.viscosity.type = artificial_viscosity_type_from_name(viscosity);
  // The gas expands freely into vacuum; the run is the 1000 steps of case A3 (docs/validation.md)
  // at a fixed step of about a quarter of the initial Courant limit (without the cap, dt grows with
  // the expansion). The energy error is the leapfrog's, second order in dt: with no viscosity in 3D
  // it was 2.7e-4 at dt = 2e-6 s and 7.3e-5 at 1e-6 s (standard SPH: 9.2e-5 at 2e-6 s).
  model.end_time = 1.0;
  model.max_steps = 1000;
  model.time_step.max_time_step = 5.0e-7;
  return model;
}

/// Angular momentum about the origin (z component in 2D; the vector norm scale in 3D).
template <int Dim>
Eigen::Vector3d angular_momentum(const Particles<Dim>& p) {
  Eigen::Vector3d L = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
    for (int d = 0; d < Dim; ++d) {
      x[d] = p.x[i][d];
      v[d] = p.v[i][d];
    }
    L += p.m[i] * x.cross(v);
  }
  return L;
}

template <int Dim>
double angular_momentum_scale(const Particles<Dim>& p) {
  double scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    scale += p.m[i] * p.x[i].norm() * p.v[i].norm();
  return scale;
}

/// A3: 1000 steps of a free body: linear momentum to 1e-12 of sum m |v|, angular momentum to
/// 1e-10 of sum m |x| |v|, total energy to the time-integration error.
template <int Dim>
void expect_free_body_conservation(const std::string& viscosity) {
  Simulation<Dim> simulation(free_body<Dim>(viscosity));
  const auto start = simulation.diagnostics();
  const Eigen::Vector3d L0 = angular_momentum(simulation.particles());
  while (!simulation.finished())
    simulation.step();
  ASSERT_EQ(simulation.step_index(), 1000);
  const auto end = simulation.diagnostics();
  for (int d = 0; d < 3; ++d)
    EXPECT_LT(std::abs(end.momentum[d] - start.momentum[d]), 1e-12 * end.momentum_scale)
        << Dim << "D " << viscosity;
  const Eigen::Vector3d L = angular_momentum(simulation.particles());
  EXPECT_LT((L - L0).norm(), 1e-10 * angular_momentum_scale(simulation.particles()))
      << Dim << "D " << viscosity;
  EXPECT_LT(std::abs(end.total_energy() - start.total_energy()), 2e-4 * start.total_energy())
      << Dim << "D " << viscosity;
}

TEST(Cnsph, FreeBodyConservesLinearAndAngularMomentum) {
  for (const std::string viscosity : {"none", "monaghan", "von-neumann-richtmyer"})
    expect_free_body_conservation<2>(viscosity);
  expect_free_body_conservation<3>("monaghan");
  expect_free_body_conservation<1>("monaghan");
}

/// A4: a 2D elastic steel block of 12 x 12 particles (free faces and corners) driven through one
/// revolution of a rigid rotation, x_i(t) = R(omega t) (x0_i - c) + c, v_i = omega e_z x (x_i - c),
/// at omega = 50 rad/s in 360 steps; its density and deviatoric stress are integrated from
/// `formulation`'s rates (forward Euler, the Jaumann rate of materials/strength_update.hpp).
/// Returns the largest |S| over the particles and the run, in units of rho0 c^2 = K + 4G/3,
/// and the largest |rho / rho0 - 1| in `density_error`.
double spurious_stress_of_a_revolution(const std::string& formulation, double& density_error) {
  constexpr double dx = 0.01, rho0 = 7850, K = 160e9, G = 80e9, omega = 50.0;
  constexpr int steps = 360;
  auto p = testing::lattice_particles<2>(12, dx, 1.3, rho0);
  const std::vector<Material> materials{testing::elastic_material("steel", rho0, K, G)};
  FormulationSettings settings;
  settings.velocity_gradient = true;
  const auto rates =
      make_formulation<2>(kFormulationNames.parse(formulation, "formulation"), settings);
  const std::vector<Vec<2>> x0 = p.x;
  const Vec<2> centre = Vec<2>::Constant(0.06);
  const double dt = 2.0 * std::numbers::pi / omega / steps;
  NeighbourSearch<2> search;
  double worst_S = 0.0;
  density_error = 0.0;
  for (int n = 0; n <= steps; ++n) {
    const Mat<2> R = Eigen::Rotation2Dd(omega * n * dt).toRotationMatrix();
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.x[i] = R * (x0[i] - centre) + centre;
      const Vec<2> r = p.x[i] - centre;
      p.v[i] = omega * Vec<2>(-r[1], r[0]);
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      worst_S = std::max(worst_S, p.S[i].norm() / (K + 4.0 * G / 3.0));
      density_error = std::max(density_error, std::abs(p.rho[i] / rho0 - 1.0));
    }
    if (n == steps) break;
    search.rebuild(p);
    if (!rates->integrates_density()) rates->update_density(p, search.pairs());
    update_thermodynamic_state(materials, p);
    rates->compute_rates(p, search.pairs());
    set_deviatoric_stress_rate(materials, p);
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.S[i] += dt * p.dS[i];
      if (rates->integrates_density()) p.rho[i] += dt * p.drho[i];
    }
  }
  std::printf("A4 %s: one revolution, max |S| %.2e of rho0 c^2, max |rho/rho0 - 1| %.2e\n",
              formulation.c_str(), worst_S, density_error);
  return worst_S;
}

/// A4 (docs/validation.md): no spurious stress, max |S| below 1e-6 of rho c^2 after one revolution.
/// The corrected gradient is exact for the linear velocity field of the rotation at every particle
/// (A2), so D = 0 and the Jaumann rate creates no stress. Conventional SPH fails the same check
/// (its gradient misses the linear field at the free faces, where D then is not zero): the check
/// can fail, and CNSPH's correction is what passes it.
TEST(Cnsph, RigidRotationCreatesNoStress) {
  double cnsph_density = 0.0, standard_density = 0.0;
  EXPECT_LT(spurious_stress_of_a_revolution("cnsph", cnsph_density), 1e-6);
  EXPECT_LT(cnsph_density, 1e-10);
  EXPECT_GT(spurious_stress_of_a_revolution("standard", standard_density), 1e-3)
      << "conventional SPH is expected to fail A4";
}

TEST(Cnsph, PairForcesAreAntisymmetricAndConserveEnergy) {
  // A small 2D cluster in which every A_i is regular (two particles alone would leave A_i
  // singular in 2D and 3D).
  auto p = testing::stressed_cluster(4, 0.3, 5, 1.0e5, 1.0e4);
  NeighbourSearch<2> search;
  search.rebuild(p);
  FormulationSettings settings;
  Cnsph<2> cnsph(settings);
  cnsph.compute_rates(p, search.pairs());
  ASSERT_EQ(cnsph.correction().uncorrected_count(), 0u);
  const auto balance = testing::rate_balance(p);
  EXPECT_LT(balance.force.norm(), 1e-13 * balance.scale);
  EXPECT_LT(std::abs(balance.torque), 1e-13 * balance.scale);
  EXPECT_LT(std::abs(balance.power), 1e-13 * balance.scale);
}

}  // namespace
}  // namespace shard
