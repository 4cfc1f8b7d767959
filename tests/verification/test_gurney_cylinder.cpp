// F5 (docs/validation.md): an explosive-driven cylinder in plane strain. A 4340 steel tube (preset
// `4340-steel`: Johnson-Cook strength, Mie-Grueneisen EOS; inner radius R_i = 10 mm, wall R_i / 5)
// filled with Comp B (preset `comp-b`, JWL), detonated on its axis at t = 0 (in plane strain a
// point detonation at the centre is a line detonation along the axis), standard SPH, charge and
// wall one continuum so that they interact through the SPH sums. The case goes through the case
// reader and builder like a user's ([[detonations]], docs/case-file.md).
//
// Measured: the mass-averaged radial velocity of the wall, V(t) = sum m_i v_i . x_i / |x_i| /
// sum m_i, against the mass-averaged wall radius R(t), until R = 2.5 R_0 (R_0 the initial one);
// there is no failure model yet, so the wall does not fracture: it thins. Compared with the Gurney
// velocity of a long cylinder (Gurney 1943, BRL report 405; Kennedy, The Gurney model of explosive
// output for driving metal, SC-RR-70-790, 1970; Cooper, Explosives Engineering, Wiley-VCH 1996,
// the chapter on the Gurney equations), derived per unit length and so the one for plane strain,
//
//   V_G = sqrt(2E) / sqrt(M/C + 1/2),
//
// with M/C the metal to charge mass ratio per unit length (from the particles' masses, 2.01 here)
// and sqrt(2E) = 2.70 km/s the Gurney constant of Comp B at 1.72 g/cm^3 (Cooper 1996, table of
// Gurney velocities, the value the F5 brief gives; the book was not at hand to check the page):
// V_G = 1705 m/s. Case F5 of docs/validation.md accepts 5 %.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "shard/case/case_reader.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

constexpr double inner_radius = 0.010;               // m
constexpr double outer_radius = 1.2 * inner_radius;  // m, a wall of R_i / 5
constexpr double gurney_constant = 2700.0;           // m/s, sqrt(2E) of Comp B (Cooper 1996)

/// The case file, with R_I, R_O and DX replaced by the radii and the spacing.
constexpr std::string_view case_template = R"([run]
dimension = 2
end_time = 40e-6
formulation = "standard"

[[materials]]
name = "comp-b"
preset = "comp-b"

[[materials]]
name = "steel"
preset = "4340-steel"

[[bodies]]
name = "charge"
material = "comp-b"
continuum = "cylinder"
shape = { type = "disc", centre = [0, 0], radius = R_I, fill = "polar" }
spacing = DX

[[bodies]]
name = "wall"
material = "steel"
continuum = "cylinder"
shape = { type = "annulus", centre = [0, 0], inner_radius = R_I, outer_radius = R_O, fill = "polar" }
spacing = DX

[[detonations]]
point = [0, 0]
)";

std::string cylinder_case(double spacing) {
  std::string text(case_template);
  const auto set = [&](std::string_view name, double value) {
    char number[32];
    std::snprintf(number, sizeof number, "%.17g", value);
    for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name))
      text.replace(at, name.size(), number);
  };
  set("R_I", inner_radius);
  set("R_O", outer_radius);
  set("DX", spacing);
  return text;
}

struct WallState {
  double time;      ///< s
  double radius;    ///< m, mass-averaged
  double velocity;  ///< m/s, mass-averaged radial velocity
};

struct GurneyRun {
  std::size_t particles = 0;
  long steps = 0;
  double metal_to_charge = 0.0;  ///< M/C per unit length, from the particles' masses
  double energy_change = 0.0;    ///< (E_end - E_0) / E_0, E kinetic + internal + potential
  double unburnt = 0.0;          ///< the smallest burn fraction of the charge at the end
  double leaked = 0.0;  ///< the charge's mass fraction outside the wall's mean radius at the end
  std::vector<WallState> history;

  double initial_radius() const { return history.front().radius; }
  /// V when the wall's radius first reaches ratio R_0, interpolated between steps.
  double velocity_at(double ratio) const {
    const double R = ratio * initial_radius();
    for (std::size_t k = 1; k < history.size(); ++k) {
      if (history[k].radius < R) continue;
      const WallState& a = history[k - 1];
      const WallState& b = history[k];
      const double s = (R - a.radius) / (b.radius - a.radius);
      return a.velocity + s * (b.velocity - a.velocity);
    }
    return std::nan("");
  }
};

double gurney_velocity(double metal_to_charge) {
  return gurney_constant / std::sqrt(metal_to_charge + 0.5);
}

/// Runs the cylinder at this spacing until the wall's mean radius is final_ratio R_0.
GurneyRun run_cylinder(double spacing, double final_ratio) {
  Model<2> model = build_model<2>(read_case_string(cylinder_case(spacing), "gurney.toml"));
  const int wall = 1, charge = 0;
  EXPECT_EQ(model.body_names.at(wall), "wall");
  Simulation<2> simulation(std::move(model));
  GurneyRun run;
  const auto& p = simulation.particles();
  run.particles = p.size();
  double M = 0.0, C = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    (p.body[i] == wall ? M : C) += p.m[i];
  run.metal_to_charge = M / C;
  const auto measure = [&] {
    double radius = 0.0, velocity = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.body[i] != wall) continue;
      const double r = p.x[i].norm();
      radius += p.m[i] * r;
      velocity += p.m[i] * p.v[i].dot(p.x[i]) / r;
    }
    run.history.push_back({simulation.time(), radius / M, velocity / M});
  };
  const double E0 = simulation.diagnostics().total_energy();
  measure();
  while (!simulation.finished() && run.history.back().radius < final_ratio * run.initial_radius()) {
    simulation.step();
    measure();
  }
  run.steps = simulation.step_index();
  run.energy_change = simulation.diagnostics().total_energy() / E0 - 1.0;
  run.unburnt = 1.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] != charge) continue;
    run.unburnt = std::min(run.unburnt, p.burn_fraction[i]);
    if (p.x[i].norm() > run.history.back().radius) run.leaked += p.m[i] / C;
  }
  const double V_G = gurney_velocity(run.metal_to_charge);
  std::printf(
      "F5 spacing %.3f mm (%zu particles, %ld steps to %.2f us): M/C %.4f, Gurney %.1f m/s; wall "
      "velocity at R/R0 1.5: %.1f, 2: %.1f (%+.2f %%), 2.25: %.1f, 2.5: %.1f m/s (%+.2f %%); "
      "charge outside the wall %.2f %%, energy change %.1e\n",
      spacing * 1e3, run.particles, run.steps, simulation.time() * 1e6, run.metal_to_charge, V_G,
      run.velocity_at(1.5), run.velocity_at(2.0), 100.0 * (run.velocity_at(2.0) / V_G - 1.0),
      run.velocity_at(2.25), run.velocity_at(2.5), 100.0 * (run.velocity_at(2.5) / V_G - 1.0),
      100.0 * run.leaked, run.energy_change);
  return run;
}

// The wall is compared with V_G when its mean radius is 2.5 R_0 (the charge expanded to about 6
// times its volume, near the relative volume 7 of the cylinder tests that Gurney constants are
// taken from). It still accelerates slowly there (the JWL products keep some pressure), by 1.5 %
// from 2.25 R_0 on; at 2 R_0 it is 6 to 8 % short of V_G. Further out the SPH wall, 3 particles
// thick by then, lets the products through (0.9 % of the charge at 3 R_0 at this spacing), so
// 2.5 R_0 is about as far as the wall is a wall. A real 4340 steel wall would have broken before
// (no failure model exists yet). Measured, V at 2 R_0 / at 2.5 R_0 / charge outside the wall at
// 2.5 R_0:
//   R_i / 20 (1810 particles):  1573.9 m/s (-7.7 %) / 1632.3 m/s (-4.3 %) / 1.6 %
//   R_i / 40 (7238 particles):  1587.9 m/s (-6.9 %) / 1651.3 m/s (-3.2 %) / 0.2 %   (this test)
//   R_i / 80 (28953 particles): 1599.7 m/s (-6.2 %) / 1664.9 m/s (-2.4 %) / 0.1 %
TEST(GurneyCylinder, WallReachesTheGurneyVelocity) {
  const GurneyRun run = run_cylinder(inner_radius / 40, 2.5);
  // The polar fill's volumes add up to the annulus and the disc: M/C is the geometry's,
  // (1.2^2 - 1) 7830 / 1717 = 2.0065, and V_G = 2700 / sqrt(2.5065) = 1705.4 m/s.
  EXPECT_NEAR(run.metal_to_charge, 0.44 * 7830.0 / 1717.0, 1e-9);
  const double V_G = gurney_velocity(run.metal_to_charge);
  EXPECT_NEAR(V_G, 1705.4, 0.1);
  EXPECT_EQ(run.unburnt, 1.0) << "the front has crossed the whole charge";
  EXPECT_LT(std::abs(run.energy_change), 5e-3) << "the burn adds no energy";
  EXPECT_LT(run.leaked, 0.01) << "the wall still holds the products";
  const double plateau = run.velocity_at(2.5);
  ASSERT_TRUE(std::isfinite(plateau)) << "the wall did not reach 2.5 times its radius";
  EXPECT_NEAR(plateau / V_G, 1.0, 0.05);
  EXPECT_LT(plateau / run.velocity_at(2.25) - 1.0, 0.02) << "no plateau";
}

// The measurement at other spacings (default R_i / 80, or SHARD_GURNEY_SPACING in m) and further
// out (SHARD_GURNEY_RATIO, default 2.5), printing V against R / R_0; not run in CI: run with
// --gtest_also_run_disabled_tests.
TEST(GurneyCylinder, DISABLED_Measurement) {
  const char* spacing = std::getenv("SHARD_GURNEY_SPACING");
  const char* ratio = std::getenv("SHARD_GURNEY_RATIO");
  const double final_ratio = ratio ? std::atof(ratio) : 2.5;
  const GurneyRun run = run_cylinder(spacing ? std::atof(spacing) : inner_radius / 80, final_ratio);
  for (double r = 1.1; r <= final_ratio + 1e-9; r += 0.1)
    std::printf("R/R0 %.2f: V %.1f m/s\n", r, run.velocity_at(r));
  EXPECT_TRUE(std::isfinite(run.velocity_at(final_ratio)));
}

}  // namespace
}  // namespace shard
