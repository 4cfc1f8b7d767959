// Periodic boundaries (boundaries/periodic_boundary.hpp, image_particles.hpp):
//   - a periodic cell must follow the interior of a large block that repeats the cell, exactly
//     (up to the round-off of a different summation order) as long as nothing from the block's
//     edges has reached the interior: every SPH sum of the cell is then that of the infinite
//     periodic medium;
//   - a periodic bar carries a standing longitudinal wave at the continuum frequency
//     omega = c_L k (c_L = sqrt((K + 4G/3) / rho), uniaxial strain [computed]; conventional SPH
//     at kappa c_L k, its lattice's gradient factor, below) while the whole bar drifts through
//     the period at c_L / 2, so every particle is wrapped through a face, with momentum
//     conserved to round-off and the wave's energy to the leapfrog's error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "shard/kernels/kernel.hpp"
#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/linear_eos.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/preprocessor/staggered_fill.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/zero_crossings.hpp"

namespace shard {
namespace {

constexpr double kSpacing = 0.5e-3;  // m
constexpr int kCells = 12;           // lattice cells per period
constexpr double kPeriod = kCells * kSpacing;
constexpr double kSpeed = 40.0;  // m/s, V

struct Variant {
  std::string formulation;
  DensityMethod density = DensityMethod::continuity;
  ArtificialViscosityType viscosity = ArtificialViscosityType::monaghan;
};

/// A periodic velocity field of both normal and shear components, with a uniform drift.
Vec<2> velocity(const Vec<2>& x) {
  const double k = 2.0 * std::numbers::pi / kPeriod;
  return kSpeed * Vec<2>(std::sin(k * x[1]) + 0.5 * std::cos(k * x[0]) + 0.5,
                         0.7 * std::sin(k * x[0] + 0.3) + 0.4 * std::sin(k * x[1]) - 0.25);
}

/// Aluminium filling [0, cells dx]^2: one particle per lattice cell, or the staggered sets of
/// stress-point (stress particles at the cells' Gauss points). `periodic`: the cell of the
/// periodic boundaries along x and y, whose stress-point nodes on the upper faces are left to
/// the images of those on the lower ones (stagger_periodic_box).
Model<2> aluminium(const Variant& variant, int cells, bool periodic) {
  Model<2> model;
  model.materials = {make_material(find_material_preset("al-6061-t6"), "al")};
  const double rho0 = model.materials[0].reference_density, size = cells * kSpacing;
  auto& p = model.particles;
  const auto add = [&](const Vec<2>& x, double volume, bool stress) {
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.x[i] = x;
    p.m[i] = rho0 * volume;
    p.rho[i] = rho0;
    p.T[i] = 293.0;
    p.stress_point[i] = stress ? 1 : 0;
    p.id[i] = static_cast<std::int64_t>(i);
    if (!stress) p.v[i] = velocity(x);
  };
  if (variant.formulation == "stress-point") {
    const Vec<2> min = Vec<2>::Zero(), max = Vec<2>::Constant(size);
    const auto fill = periodic ? stagger_periodic_box<2>(min, max, kSpacing, 2)
                               : stagger_box<2>(min, max, kSpacing, 2);
    for (std::size_t k = 0; k < fill.velocity_x.size(); ++k)
      add(fill.velocity_x[k], fill.velocity_volume[k], false);
    for (const Vec<2>& x : fill.stress_x)
      add(x, fill.stress_volume, true);
    model.formulation_settings.viscosity.type = ArtificialViscosityType::von_neumann_richtmyer;
  } else {
    const auto fill = fill_box<2>(Vec<2>::Zero(), Vec<2>::Constant(size), kSpacing);
    for (const Vec<2>& x : fill.x)
      add(x, fill.particle_volume, false);
    model.formulation_settings.viscosity.type = variant.viscosity;
  }
  if (periodic)
    for (int d = 0; d < 2; ++d)
      model.periodic_boundaries.push_back({Vec<2>::Zero(), Vec<2>::Unit(d), size});
  model.formulation = kFormulationNames.parse(variant.formulation, "formulation");
  model.formulation_settings.density = variant.density;
  model.formulation_settings.viscosity.monaghan = {0.5, 1.0};
  // One step size for both models (the block's edges would vote otherwise), well inside the
  // Courant limit; 5 steps: the edges' influence travels at most two kernel supports (2 x 2.6 dx)
  // per rate evaluation, 31 dx in the 6 evaluations, short of the middle cell's 36 dx.
  model.time_step.max_time_step = 5e-9;
  model.end_time = 5 * 5e-9;
  return model;
}

struct Mismatch {
  double position = 0.0;  ///< largest |x - x_block| / dx
  double velocity = 0.0;  ///< largest |v - v_block| / V
  double stress = 0.0;    ///< largest |S - S_block| / largest |S_block|
  double density = 0.0;   ///< largest |rho - rho_block| / rho0
  double stress_scale = 0.0;
  long steps = 0;
  std::size_t images = 0, compared = 0;
};

Mismatch compare_with_block(const Variant& variant) {
  constexpr int repeats = 7, middle = 3;
  Simulation<2> cell(aluminium(variant, kCells, true));
  Simulation<2> block(aluminium(variant, repeats * kCells, false));
  Mismatch m;
  m.images = cell.images().ghost_count();
  // The block's particle at each initial position of its middle repeat of the cell.
  const auto key = [](const Vec<2>& x, bool stress) {
    return std::make_tuple(std::lround(4.0 * x[0] / kSpacing), std::lround(4.0 * x[1] / kSpacing),
                           stress);
  };
  std::map<std::tuple<long, long, bool>, std::int64_t> block_id;
  const Vec<2> shift = Vec<2>::Constant(middle * kPeriod);
  for (std::size_t j = 0; j < block.particles().size(); ++j)
    block_id[key(block.particles().x[j], block.particles().stress_point[j] != 0)] =
        block.particles().id[j];
  std::map<std::int64_t, std::int64_t> partner;
  for (std::size_t i = 0; i < cell.particles().size(); ++i)
    partner[cell.particles().id[i]] =
        block_id.at(key(cell.particles().x[i] + shift, cell.particles().stress_point[i] != 0));
  while (!cell.finished())
    cell.step();
  while (!block.finished())
    block.step();
  m.steps = cell.step_index();
  EXPECT_EQ(block.step_index(), m.steps);
  const auto& w = block.particles();
  const auto& p = cell.particles();
  std::map<std::int64_t, std::size_t> index_of_id;
  for (std::size_t j = 0; j < w.size(); ++j)
    index_of_id[w.id[j]] = j;
  for (std::size_t i = 0; i < p.size(); ++i)
    m.stress_scale = std::max(m.stress_scale, w.S[index_of_id.at(partner.at(p.id[i]))].norm());
  const double rho0 = p.rho[0] > 0 ? 2700.0 : 1.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t j = index_of_id.at(partner.at(p.id[i]));
    m.position = std::max(m.position, (p.x[i] + shift - w.x[j]).norm() / kSpacing);
    m.velocity = std::max(m.velocity, (p.v[i] - w.v[j]).norm() / kSpeed);
    m.stress = std::max(m.stress, (p.S[i] - w.S[j]).norm() / m.stress_scale);
    m.density = std::max(m.density, std::abs(p.rho[i] - w.rho[j]) / rho0);
    ++m.compared;
  }
  return m;
}

class PeriodicBoundaries : public ::testing::TestWithParam<Variant> {};

TEST_P(PeriodicBoundaries, APeriodicCellFollowsTheInteriorOfALargeBlock) {
  const Mismatch m = compare_with_block(GetParam());
  std::printf(
      "%s: %ld steps, %zu particles compared, %zu images; mismatch: x %.2e dx, v %.2e V, S %.2e "
      "(of %.3e Pa), rho %.2e\n",
      GetParam().formulation.c_str(), m.steps, m.compared, m.images, m.position, m.velocity,
      m.stress, m.stress_scale, m.density);
  EXPECT_EQ(m.steps, 5);
  EXPECT_GT(m.stress_scale, 1e6) << "the cell must be strained";
  EXPECT_LT(m.position, 1e-12);
  EXPECT_LT(m.velocity, 1e-10);
  EXPECT_LT(m.stress, 1e-10);
  EXPECT_LT(m.density, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Formulations, PeriodicBoundaries,
    ::testing::Values(Variant{"standard"}, Variant{"standard", DensityMethod::summation},
                      Variant{"cnsph"}, Variant{"moving-referential"},
                      Variant{"standard", DensityMethod::continuity,
                              ArtificialViscosityType::von_neumann_richtmyer},
                      Variant{"stress-point"}),
    [](const ::testing::TestParamInfo<Variant>& info) {
      std::string name = info.param.formulation +
                         (info.param.density == DensityMethod::summation ? "_summation" : "") +
                         (info.param.viscosity == ArtificialViscosityType::von_neumann_richtmyer
                              ? "_bulk_viscosity"
                              : "");
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

/// Elastic steel in 1D (uniaxial strain): linear EOS K, shear modulus G.
constexpr double kRho = 7850.0, kK = 160e9, kG = 80e9;  // kg/m^3, Pa, Pa
const double kWaveSpeed = std::sqrt((kK + 4.0 * kG / 3.0) / kRho);

struct StandingWave {
  double frequency_error = 0.0;  ///< measured omega / (c_L k) - 1
  double energy_change = 0.0;    ///< relative to the wave's energy
  double momentum_change = 0.0;  ///< |P - P0| / P0
  std::size_t wrapped = 0, particles = 0;
};

/// A periodic bar of `cells` cells over L = 40 mm, v = U + A sin(k X) (k = 2 pi / L, A = 1 m/s,
/// U = c_L / 2), run for 2.5 periods of the wave; the wave's amplitude a(t) is the projection of
/// v - U on sin(k X), X the particle's initial position, and its period comes from the zero
/// crossings of a (interpolated linearly in time).
StandingWave standing_wave(const std::string& formulation, int cells) {
  constexpr double length = 0.04, amplitude = 1.0;
  const double dx = length / cells, k = 2.0 * std::numbers::pi / length, drift = 0.5 * kWaveSpeed;
  Model<1> model;
  model.formulation = kFormulationNames.parse(formulation, "formulation");
  Material steel;
  steel.name = "steel";
  steel.eos = std::make_shared<LinearEos>(LinearEosParameters{kRho, kK});
  steel.strength = std::make_shared<ElasticStrength>(ElasticParameters{kG});
  steel.reference_density = kRho;
  model.materials = {steel};
  model.formulation_settings.viscosity.type = ArtificialViscosityType::none;
  auto& p = model.particles;
  const auto add = [&](double x, double volume, bool stress) {
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.x[i] = Vec<1>(x);
    p.m[i] = kRho * volume;
    p.rho[i] = kRho;
    p.T[i] = 298.0;
    p.stress_point[i] = stress ? 1 : 0;
    p.id[i] = static_cast<std::int64_t>(i);
    p.v[i] = Vec<1>(drift + (stress ? 0.0 : amplitude * std::sin(k * x)));
  };
  for (int c = 0; c < cells; ++c) {
    if (formulation == "stress-point") {  // nodes at c dx, stress particles at the centres
      add(c * dx, dx, false);
      add((c + 0.5) * dx, dx, true);
    } else {
      add((c + 0.5) * dx, dx, false);
    }
  }
  model.periodic_boundaries.push_back({Vec<1>::Zero(), Vec<1>::Ones(), length});
  const double period = length / kWaveSpeed;
  model.end_time = 2.5 * period;
  std::vector<double> x0(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    x0[static_cast<std::size_t>(p.id[i])] = p.x[i][0];
  Simulation<1> simulation(std::move(model));
  const auto wave_amplitude = [&] {
    const auto& q = simulation.particles();
    double sum = 0.0, mass = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (q.stress_point[i] != 0) continue;
      sum += q.m[i] * (q.v[i][0] - drift) * std::sin(k * x0[static_cast<std::size_t>(q.id[i])]);
      mass += q.m[i];
    }
    return 2.0 * sum / mass;
  };
  const double e0 = simulation.diagnostics().total_energy();
  const double P0 = simulation.diagnostics().momentum[0];
  // The wave's energy: the total less the drift's 1/2 M U^2 (sum m (v - U) = 0 stays exact).
  double mass = 0.0;
  for (std::size_t i = 0; i < simulation.particles().size(); ++i)
    if (simulation.particles().stress_point[i] == 0) mass += simulation.particles().m[i];
  const double wave_energy = e0 - 0.5 * mass * drift * drift;
  testing::ZeroCrossings crossings;
  crossings.add(simulation.time(), wave_amplitude());
  while (!simulation.finished()) {
    simulation.step();
    crossings.add(simulation.time(), wave_amplitude());
  }
  StandingWave wave;
  EXPECT_EQ(crossings.count(), 5u) << formulation;
  if (crossings.count() >= 2) wave.frequency_error = period / crossings.period() - 1.0;
  const auto& q = simulation.particles();
  for (std::size_t i = 0; i < q.size(); ++i) {
    ++wave.particles;
    EXPECT_GE(q.x[i][0], -0.1 * dx);
    EXPECT_LT(q.x[i][0], length + 0.1 * dx);
    // Drifted beyond the upper face (x0 + U t > L) and found inside the cell: wrapped.
    if (x0[static_cast<std::size_t>(q.id[i])] + drift * simulation.time() > length &&
        q.x[i][0] < length)
      ++wave.wrapped;
  }
  wave.energy_change = (simulation.diagnostics().total_energy() - e0) / wave_energy;
  wave.momentum_change = std::abs(simulation.diagnostics().momentum[0] - P0) / P0;
  std::printf(
      "periodic bar, %s, %d cells, %ld steps: frequency error %+.3f %%, energy change %.1e, "
      "momentum change %.1e, %zu of %zu particles wrapped\n",
      formulation.c_str(), cells, simulation.step_index(), 100.0 * wave.frequency_error,
      wave.energy_change, wave.momentum_change, wave.wrapped, wave.particles);
  return wave;
}

/// kappa = -sum_j dx r_j W'(r_j) over the 1D lattice, h = 1.3 dx: the uncorrected SPH gradient
/// of a linear field on it, kappa times the exact one. Conventional SPH's long waves travel at
/// kappa c_L; the corrected gradients of stress-point reproduce linear fields (kappa = 1).
double lattice_gradient_factor() {
  const Kernel<1> kernel;
  double kappa = 0.0;
  for (int j = 1; j <= 2; ++j)  // r = j dx < 2 h = 2.6 dx
    kappa -= 2.0 * j * kernel.gradient(Vec<1>(j), j, 1.3)[0];
  return kappa;
}

// Measured: standard +1.667 % at 40 cells, +2.202 % at 160 against kappa - 1 = +2.237 % (so
// -0.56 % and -0.03 % from kappa c_L k); stress-point -0.514 % and -0.032 %. The wave's energy
// changes by the leapfrog's error, 1.0e-3 and 2.2e-5 (standard), 9.0e-4 and 1.4e-5
// (stress-point); momentum to 1e-16 - 5e-16; every particle wrapped.
TEST(PeriodicBoundaries, APeriodicBarCarriesAStandingWaveAtTheExactFrequency) {
  const double kappa = lattice_gradient_factor();
  EXPECT_NEAR(kappa, 1.0224, 1e-4);
  for (const std::string formulation : {"standard", "stress-point"}) {
    const double expected = formulation == "standard" ? kappa : 1.0;
    const StandingWave coarse = standing_wave(formulation, 40);
    const StandingWave fine = standing_wave(formulation, 160);
    EXPECT_LT(std::abs((1.0 + coarse.frequency_error) / expected - 1.0), 0.01) << formulation;
    EXPECT_LT(std::abs((1.0 + fine.frequency_error) / expected - 1.0), 0.001) << formulation;
    EXPECT_LT(std::abs(coarse.energy_change), 2e-3) << formulation;
    EXPECT_LT(std::abs(fine.energy_change), 1e-4) << formulation;
    for (const StandingWave& wave : {coarse, fine}) {
      EXPECT_LT(wave.momentum_change, 1e-12) << formulation;
      EXPECT_EQ(wave.wrapped, wave.particles) << formulation << ": every particle crossed a face";
    }
  }
}

TEST(PeriodicBoundaries, AreRefusedWhereImageParticlesCannotServe) {
  auto model = aluminium(Variant{"total-lagrangian"}, 4, true);
  EXPECT_THROW(Simulation<2>{model}, std::invalid_argument);
  model = aluminium(Variant{"standard"}, 4, true);
  model.materials[0].pair_damage = PairDamageModel{};
  EXPECT_THROW(Simulation<2>{model}, std::invalid_argument);
  // A period shorter than the layer of images the kernel needs: 4 cells, h = 1.3 dx.
  model = aluminium(Variant{"standard", DensityMethod::summation}, 2, true);
  EXPECT_THROW(Simulation<2>{model}, std::runtime_error);
}

}  // namespace
}  // namespace shard
