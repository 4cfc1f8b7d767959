// E2 (docs/validation.md): an elastic bar onto a rigid wall, run from the sample's own case files
// (samples/bar-on-wall: spacing 0.5 mm, and 1 mm for the sample test) through the case reader and
// builder. Plane strain (2D): the wall is a rigid triangulated surface, which in 2D is a polyline,
// and a 1D bar could only meet a plane; 2D also gives the bar free sides, so the wave it carries is
// the bar wave rather than the uniaxial-strain one.
//
// A bar of length L and width W, elastic (linear EOS with bulk modulus K, shear modulus G,
// density rho), strikes the rigid frictionless wall end-on at V. For wavelengths long against W a
// thin plate in plane strain (eps_zz = 0) under the axial stress sigma alone (sigma_yy = 0 across
// it) carries the bar wave at
//   c = sqrt(E' / rho),   E' = E / (1 - nu^2) = 4 G (K + G / 3) / (K + 4 G / 3)
//   (E = 9 K G / (3 K + G), nu = (3 K - 2 G) / (2 (3 K + G)); plane strain turns the plane-stress
//   relations' E, nu into E / (1 - nu^2), nu / (1 - nu): Timoshenko & Goodier, Theory of
//   Elasticity, 3rd ed., 1970, chapter 2, "Plane strain"), and the elementary (one-dimensional)
// solution of the impact (Graff, Wave Motion in Elastic Solids, 1975, chapter 2: longitudinal
// waves in thin rods, the elementary theory; Johnson, Impact Strength of Materials, 1972,
// chapter 1) is: a
// compression wave of stress rho c V runs to the free end and back, so the bar presses on the wall
// with the force F = rho c V W (per unit thickness) for the contact time 2 L / c, and leaves it
// at rest in its own frame, at V. With the sample's numbers: c = 5341.8 m/s, 2 L / c = 37.44 us,
// F = 4.193 MN/m [computed here from the case's material].
//
// Case E2 of docs/validation.md accepts the contact time within 5 % of 2 L / c and the rebound
// velocity within 5 % of V, minus the energy the artificial viscosity takes, which is reported.
// Measured here (cubic spline, h = 1.3 dx, standard SPH, Monaghan alpha = 0.2, beta = 0.5): see the
// printed lines and samples/bar-on-wall/README.md.
//
// The energy budget: the initial kinetic energy KE0 = 1/2 M V^2 ends as the kinetic energy of the
// centre of mass, the vibration of the bar about it (kinetic and elastic: the stored energy of the
// linear EOS, e_vol = K (ln(rho / rho0) / rho0 + 1 / rho - 1 / rho0) = integral of p / rho^2
// drho, and of the deviator, S : S / (4 G rho) with the out-of-plane S_zz = -(S_xx + S_yy)), heat
// (the internal energy beyond the stored elastic energy: what the artificial viscosity took, the
// only dissipation of an elastic material), and what the wall's kinematic constraint took (it
// stops the particles that reach it inelastically: the rest, KE0 less everything the particles
// still hold).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "shard/case/case_reader.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/sample_path.hpp"
#include "support/validation_record.hpp"

namespace shard {
namespace {

/// The elementary solution from the case's material, bar and impact velocity.
struct Expected {
  double c = 0.0;             ///< m/s, plane-strain bar speed
  double contact_time = 0.0;  ///< s, 2 L / c
  double force = 0.0;         ///< N/m, rho c V W
  double V = 0.0;             ///< m/s, impact speed
  double K = 0.0, G = 0.0, rho0 = 0.0;
};

struct Impact {
  double spacing = 0.0;  ///< m
  std::size_t particles = 0;
  long steps = 0;
  double contact_time = 0.0;     ///< s, while the wall force is not zero
  double mean_force = 0.0;       ///< N/m, over the middle 80 % of the contact
  double rebound = 0.0;          ///< m/s, centre-of-mass velocity at the end
  double rebound_earlier = 0.0;  ///< m/s, the same half way from separation to the end
  double free_time = 0.0;        ///< s, from separation to the end
  // Fractions of the initial kinetic energy at the end.
  double centre_of_mass = 0.0, vibration_kinetic = 0.0, stored = 0.0, heat = 0.0, wall = 0.0;
};

Expected expected_for(const CaseSpec& spec) {
  const MaterialPreset& m = spec.materials.at(0).model;
  const BodySpec& bar = spec.bodies.at(0);
  Expected x;
  x.K = m.eos.value("bulk_modulus");
  x.G = m.strength.value("shear_modulus");
  x.rho0 = m.density;
  x.V = -bar.velocity[1];
  const double L = bar.shape.max[1] - bar.shape.min[1], W = bar.shape.max[0] - bar.shape.min[0];
  const double E_plane_strain = 4.0 * x.G * (x.K + x.G / 3.0) / (x.K + 4.0 * x.G / 3.0);
  x.c = std::sqrt(E_plane_strain / x.rho0);
  x.contact_time = 2.0 * L / x.c;
  x.force = x.rho0 * x.c * x.V * W;
  return x;
}

Impact strike(const CaseSpec& spec, const Expected& expected) {
  Simulation<2> simulation(build_model<2>(spec));
  const bool plane = simulation.model().boundaries.surfaces.empty();
  EXPECT_EQ(
      simulation.model().boundaries.surfaces.size() + simulation.model().boundaries.planes.size(),
      1u)
      << "one wall, a rigid surface (or a plane)";
  Impact impact;
  impact.spacing = spec.bodies.at(0).spacing;
  const auto& p = simulation.particles();
  // Stress-point: the velocity particles carry the mass and momentum, the stress particles the
  // internal energy and stress (the velocity particles' e and S stay zero).
  const auto carries_momentum = [&](std::size_t i) { return p.stress_point[i] == 0; };
  double mass = 0.0, KE0 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!carries_momentum(i)) continue;
    mass += p.m[i];
    KE0 += 0.5 * p.m[i] * p.v[i].squaredNorm();
  }
  const auto centre_of_mass_velocity = [&]() -> Vec<2> {
    Vec<2> momentum = Vec<2>::Zero();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (carries_momentum(i)) momentum += p.m[i] * p.v[i];
    return momentum / mass;
  };

  std::vector<std::pair<double, double>> force;  // (t at the end of the step, F_y)
  double first = -1.0, last = -1.0;
  bool sampled_earlier = false;
  while (!simulation.finished()) {
    simulation.step();
    const double F = (plane ? simulation.plane_forces() : simulation.surface_forces())[0][1];
    force.emplace_back(simulation.time(), F);
    if (F != 0.0) {
      if (first < 0.0) first = simulation.time() - simulation.last_vote().dt;
      last = simulation.time();
    }
    // Half way from the expected separation to the end: the velocity must not change after.
    if (!sampled_earlier &&
        simulation.time() > 0.5 * (expected.contact_time * 1.1 + spec.run.end_time)) {
      impact.rebound_earlier = centre_of_mass_velocity()[1];
      sampled_earlier = true;
    }
  }
  impact.particles = p.size();
  impact.steps = simulation.step_index();
  impact.contact_time = last - first;
  impact.free_time = simulation.time() - last;
  double sum = 0.0;
  int count = 0;
  for (const auto& [t, F] : force) {
    if (t > first + 0.1 * impact.contact_time && t < last - 0.1 * impact.contact_time) {
      sum += F;
      ++count;
    }
  }
  impact.mean_force = sum / count;
  const Vec<2> v_cm = centre_of_mass_velocity();
  impact.rebound = v_cm[1];
  double KE = 0.0, internal = 0.0, stored = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (carries_momentum(i)) KE += 0.5 * p.m[i] * p.v[i].squaredNorm();
    internal += p.m[i] * p.e[i];
    const double rho = p.rho[i];
    const double e_vol = expected.K * (std::log(rho / expected.rho0) / expected.rho0 + 1.0 / rho -
                                       1.0 / expected.rho0);
    const double S_S = p.S[i].squaredNorm() + p.S[i].trace() * p.S[i].trace();
    stored += p.m[i] * (e_vol + S_S / (4.0 * expected.G * rho));
  }
  const double KE_cm = 0.5 * mass * v_cm.squaredNorm();
  impact.centre_of_mass = KE_cm / KE0;
  impact.vibration_kinetic = (KE - KE_cm) / KE0;
  impact.stored = stored / KE0;
  impact.heat = (internal - stored) / KE0;
  impact.wall = 1.0 - (KE + internal) / KE0;
  const double V_less_viscosity = expected.V * std::sqrt(1.0 - impact.heat);
  std::printf(
      "E2 %s, %s wall: spacing %.2g mm, %zu particles, %ld steps\n"
      "  contact time %.3f us, 2 L / c = %.3f us (%+.2f %%)\n"
      "  mean wall force %.4g N/m, rho c V W = %.4g (%+.2f %%)\n"
      "  rebound %.4f m/s, V = %.4g (%+.2f %%); V less the viscosity's energy, V sqrt(1 - "
      "heat) = %.4f (%+.2f %%)\n"
      "  energy, of KE0 = %.4g J/m: centre of mass %.4f, vibration %.4f kinetic + %.4f elastic, "
      "artificial viscosity (heat) %.4f, wall constraint %.4f\n",
      spec.output.name.c_str(),
      std::string(kBoundaryTypeNames.name(spec.boundaries.at(0).type)).c_str(),
      impact.spacing * 1e3, impact.particles, impact.steps, impact.contact_time * 1e6,
      expected.contact_time * 1e6, 100 * (impact.contact_time / expected.contact_time - 1),
      impact.mean_force, expected.force, 100 * (impact.mean_force / expected.force - 1),
      impact.rebound, expected.V, 100 * (impact.rebound / expected.V - 1), V_less_viscosity,
      100 * (impact.rebound / V_less_viscosity - 1), KE0, impact.centre_of_mass,
      impact.vibration_kinetic, impact.stored, impact.heat, impact.wall);
  // The same figures for scripts/validate (docs/validation.md, E2: 5 % each).
  const std::string formulation =
      std::string(kFormulationNames.name(spec.run.formulation)) + ", " + spec.output.name.c_str();
  const auto record = [&](const char* figure, double value, double reference, const char* unit) {
    testing::print_validation({"E2", figure, formulation, value, reference, 0.05,
                               testing::ValidationKind::relative, unit, impact.spacing,
                               static_cast<long>(impact.particles), impact.steps});
  };
  record("contact_time", impact.contact_time, expected.contact_time, "s");
  record("rebound_velocity", impact.rebound, expected.V, "m/s");
  return impact;
}

Impact strike(const std::string& case_file, const Expected& expected) {
  return strike(read_case_file(testing::sample_path("bar-on-wall/" + case_file)), expected);
}

/// What holds at any resolution: the bar has left the wall and flies free, the energies add up
/// and have their signs.
void expect_physical(const Impact& impact, const Expected& expected) {
  EXPECT_GT(impact.free_time, 0.1 * expected.contact_time) << "the bar has left the wall";
  EXPECT_NEAR(impact.rebound_earlier, impact.rebound, 1e-9 * expected.V)
      << "no force after separation: the centre of mass moves uniformly";
  EXPECT_GT(impact.heat, 0.0) << "artificial viscosity only dissipates";
  EXPECT_GT(impact.wall, 0.0) << "the kinematic constraint only dissipates";
  EXPECT_GT(impact.stored, 0.0);
}

TEST(BarOnWall, ContactTimeAndReboundOnARigidPolylineWall) {
  const CaseSpec spec = read_case_file(testing::sample_path("bar-on-wall/bar-on-wall.toml"));
  const Expected expected = expected_for(spec);
  const Impact fine = strike("bar-on-wall.toml", expected);
  expect_physical(fine, expected);
  // docs/validation.md, case E2: the contact time within 5 % of 2 L / c. Measured +3.1 % at 0.5 mm:
  // the release wave that ends the contact is spread by dispersion (the bar is W = L / 10 wide) and
  // by the resolution, and the contact lasts until the last of it has passed.
  EXPECT_NEAR(fine.contact_time / expected.contact_time, 1.0, 0.05);
  // docs/validation.md, case E2: the rebound within 5 % of V. Measured -3.9 %: the bar keeps part
  // of its energy as vibration (lateral inertia of a bar of finite width), the viscosity takes 2.7
  // % of KE0 and the wall 0.5 %. Without the viscosity's share the rebound is V sqrt(1 - heat),
  // within 5 % too.
  EXPECT_NEAR(fine.rebound / expected.V, 1.0, 0.05);
  EXPECT_NEAR(fine.rebound / (expected.V * std::sqrt(1.0 - fine.heat)), 1.0, 0.05);
  // The elementary solution's wall force rho c V W, as the mean over the middle of the contact
  // (the first layer's impact and the spread release at the end left out): measured -1.0 %.
  EXPECT_NEAR(fine.mean_force / expected.force, 1.0, 0.03);

  // The sample test's resolution, 1 mm: the contact time is 5.4 % long there; it converges.
  const Impact coarse = strike("bar-on-wall-ci.toml", expected);
  expect_physical(coarse, expected);
  EXPECT_LT(std::abs(fine.contact_time / expected.contact_time - 1.0),
            std::abs(coarse.contact_time / expected.contact_time - 1.0))
      << "the contact time converges";
  EXPECT_LT(fine.heat, coarse.heat) << "the viscosity takes less at the finer spacing";
  EXPECT_NEAR(coarse.rebound / expected.V, 1.0, 0.05);
}

// Stress-point SPH on the sample's rigid polyline wall (the sample's 1 mm cells,
// bar-on-wall-stress-point.toml): its velocity particles sit on the bar's faces, as the nodes of
// a finite element mesh, and the surface holds them 1e-3 dx off itself (boundary_builder.cpp), so
// the bar starts 1 um above it. A rigid plane 1 um above the polyline, which holds the nodes on
// itself (offset 0), must give the same run to round-off. Measured: see the printed lines.
TEST(BarOnWall, StressPointContactTimeAndReboundOnTheSameWall) {
  const CaseSpec spec =
      read_case_file(testing::sample_path("bar-on-wall/bar-on-wall-stress-point.toml"));
  const Expected expected = expected_for(spec);
  const Impact impact = strike(spec, expected);
  expect_physical(impact, expected);
  // Measured: contact time +1.6 %, rebound -4.2 % (-3.1 % less the viscosity's 2.4 % of KE0),
  // mean wall force +0.05 %, the wall 0.5 % of KE0. The stress particles take their velocity
  // from the nodes the wall holds (VelocityFollowers::follow_velocities); when they integrated the
  // nodes' accelerations instead, the lowest ones ran down onto the wall (+2.1 %, -4.2 %, -0.5 %,
  // held there by the wall).
  EXPECT_NEAR(impact.contact_time / expected.contact_time, 1.0, 0.05);
  EXPECT_NEAR(impact.rebound / expected.V, 1.0, 0.05);
  EXPECT_NEAR(impact.mean_force / expected.force, 1.0, 0.03);
  EXPECT_LT(impact.wall, 0.02);

  // The first 10 us (the wave's first trip up the bar), side by side.
  CaseSpec on_plane = spec;
  on_plane.run.end_time = 1e-5;
  BoundarySpec& wall = on_plane.boundaries.at(0);
  wall = BoundarySpec{};
  wall.type = BoundaryType::rigid_plane;
  wall.point = {0.0, 1e-6, 0.0};
  wall.normal = {0.0, 1.0, 0.0};
  CaseSpec on_surface = spec;
  on_surface.run.end_time = on_plane.run.end_time;
  Simulation<2> surface_run(build_model<2>(on_surface)), plane_run(build_model<2>(on_plane));
  double worst_x = 0.0, worst_v = 0.0, worst_force = 0.0;
  while (!surface_run.finished()) {
    surface_run.step();
    plane_run.step();
    ASSERT_NEAR(surface_run.time(), plane_run.time(), 1e-12 * plane_run.time());
    const auto &a = surface_run.particles(), &b = plane_run.particles();
    for (std::size_t i = 0; i < a.size(); ++i) {
      worst_x = std::max(worst_x, (a.x[i] - b.x[i]).norm() / 1e-3);
      worst_v = std::max(worst_v, (a.v[i] - b.v[i]).norm() / expected.V);
    }
    worst_force = std::max(
        worst_force, std::abs(surface_run.surface_forces()[0][1] - plane_run.plane_forces()[0][1]) /
                         expected.force);
  }
  std::printf("polyline against plane over %ld steps: x %.1e dx, v %.1e V, force %.1e rho c V W\n",
              surface_run.step_index(), worst_x, worst_v, worst_force);
  EXPECT_LT(worst_x, 1e-10);
  EXPECT_LT(worst_v, 1e-9);
  EXPECT_LT(worst_force, 1e-9);
}

}  // namespace
}  // namespace shard
