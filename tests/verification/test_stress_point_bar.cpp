// Non-collocational (stress-point) SPH (formulations/stress_point.hpp; Vignjevic, Campbell &
// Libersky 2000) on a 1D elastic bar (linear EOS K and elastic G in uniaxial strain, steel):
//   - the zero-energy mode: a velocity that alternates from particle to particle. Collocated
//     `standard` SPH computes no strain rate from it (the mode carries no strain energy): its
//     kinetic energy stays and the zigzag displacement grows linearly. Stress-point SPH strains
//     the stress particles between the velocity particles: the mode oscillates, its displacement
//     stays bounded, and the bulk viscosity at the stress particles damps it. Acceptance (the
//     issue): energy in the mode below 1 % of the collocated one at the end, both runs with the
//     von Neumann-Richtmyer bulk viscosity.
//   - the essential boundary condition: a bar clamped at x = 0 (its end velocity particle held)
//     and free at x = L vibrates in its first mode at f1 = c_L / (4 L), c_L = sqrt((K + 4G/3) /
//     rho) [computed]; acceptance 2 %.
// Both also check that the semi-discrete equations conserve momentum and energy.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "shard/case/case_reader.hpp"
#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/linear_eos.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/preprocessor/staggered_fill.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/sample_path.hpp"
#include "support/zero_crossings.hpp"

namespace shard {
namespace {

constexpr double rho0 = 7850.0;  // kg/m^3
constexpr double K = 160e9;      // Pa
constexpr double G = 80e9;       // Pa
const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);

Material steel() {
  Material m;
  m.name = "steel";
  m.eos = std::make_shared<LinearEos>(LinearEosParameters{rho0, K});
  m.strength = std::make_shared<ElasticStrength>(ElasticParameters{G});
  m.reference_density = rho0;
  return m;
}

/// Steel particles filling the box [lo, hi] at spacing dx: the staggered sets for stress-point
/// (`points` stress particles per cell direction), one particle per cell otherwise; the velocity
/// v(x) on the velocity (or ordinary) particles. `periodic`: the box is a periodic cell, whose
/// stress-point nodes on the upper faces are left to the images of the lower ones
/// (stagger_periodic_box).
template <int Dim, class Velocity>
Particles<Dim> steel_box(const std::string& formulation, const Vec<Dim>& lo, const Vec<Dim>& hi,
                         double dx, int points, Velocity v, bool periodic = false) {
  Particles<Dim> p;
  const auto add = [&](const Vec<Dim>& x, double volume, bool stress) {
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.x[i] = x;
    p.m[i] = rho0 * volume;
    p.rho[i] = rho0;
    p.T[i] = 298.0;
    p.stress_point[i] = stress ? 1 : 0;
    p.id[i] = static_cast<std::int64_t>(i);
    if (!stress) p.v[i] = v(x);
  };
  if (formulation == "stress-point") {
    const auto fill = periodic ? stagger_periodic_box<Dim>(lo, hi, dx, points)
                               : stagger_box<Dim>(lo, hi, dx, points);
    for (std::size_t k = 0; k < fill.velocity_x.size(); ++k)
      add(fill.velocity_x[k], fill.velocity_volume[k], false);
    for (const Vec<Dim>& x : fill.stress_x)
      add(x, fill.stress_volume, true);
  } else {
    const auto fill = fill_box<Dim>(lo, hi, dx);
    for (const Vec<Dim>& x : fill.x)
      add(x, fill.particle_volume, false);
  }
  return p;
}

/// A bar [0, length] of `cells` cells (steel_box), velocity v0(x) along it.
template <class Velocity>
Model<1> bar(const std::string& formulation, double length, int cells, Velocity v0) {
  Model<1> model;
  model.formulation = kFormulationNames.parse(formulation, "formulation");
  model.materials = {steel()};
  model.body_names = {"bar"};
  model.formulation_settings.viscosity.type = ArtificialViscosityType::none;
  model.particles = steel_box<1>(formulation, Vec<1>(0.0), Vec<1>(length), length / cells, 1,
                                 [&](const Vec<1>& x) { return Vec<1>(v0(x[0])); });
  return model;
}

/// Mass-weighted projections of the velocity and displacement on the alternating pattern
/// (-1)^k of the velocity particles ordered by position: the zero-energy mode's amplitude.
struct Mode {
  double velocity = 0.0;      ///< m/s
  double displacement = 0.0;  ///< m
  double energy = 0.0;        ///< J/m^2: 1/2 M velocity^2
};

Mode alternating_mode(const Particles<1>& p, const std::vector<double>& x0_of_id, double from,
                      double to) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x0 = x0_of_id[static_cast<std::size_t>(p.id[i])];
    if (p.stress_point[i] == 0 && x0 >= from && x0 <= to) order.push_back(i);
  }
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return p.x[a][0] < p.x[b][0]; });
  Mode mode;
  double mass = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    mode.velocity += sign * p.m[i] * p.v[i][0];
    mode.displacement += sign * p.m[i] * (p.x[i][0] - x0_of_id[static_cast<std::size_t>(p.id[i])]);
    mass += p.m[i];
  }
  mode.velocity /= mass;
  mode.displacement /= mass;
  mode.energy = 0.5 * mass * mode.velocity * mode.velocity;
  return mode;
}

struct ModeRun {
  Mode start, end;
  double max_displacement = 0.0;
  double energy_change = 0.0;  ///< relative to the initial total energy
  double momentum = 0.0;       ///< |sum m v| at the end over sum m |v| at the start
};

// A bar of 2000 cells, the mode measured on its middle [0.3, 0.7] m, which the waves from the
// free ends (500 cells deep by the end) do not reach.
ModeRun run_alternating_mode(const std::string& formulation, bool viscosity, double hourglass) {
  constexpr double length = 1.0, amplitude = 0.1, from = 0.3, to = 0.7;
  constexpr int cells = 2000;
  Model<1> model = bar(formulation, length, cells, [&](double x) {
    return amplitude *
           (std::lround(x / (length / cells) - (formulation == "stress-point" ? 0.0 : 0.5)) % 2 == 0
                ? 1.0
                : -1.0);
  });
  if (viscosity)
    model.formulation_settings.viscosity.type = ArtificialViscosityType::von_neumann_richtmyer;
  model.formulation_settings.stress_point_hourglass_viscosity = hourglass;
  model.end_time = 500.0 * (length / cells) / c_L;
  std::vector<double> x0(model.particles.size());
  for (std::size_t i = 0; i < x0.size(); ++i)
    x0[static_cast<std::size_t>(model.particles.id[i])] = model.particles.x[i][0];
  Simulation<1> simulation(std::move(model));
  ModeRun run;
  run.start = alternating_mode(simulation.particles(), x0, from, to);
  const double e0 = simulation.diagnostics().total_energy();
  const double scale0 = simulation.diagnostics().momentum_scale;
  while (!simulation.finished()) {
    simulation.step();
    run.max_displacement =
        std::max(run.max_displacement,
                 std::abs(alternating_mode(simulation.particles(), x0, from, to).displacement));
  }
  run.end = alternating_mode(simulation.particles(), x0, from, to);
  run.energy_change = (simulation.diagnostics().total_energy() - e0) / e0;
  run.momentum = std::abs(simulation.diagnostics().momentum[0]) / scale0;
  std::printf(
      "zero-energy mode, %s%s, zero-energy-mode viscosity %.2f, %ld steps: mode energy %.3e -> "
      "%.3e J/m^2 (%.2e of the start), zigzag displacement at most %.3e m (end %.3e), energy "
      "change %.2e, momentum %.2e\n",
      formulation.c_str(), viscosity ? " + bulk viscosity" : "", hourglass, simulation.step_index(),
      run.start.energy, run.end.energy, run.end.energy / run.start.energy, run.max_displacement,
      run.end.displacement, run.energy_change, run.momentum);
  return run;
}

TEST(StressPoint, ResistsTheZeroEnergyModeOfCollocatedSph) {
  const double default_hourglass = FormulationSettings{}.stress_point_hourglass_viscosity;
  const ModeRun collocated = run_alternating_mode("standard", true, 0.0);
  const ModeRun staggered = run_alternating_mode("stress-point", true, 0.0);
  const ModeRun undamped = run_alternating_mode("stress-point", false, 0.0);
  const ModeRun by_default = run_alternating_mode("stress-point", true, default_hourglass);
  constexpr double amplitude = 0.1, duration = 500.0 * 0.5e-3;  // m/s; c_L t, m
  const double drift = amplitude * duration / c_L;              // A t [computed]
  // Collocated: no strain rate, no force, no viscosity (div v = 0) while the lattice is regular:
  // the particles drift apart in the zigzag, at first at A t (measured 0.61 A t at the end, once
  // the uneven spacing couples the mode to the stress).
  EXPECT_GT(std::abs(collocated.end.displacement), 0.5 * drift);
  // Stress-point: the stress particles resist the zigzag, which oscillates instead (displacement
  // at most 1.4 % of the collocated drift, measured) ...
  EXPECT_LT(undamped.max_displacement, 0.02 * std::abs(collocated.end.displacement));
  // ... and with the bulk viscosity at the stress particles its energy is dissipated: below 1 % of
  // the collocated mode's at the end (measured 0.36 %; 1.2e-2 against 3.2 J/m^2).
  EXPECT_LT(staggered.end.energy, 0.01 * collocated.end.energy);
  // The zero-energy-mode viscosity (on by default) takes the rest (measured 9e-17 J/m^2), and the
  // heat it makes keeps the total energy (measured 1.3e-5, as the bulk viscosity alone).
  EXPECT_LT(by_default.end.energy, 1e-6 * collocated.end.energy);
  EXPECT_LT(std::abs(by_default.energy_change), 1e-4);
  EXPECT_LT(by_default.momentum, 1e-12);
  // The adjoint gradient conserves momentum to round-off; without viscosity the energy changes
  // by the leapfrog's error on this, the shortest, mode (measured 6.2e-3).
  EXPECT_LT(undamped.momentum, 1e-12);
  EXPECT_LT(std::abs(undamped.energy_change), 1e-2);
}

/// Runs `simulation` to its end and returns the period of its free end's velocity, from the zero
/// crossings (interpolated linearly in time, half a period apart) of the velocity particle
/// farthest along x; expects 5 crossings.
double tip_velocity_period(Simulation<1>& simulation) {
  std::int64_t tip = -1;
  double tip_x = -1.0;
  for (std::size_t i = 0; i < simulation.particles().size(); ++i)
    if (simulation.particles().stress_point[i] == 0 && simulation.particles().x[i][0] > tip_x) {
      tip_x = simulation.particles().x[i][0];
      tip = simulation.particles().id[i];
    }
  const auto tip_velocity = [&] {
    const auto& q = simulation.particles();
    for (std::size_t i = 0; i < q.size(); ++i)
      if (q.id[i] == tip) return q.v[i][0];
    return 0.0;
  };
  testing::ZeroCrossings crossings;
  crossings.add(simulation.time(), tip_velocity());
  while (!simulation.finished()) {
    simulation.step();
    crossings.add(simulation.time(), tip_velocity());
  }
  EXPECT_EQ(crossings.count(), 5u);
  return crossings.period();
}

/// A free 2D steel block [0, n dx]^2 with the checkerboard velocity v_x = A (-1)^(i + j) on the
/// velocity (or ordinary) particles of lattice cell (i, j): the 2D zero-energy mode of collocated
/// SPH. Returns the mode's kinetic energy and its displacement amplitude over the block's middle
/// [0.35, 0.65] n dx (beyond the reach of the waves from the free edges by the end), at the end.
Mode checkerboard_mode(const std::string& formulation, double duration, int points,
                       double hourglass) {
  constexpr int n = 100;
  constexpr double dx = 1e-3, amplitude = 0.1;
  Model<2> model;
  model.formulation = kFormulationNames.parse(formulation, "formulation");
  model.materials = {steel()};
  model.body_names = {"block"};
  model.formulation_settings.viscosity.type = ArtificialViscosityType::von_neumann_richtmyer;
  model.formulation_settings.stress_point_hourglass_viscosity = hourglass;
  const double offset = formulation == "stress-point" ? 0.0 : 0.5;
  model.particles = steel_box<2>(
      formulation, Vec<2>(0.0, 0.0), Vec<2>(n * dx, n * dx), dx, points, [&](const Vec<2>& x) {
        const long parity = std::lround(x[0] / dx - offset) + std::lround(x[1] / dx - offset);
        return Vec<2>(amplitude * (parity % 2 == 0 ? 1.0 : -1.0), 0.0);
      });
  auto& p = model.particles;
  model.end_time = duration;
  std::vector<Vec<2>> x0(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    x0[static_cast<std::size_t>(p.id[i])] = p.x[i];
  Simulation<2> simulation(std::move(model));
  while (!simulation.finished())
    simulation.step();
  const auto& q = simulation.particles();
  Mode mode;
  double mass = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Vec<2>& X = x0[static_cast<std::size_t>(q.id[i])];
    if (q.stress_point[i] != 0 || X.minCoeff() < 0.42 * n * dx || X.maxCoeff() > 0.58 * n * dx)
      continue;
    const long parity = std::lround(X[0] / dx - offset) + std::lround(X[1] / dx - offset);
    const double sign = parity % 2 == 0 ? 1.0 : -1.0;
    mode.velocity += sign * q.m[i] * q.v[i][0];
    mode.displacement += sign * q.m[i] * (q.x[i][0] - X[0]);
    mass += q.m[i];
  }
  mode.velocity /= mass;
  mode.displacement /= mass;
  mode.energy = 0.5 * mass * mode.velocity * mode.velocity;
  std::printf(
      "2D checkerboard mode, %s (%s, zero-energy-mode viscosity %.2f), %ld steps: mode velocity "
      "%.4f m/s (start %.1f), energy %.3e J/m, displacement %.3e m\n",
      formulation.c_str(),
      formulation != "stress-point" ? "collocated"
      : points == 1                 ? "stress particles at the cell centres"
                                    : "stress particles at the Gauss points",
      hourglass, simulation.step_index(), mode.velocity, amplitude, mode.energy, mode.displacement);
  return mode;
}

/// The checkerboard of checkerboard_mode on an infinite plate: the periodic cell [0, n dx]^2 with
/// periodic boundaries along x and y (boundaries/periodic_boundary.hpp), so no wave from an edge
/// ever reaches it and it can run as long as needed. For stress-point the velocity particles sit
/// on the nodes i dx, 0 <= i < n, each with the full cell volume (the nodes of the upper faces
/// are the images of those of the lower ones), and the stress particles at every cell's Gauss
/// points; otherwise one particle at each cell centre. The mode is measured over the whole cell;
/// `samples` > 0 records its kinetic energy that many times during the run.
struct PeriodicMode {
  Mode end;
  /// (t c_L / dx, the mode's kinetic energy over the start's), `samples` times during the run
  std::vector<std::array<double, 2>> history;
  double max_displacement = 0.0;  ///< m, the largest |displacement| of the mode during the run
  double energy_change = 0.0;     ///< relative change of the total energy
  double momentum = 0.0;          ///< |P| at the end / sum m |v| at the start
};

PeriodicMode periodic_checkerboard_mode(const std::string& formulation, double duration,
                                        double hourglass, int samples = 0) {
  constexpr int n = 16;
  constexpr double dx = 1e-3, amplitude = 0.1, L = n * dx;
  Model<2> model;
  model.formulation = kFormulationNames.parse(formulation, "formulation");
  model.materials = {steel()};
  model.body_names = {"plate"};
  model.formulation_settings.viscosity.type = ArtificialViscosityType::von_neumann_richtmyer;
  model.formulation_settings.stress_point_hourglass_viscosity = hourglass;
  const bool staggered = formulation == "stress-point";
  const double offset = staggered ? 0.0 : 0.5;
  const auto sign_at = [&](const Vec<2>& x) {
    const long parity = std::lround(x[0] / dx - offset) + std::lround(x[1] / dx - offset);
    return parity % 2 == 0 ? 1.0 : -1.0;
  };
  model.particles = steel_box<2>(
      formulation, Vec<2>(0.0, 0.0), Vec<2>(L, L), dx, 2,
      [&](const Vec<2>& x) { return Vec<2>(amplitude * sign_at(x), 0.0); }, true);
  auto& p = model.particles;
  for (int d = 0; d < 2; ++d)
    model.periodic_boundaries.push_back({Vec<2>::Zero(), Vec<2>::Unit(d), L});
  model.end_time = duration;
  std::vector<Vec<2>> x0(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    x0[static_cast<std::size_t>(p.id[i])] = p.x[i];
  Simulation<2> simulation(std::move(model));
  const auto measure = [&] {
    const auto& q = simulation.particles();
    Mode mode;
    double mass = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (q.stress_point[i] != 0) continue;
      const Vec<2>& X = x0[static_cast<std::size_t>(q.id[i])];
      // The displacement modulo the period: a particle may have been wrapped.
      const double u = q.x[i][0] - X[0];
      const double sign = sign_at(X);
      mode.velocity += sign * q.m[i] * q.v[i][0];
      mode.displacement += sign * q.m[i] * (u - L * std::round(u / L));
      mass += q.m[i];
    }
    mode.velocity /= mass;
    mode.displacement /= mass;
    mode.energy = 0.5 * mass * mode.velocity * mode.velocity;
    return mode;
  };
  PeriodicMode run;
  const double e0 = simulation.diagnostics().total_energy();
  const double scale0 = simulation.diagnostics().momentum_scale;
  const double mode_energy0 = measure().energy;
  int printed = 0;
  while (!simulation.finished()) {
    simulation.step();
    const Mode m = measure();
    run.max_displacement = std::max(run.max_displacement, std::abs(m.displacement));
    if (samples > 0 && simulation.time() >= duration * (printed + 1) / samples) {
      ++printed;
      run.history.push_back({simulation.time() * c_L / dx, m.energy / mode_energy0});
    }
  }
  run.end = measure();
  run.energy_change = (simulation.diagnostics().total_energy() - e0) / e0;
  const Diagnostics d = simulation.diagnostics();
  run.momentum = std::hypot(d.momentum[0], d.momentum[1]) / scale0;
  std::printf(
      "periodic 2D checkerboard mode, %s (zero-energy-mode viscosity %.2f), %ld steps to %.0f "
      "dx/c_L: mode velocity %.4f m/s (start %.1f), mode kinetic energy %.2e of the start, "
      "displacement at most %.3e m (end %.3e), energy change %.2e, momentum %.1e\n",
      formulation.c_str(), hourglass, simulation.step_index(), duration * c_L / dx,
      run.end.velocity, amplitude, run.end.energy / mode_energy0, run.max_displacement,
      run.end.displacement, run.energy_change, run.momentum);
  return run;
}

// The infinite plate over ten times the free plate's duration (400 dx / c_L): collocated SPH
// keeps the checkerboard's velocity (no edge disturbs it: the zero-energy mode; measured 0.0998
// m/s at the end, the uneven spacing's slow coupling) and drifts at A t (6.860e-6 m against
// 6.862e-6). Stress-point with Gauss-point stress particles turns it into an oscillation of
// period about 30 dx / c_L whose displacement stays bounded (measured at most 8.0e-8 m, 1.2 % of
// the collocated drift) for the whole run, with momentum to round-off (3e-16) and the total
// energy within 1.0e-3. Its energy is exchanged, not dissipated:
// the mode's kinetic energy still peaks at about half the start's at the end (its strain is
// mostly deviatoric, which the bulk viscosity does not damp), so the issue's "energy in the mode
// below 1 %" is met by the 1D bar (above), not by this 2D mode.
// The kernel's width decides how stiff the mode is: the corrected gradient at a stress particle
// averages the alternating velocities over its support. Measured with smoothing_length_factor
// (h = eta dx for the nodes, eta dx / 2 for the Gauss points) at 400 dx / c_L: mode kinetic
// energy at the end 0.92 of the start at eta = 1.6 (nearly a zero-energy mode: displacement
// 2.4e-6 m), 0.37 at 1.3 (this test), 2e-4 at 1.2, 3e-4 at 1.1 and 1e-5 at 1.0, where the bulk
// viscosity then takes it. But the narrower kernels cost accuracy elsewhere: total energy change
// 1.0e-3, 4.4e-3, 1.0e-2 and 2.2e-2 at 1.3, 1.2, 1.1 and 1.0; at 1.0 the undamped 1D mode of the
// test above gains 77 % of its energy, the C3 stress-point rings lose their mirror symmetry
// (1.2e-4 m/s across), and at 1.1 the stress-point D1 Taylor bar's time step fell to 8e-10 s by
// 11 us (at 1.3 it stayed above 1e-8 s to 23 us; both measured before the stress particles
// followed the constrained velocities). So the default stays 1.3.
// With the zero-energy-mode viscosity (formulations/stress_point.hpp; the default 0.1) the mode's
// energy becomes heat: its kinetic energy is 7e-4 of the start's by 40 dx / c_L and 1e-27 at the
// end, its displacement 2.4e-11 m, momentum 3.4e-17, and the total energy within 1.9e-4 (the
// leapfrog's error on a velocity-dependent force: 1.7e-3 at alpha = 0.3, 1.5e-2 at 1).
TEST(StressPoint, TheCheckerboardOfAnInfinitePlateStaysBoundedOverALongRun) {
  const double duration = 400.0 * 1e-3 / c_L;
  const double drift = 0.1 * duration;  // A t [computed]
  const PeriodicMode collocated = periodic_checkerboard_mode("standard", duration, 0.0);
  const PeriodicMode staggered = periodic_checkerboard_mode("stress-point", duration, 0.0);
  EXPECT_NEAR(collocated.end.velocity, 0.1, 1e-3);
  EXPECT_NEAR(collocated.end.displacement, drift, 1e-3 * drift);
  EXPECT_LT(staggered.max_displacement, 0.02 * drift);
  EXPECT_LT(staggered.momentum, 1e-12);
  EXPECT_LT(std::abs(staggered.energy_change), 3e-3);
  const PeriodicMode damped = periodic_checkerboard_mode(
      "stress-point", duration, FormulationSettings{}.stress_point_hourglass_viscosity);
  EXPECT_LT(damped.end.energy, 1e-6 * collocated.end.energy);
  EXPECT_LT(damped.max_displacement, 0.01 * drift);
  EXPECT_LT(damped.momentum, 1e-12);
  EXPECT_LT(std::abs(damped.energy_change), 1e-3);
}

// The comparison plot of samples/stress-point/README.md: writes the three runs' mode kinetic
// energy against time to zero-energy-mode.csv in the working directory, which
// samples/stress-point/plot_zero_energy_mode.py draws.
TEST(StressPoint, DISABLED_PeriodicCheckerboardMeasurement) {
  const double duration = 400.0 * 1e-3 / c_L;
  const struct {
    const char* formulation;
    double hourglass;
  } runs[] = {{"standard", 0.0},
              {"stress-point", 0.0},
              {"stress-point", FormulationSettings{}.stress_point_hourglass_viscosity}};
  std::FILE* csv = std::fopen("zero-energy-mode.csv", "w");
  ASSERT_NE(csv, nullptr);
  std::fprintf(csv, "formulation,hourglass_viscosity,time_c_L_over_dx,mode_kinetic_energy_ratio\n");
  for (const auto& run : runs) {
    const PeriodicMode mode =
        periodic_checkerboard_mode(run.formulation, duration, run.hourglass, 400);
    for (const auto& [t, ratio] : mode.history)
      std::fprintf(csv, "%s,%g,%.4f,%.6e\n", run.formulation, run.hourglass, t, ratio);
  }
  std::fclose(csv);
}

// The 2D plate of the issue (100 x 100 cells, 40 dx / c_L, bulk viscosity): the checkerboard
// keeps its velocity in collocated SPH and drifts at A t. It does with one stress particle at each
// cell centre too: by symmetry the checkerboard gives L = 0 at every cell centre, the hourglass
// mode of one-point quadrature in finite elements. With stress particles at the cells' 2 x 2
// Gauss points (stagger_box(..., 2), what the case file uses in 2D and 3D) no velocity pattern
// symmetric about the centre escapes: the mode oscillates and its displacement stays bounded
// (measured 8.9 % of the collocated drift at the end, mode velocity -0.059 m/s against 0.1). Its
// energy is not yet below 1 % of the collocated one at this duration (measured 35 %: the bulk
// viscosity damps the 2D mode slowly; the 1D test above meets 1 %).
// These runs are without the zero-energy-mode viscosity; the next test has it.
TEST(StressPoint, GaussPointStressParticlesResistTheCheckerboardOfA2DPlate) {
  const double duration = 40.0 * 1e-3 / c_L;
  const double drift = 0.1 * duration;  // A t [computed]
  const Mode collocated = checkerboard_mode("standard", duration, 1, 0.0);
  const Mode centred = checkerboard_mode("stress-point", duration, 1, 0.0);
  const Mode gauss = checkerboard_mode("stress-point", duration, 2, 0.0);
  EXPECT_GT(std::abs(collocated.displacement), 0.9 * drift);
  EXPECT_GT(std::abs(centred.displacement), 0.9 * drift) << "one-point quadrature's hourglass";
  EXPECT_LT(std::abs(gauss.displacement), 0.15 * std::abs(collocated.displacement));
  EXPECT_LT(std::abs(gauss.velocity), 0.1);
}

// The acceptance on the same plate: stress-point as a case file sets it up (Gauss-point
// stress particles, the default zero-energy-mode viscosity 0.1, bulk viscosity) takes the
// checkerboard's energy below 1 % of the collocated mode's by 40 dx / c_L. Measured: 5.9e-6 J/m
// against 1.005e-2 J/m (0.06 %), mode velocity -0.0024 m/s against 0.1000; displacement 4.3e-9 m
// against the collocated drift of 6.9e-7 m. (With one stress particle at each cell centre the
// viscosity takes it too, to 2.1e-5 J/m: it sees the misfit that one-point quadrature cannot.)
TEST(StressPoint, TheDefaultStressPointTakesTheCheckerboardsEnergyBelowOnePercent) {
  const double duration = 40.0 * 1e-3 / c_L;
  const Mode collocated = checkerboard_mode("standard", duration, 1, 0.0);
  const Mode staggered = checkerboard_mode("stress-point", duration, 2,
                                           FormulationSettings{}.stress_point_hourglass_viscosity);
  EXPECT_LT(staggered.energy, 0.01 * collocated.energy);
  EXPECT_LT(std::abs(staggered.displacement), 0.02 * std::abs(collocated.displacement));
}

// A bar clamped at x = 0 (its end velocity particle held at v = 0) and free at x = L, started in
// the velocity shape of its first mode v = V0 sin(pi x / (2 L)), or free at both ends, started in
// v = V0 cos(pi x / L): the free end's velocity follows V0 cos(2 pi f1 t) with f1 = c_L / (4 L),
// or c_L / (2 L) free-free [computed]. Returns the measured f over f1.
double bar_frequency(int cells, bool clamped) {
  constexpr double length = 0.1, V0 = 0.1;
  Model<1> model = bar("stress-point", length, cells, [&](double x) {
    return clamped ? V0 * std::sin(std::numbers::pi * x / (2.0 * length))
                   : V0 * std::cos(std::numbers::pi * x / length);
  });
  PrescribedVelocity<1> clamp;
  clamp.name = "clamp";
  model.boundaries.prescribed.push_back(clamp);
  auto& p = model.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (clamped && p.stress_point[i] == 0 && p.x[i][0] == 0.0) p.constraint[i] = 1;
  const double f1 = c_L / ((clamped ? 4.0 : 2.0) * length);
  model.end_time = 2.6 / f1;
  Simulation<1> simulation(std::move(model));
  const double e0 = simulation.diagnostics().total_energy();
  const double period = tip_velocity_period(simulation);
  const double energy_change = (simulation.diagnostics().total_energy() - e0) / e0;
  std::printf("%s bar, %d cells: f = %.2f Hz, f1 = %.2f Hz, error %.2f %%, energy change %.1e\n",
              clamped ? "clamped-free" : "free-free", cells, 1.0 / period, f1,
              100.0 * (1.0 / (period * f1) - 1.0), energy_change);
  EXPECT_LT(std::abs(energy_change), 1e-3);
  return 1.0 / (period * f1);
}

// The essential boundary condition of the issue: within 2 % at 40 cells, and converging (measured
// -3.12, -1.59, -0.75, -0.37 % at 20, 40, 80, 160 cells).
TEST(StressPoint, AClampedFreeBarVibratesAtItsFirstFrequency) {
  const double coarse = bar_frequency(20, true), ci = bar_frequency(40, true),
               fine = bar_frequency(80, true);
  EXPECT_NEAR(ci, 1.0, 0.02);
  EXPECT_LT(std::abs(ci - 1.0), std::abs(coarse - 1.0));
  EXPECT_LT(std::abs(fine - 1.0), std::abs(ci - 1.0));
}

// Free at both ends the first mode converges at second order (measured -0.47, -0.15, -0.02 % at
// 20, 40, 80 cells): the clamp's first-order error above is that of the support beside it.
TEST(StressPoint, AFreeFreeBarVibratesAtItsFirstFrequency) {
  EXPECT_NEAR(bar_frequency(20, false), 1.0, 0.01);
  EXPECT_NEAR(bar_frequency(40, false), 1.0, 0.003);
}

// The sample samples/stress-point/clamped-bar.toml (40 cells, released at 1 m/s, the clamp a
// `fixed` boundary of the case file): the bar's momentum, M V at the release, is a triangle wave
// of period 4 L / c_L, through zero at L / c_L, 3 L / c_L, ... (the free end's velocity is the
// square wave, ringing at its jumps); acceptance 2 %. Its stress particles are never held.
TEST(StressPoint, TheClampedBarSampleRingsAtItsPeriod) {
  const Model<1> model =
      build_model<1>(read_case_file(testing::sample_path("stress-point/clamped-bar.toml")));
  std::size_t held = 0, stress = 0;
  for (std::size_t i = 0; i < model.particles.size(); ++i) {
    held += model.particles.constraint[i] != 0 ? 1 : 0;
    stress += model.particles.stress_point[i] != 0 ? 1 : 0;
    if (model.particles.constraint[i] != 0) {
      EXPECT_EQ(model.particles.stress_point[i], 0);
    }
  }
  EXPECT_EQ(held, 1u);
  EXPECT_EQ(stress, 40u);
  EXPECT_EQ(model.particles.size(), 81u);
  Simulation<1> simulation(model);
  testing::ZeroCrossings momentum_zeros;
  momentum_zeros.add(simulation.time(), simulation.diagnostics().momentum[0]);
  while (!simulation.finished()) {
    simulation.step();
    momentum_zeros.add(simulation.time(), simulation.diagnostics().momentum[0]);
  }
  const std::vector<double>& crossings = momentum_zeros.times();
  ASSERT_EQ(crossings.size(), 4u);
  const double period = momentum_zeros.period();
  const double expected = 4.0 * 0.1 / c_L;
  std::printf(
      "clamped-bar sample: period %.3f us, 4 L / c_L = %.3f us, error %.2f %%; first "
      "zero of the momentum at %.3f us (L / c_L = %.3f us)\n",
      period * 1e6, expected * 1e6, 100.0 * (period / expected - 1.0), crossings.front() * 1e6,
      0.25 * expected * 1e6);
  EXPECT_NEAR(period / expected, 1.0, 0.02);
  EXPECT_NEAR(crossings.front() / (0.25 * expected), 1.0, 0.02);
}

}  // namespace
}  // namespace shard
