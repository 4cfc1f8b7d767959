// Stress-point SPH (formulations/stress_point.hpp) in 2D and 3D: plane standing waves in an
// infinite elastic medium, a periodic cell (boundaries/periodic_boundary.hpp) of n cells along x,
// the wave's direction, and 6 across (longer than the layer of images). Velocity particles on the
// nodes, stress particles at the cells' 2^Dim Gauss points, as the case file fills them. The
// exact frequencies [computed]: omega = c k with k = 2 pi / (n dx), c = c_L = sqrt((K + 4G/3) /
// rho) for the longitudinal wave v_x = A sin(k x) and c = c_S = sqrt(G / rho) for the shear wave
// v_y = A sin(k x) (plane strain in 2D). Acceptance: within 1.5 % at 20 cells per wavelength
// (0.5 % at 40 in 2D) and converging at second order; momentum to round-off, and the energy to
// the time integrator's error (no viscosity). This is the check that the
// stress-point update stays well defined in 3D (issue 8) on a problem with an exact solution.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/linear_eos.hpp"
#include "shard/preprocessor/staggered_fill.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/zero_crossings.hpp"

namespace shard {
namespace {

constexpr double kRho = 7850.0, kK = 160e9, kG = 80e9;  // steel: kg/m^3, Pa, Pa
constexpr int kAcross = 6;                              // cells across the wave
constexpr double kSpacing = 1e-3, kAmplitude = 0.1;     // m, m/s

struct Wave {
  double frequency_error = 0.0;  ///< omega / (c k) - 1
  double energy_change = 0.0;    ///< relative
  double momentum = 0.0;         ///< |P| / sum m |v|
  double decay = 0.0;            ///< 1 - the largest |amplitude| over the last period / the start's
  long steps = 0;
  std::size_t particles = 0;
};

/// Runs 2.5 periods of the standing wave (component 0: longitudinal, 1: shear) in a periodic cell
/// of `cells` cells along x; the period from the zero crossings of the wave's amplitude, the
/// projection of the velocity particles' v_component on sin(k X) (X the initial position).
template <int Dim>
Wave standing_wave(int cells, int component) {
  Model<Dim> model;
  model.formulation = FormulationKind::stress_point;
  Material steel;
  steel.name = "steel";
  steel.eos = std::make_shared<LinearEos>(LinearEosParameters{kRho, kK});
  steel.strength = std::make_shared<ElasticStrength>(ElasticParameters{kG});
  steel.reference_density = kRho;
  model.materials = {steel};
  model.formulation_settings.viscosity.type = ArtificialViscosityType::none;
  const double length = cells * kSpacing, k = 2.0 * std::numbers::pi / length;
  const double speed = std::sqrt((component == 0 ? kK + 4.0 * kG / 3.0 : kG) / kRho);
  auto& p = model.particles;
  const auto add = [&](const Vec<Dim>& x, double volume, bool stress) {
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.x[i] = x;
    p.m[i] = kRho * volume;
    p.rho[i] = kRho;
    p.T[i] = 298.0;
    p.stress_point[i] = stress ? 1 : 0;
    p.id[i] = static_cast<std::int64_t>(i);
    p.v[i][component] = kAmplitude * std::sin(k * x[0]);
  };
  std::array<int, 3> n{cells, Dim > 1 ? kAcross : 1, Dim > 2 ? kAcross : 1};
  Vec<Dim> size;
  for (int d = 0; d < Dim; ++d)
    size[d] = n[d] * kSpacing;
  // Stress particles at the cells' Gauss points; each node has one cell's volume.
  const auto fill = stagger_periodic_box<Dim>(Vec<Dim>::Zero(), size, kSpacing, 2);
  for (std::size_t q = 0; q < fill.velocity_x.size(); ++q)
    add(fill.velocity_x[q], fill.velocity_volume[q], false);
  for (const Vec<Dim>& x : fill.stress_x)
    add(x, fill.stress_volume, true);
  for (int d = 0; d < Dim; ++d)
    model.periodic_boundaries.push_back({Vec<Dim>::Zero(), Vec<Dim>::Unit(d), n[d] * kSpacing});
  const double period = length / speed;
  model.end_time = 2.5 * period;
  std::vector<double> X(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    X[static_cast<std::size_t>(p.id[i])] = p.x[i][0];
  Simulation<Dim> simulation(std::move(model));
  const auto amplitude = [&] {
    const auto& q = simulation.particles();
    double sum = 0.0, mass = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (q.stress_point[i] != 0) continue;
      sum += q.m[i] * q.v[i][component] * std::sin(k * X[static_cast<std::size_t>(q.id[i])]);
      mass += q.m[i];
    }
    return 2.0 * sum / mass;
  };
  const double e0 = simulation.diagnostics().total_energy();
  testing::ZeroCrossings crossings;
  const double amplitude0 = amplitude();
  crossings.add(0.0, amplitude0);
  double last_peak = 0.0;
  while (!simulation.finished()) {
    simulation.step();
    const double a = amplitude();
    crossings.add(simulation.time(), a);
    if (simulation.time() > 1.5 * period) last_peak = std::max(last_peak, std::abs(a));
  }
  Wave wave;
  EXPECT_EQ(crossings.count(), 5u);
  if (crossings.count() >= 2) wave.frequency_error = period / crossings.period() - 1.0;
  const Diagnostics d = simulation.diagnostics();
  wave.energy_change = (d.total_energy() - e0) / e0;
  double momentum = 0.0;
  for (int c = 0; c < Dim; ++c)
    momentum += d.momentum[c] * d.momentum[c];
  wave.momentum = std::sqrt(momentum) / d.momentum_scale;
  wave.decay = 1.0 - last_peak / std::abs(amplitude0);
  wave.steps = simulation.step_index();
  wave.particles = simulation.particles().size();
  std::printf(
      "stress-point %dD, %s wave, %d cells per wavelength (%zu particles, %ld steps): frequency "
      "error %+.3f %%, amplitude decay over 2 periods %.2e, energy change %.1e, momentum %.1e\n",
      Dim, component == 0 ? "longitudinal" : "shear", cells, wave.particles, wave.steps,
      100.0 * wave.frequency_error, wave.decay, wave.energy_change, wave.momentum);
  return wave;
}

// Measured (2D; 3D within 0.2 points of it): longitudinal -5.35, -1.35 % and shear -5.72, -1.45 %
// at 10 and 20 cells per wavelength, second order. The energy changes by the leapfrog's error
// on the rate form of the stress (7.9e-3 at 10 cells longitudinal, 9.1e-4 at 20; halving the
// Courant number divides it by 6.5), momentum to round-off. The zero-energy-mode viscosity (on,
// at its default 0.1) leaves the frequencies as they are to 0.001 points and damps the waves at
// third order: amplitude lost over two periods 1.28e-2, 1.61e-3, 2.05e-4 (shear) and 4.2e-3,
// 4.1e-4, 8.2e-5 (longitudinal, net of the leapfrog's gain: -4.0e-3, -6.9e-4, -3.4e-5 without
// it) at 10, 20, 40 cells per wavelength; at alpha = 1, ten times as much.
void expect_second_order(const Wave& coarse, const Wave& fine) {
  EXPECT_LT(std::abs(coarse.frequency_error), 0.07);
  EXPECT_LT(std::abs(fine.frequency_error), 0.015);
  EXPECT_GT(std::abs(coarse.frequency_error), 3.0 * std::abs(fine.frequency_error))
      << "second order: a quarter of the error at twice the resolution";
  EXPECT_LT(std::abs(coarse.energy_change), 1e-2);
  EXPECT_LT(std::abs(fine.energy_change), 1.5e-3);
  EXPECT_LT(std::abs(fine.decay), 5e-3) << "the zero-energy-mode viscosity damps a smooth wave";
  EXPECT_LT(coarse.momentum, 1e-12);
  EXPECT_LT(fine.momentum, 1e-12);
}

TEST(StressPointWaves, LongitudinalAndShearWavesIn2DAtTheExactFrequencies) {
  for (const int component : {0, 1}) {
    const Wave coarse = standing_wave<2>(10, component), fine = standing_wave<2>(20, component);
    expect_second_order(coarse, fine);
    if (component == 1) {
      EXPECT_GT(coarse.decay, 4.0 * fine.decay) << "the viscosity's damping falls at third order";
    }
    EXPECT_LT(std::abs(standing_wave<2>(40, component).frequency_error), 0.005);
  }
}

// 3D costs 8 times the particles (stress-point's scatter is serial): the longitudinal wave at two
// resolutions, the shear wave at the coarse one, which must match 2D's plane wave.
TEST(StressPointWaves, LongitudinalAndShearWavesIn3DAtTheExactFrequencies) {
  expect_second_order(standing_wave<3>(10, 0), standing_wave<3>(20, 0));
  const Wave shear = standing_wave<3>(10, 1);
  EXPECT_NEAR(shear.frequency_error, standing_wave<2>(10, 1).frequency_error, 0.005);
  EXPECT_LT(std::abs(shear.energy_change), 1e-2);
  EXPECT_LT(shear.momentum, 1e-12);
}

}  // namespace
}  // namespace shard
