// An elastic sphere dropped on a rigid frictionless wall, against Hertz's theory of elastic
// impact, run from the sample's case (samples/hertz-sphere): a quarter of the sphere on symmetry
// planes through its centre, filled on concentric shells (fill = "polar").
//
// Hertz (Johnson, Contact Mechanics, 1985, section 11.4, eqs. 11.23-11.24): a sphere of mass m and
// radius R, with E* = E / (1 - nu^2) against a rigid flat, striking it at V, approaches it by at
// most
//   delta* = (15 m V^2 / (16 E* R^1/2))^(2/5),
// presses on it with the force F = 4/3 E* R^1/2 delta^3/2 (at most at delta*), with the contact
// radius a = sqrt(R delta), and stays in contact for
//   t_c = 2 (delta* / V) int_0^1 (1 - x^5/2)^(-1/2) dx = 2.9433 delta* / V
// (the integral is (2/5) B(2/5, 1/2) = 1.47164). The theory is quasi-static (V much below the wave
// speeds, t_c much longer than the sphere's wave transit time) and small-strain (a << R). The
// sample: V / c_p = 0.004, t_c = 12 R / c_p, a / R = 0.155.
//
// Accepted (issue 29): the contact time within 10 % and the peak force within 15 % when the
// contact spans at least three spacings (a >= 3 s; the sample has a = 3.1 s). Measured: see the
// printed lines and the comments below; half and a quarter of the shells, and a lattice, are run
// too, and the relaxed fill (fill = "relaxed").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shard/case/case_reader.hpp"
#include "shard/contact/body_contact.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/sample_path.hpp"

namespace shard {
namespace {

/// Hertz's figures for the case's sphere and material.
struct Hertz {
  double approach = 0.0;      ///< m, delta*
  double contact_time = 0.0;  ///< s
  double peak_force = 0.0;    ///< N, on the whole sphere
  double contact_radius = 0.0;
  double V = 0.0;  ///< m/s
};

Hertz hertz_for(const CaseSpec& spec) {
  const MaterialPreset& material = spec.materials.at(0).model;
  const BodySpec& sphere = spec.bodies.at(0);
  const double K = material.eos.value("bulk_modulus");
  const double G = material.strength.value("shear_modulus");
  const double E = 9.0 * K * G / (3.0 * K + G), nu = (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G));
  const double E_star = E / (1.0 - nu * nu);
  const double R = sphere.shape.radius;
  const double m = material.density * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  Hertz h;
  h.V = -sphere.velocity[2];
  h.approach = std::pow(15.0 * m * h.V * h.V / (16.0 * E_star * std::sqrt(R)), 0.4);
  h.contact_time = 2.9432751843 * h.approach / h.V;
  h.peak_force = 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(h.approach, 1.5);
  h.contact_radius = std::sqrt(R * h.approach);
  return h;
}

struct Impact {
  std::size_t particles = 0;
  long steps = 0;
  double contact_time = 0.0;  ///< s, while the wall force is not zero
  double peak_force = 0.0;    ///< N, on the whole sphere
  double rebound = 0.0;       ///< m/s, the centre of mass's velocity at the end, upwards
};

Impact drop(const CaseSpec& spec, const Hertz& hertz) {
  Simulation<3> simulation(build_model<3>(spec));
  // Each symmetry plane halves the model: the wall force on the whole sphere is 2^planes times it.
  const double whole =
      std::pow(2.0, static_cast<double>(simulation.model().symmetry_planes.size()));
  const auto& p = simulation.particles();
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    mass += p.m[i];
  double first = -1.0, last = -1.0;
  Impact impact;
  while (!simulation.finished()) {
    simulation.step();
    const double F = whole * simulation.plane_forces()[0][2];
    if (F != 0.0) {
      if (first < 0.0) first = simulation.time() - simulation.last_vote().dt;
      last = simulation.time();
    }
    impact.peak_force = std::max(impact.peak_force, F);
  }
  double momentum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    momentum += p.m[i] * p.v[i][2];
  impact.particles = p.size();
  impact.steps = simulation.step_index();
  impact.contact_time = last - first;
  impact.rebound = momentum / mass;
  const BodySpec& body = spec.bodies.at(0);
  std::printf(
      "Hertz impact, %s fill, spacing %.3g mm (contact radius %.2f spacings): %zu particles, %ld "
      "steps\n"
      "  contact time %.4f ms, Hertz %.4f ms (%+.1f %%)\n"
      "  peak force %.4f N, Hertz %.4f N (%+.1f %%)\n"
      "  rebound %.4f m/s of %.4g (%+.1f %%)\n",
      std::string(kFillMethodNames.name(body.shape.fill)).c_str(), body.spacing * 1e3,
      hertz.contact_radius / body.spacing, impact.particles, impact.steps,
      impact.contact_time * 1e3, hertz.contact_time * 1e3,
      100 * (impact.contact_time / hertz.contact_time - 1), impact.peak_force, hertz.peak_force,
      100 * (impact.peak_force / hertz.peak_force - 1), impact.rebound, hertz.V,
      100 * (impact.rebound / hertz.V - 1));
  return impact;
}

CaseSpec sample() {
  return read_case_file(testing::sample_path("hertz-sphere/hertz-sphere.toml"));
}

TEST(HertzImpact, ShellsMeetHertzWhereALatticeStrikesAsAFlatPunch) {
  const CaseSpec spec = sample();
  const Hertz hertz = hertz_for(spec);
  ASSERT_GE(hertz.contact_radius, 3.0 * spec.bodies.at(0).spacing) << "the accepted regime";
  // Measured: contact time -0.7 %, peak force +2.0 %, rebound -1.3 % (8350 particles, 1329 steps).
  const Impact shells = drop(spec, hertz);
  EXPECT_NEAR(shells.contact_time / hertz.contact_time, 1.0, 0.10);
  EXPECT_NEAR(shells.peak_force / hertz.peak_force, 1.0, 0.15);
  // An elastic sphere leaves the wall at nearly its speed: the weak viscosity and the wall's
  // inelastic stops of the particles that reach it take a little.
  EXPECT_GT(shells.rebound, 0.8 * hertz.V);
  EXPECT_LE(shells.rebound, 1.0 * hertz.V);

  // The same ball on the cubic lattice: its flat bottom layer strikes as a flat punch, a shorter
  // and harder contact. Measured: -32.9 % and +27.9 %.
  CaseSpec lattice = spec;
  lattice.bodies.at(0).shape.fill = FillMethod::lattice;
  const Impact punch = drop(lattice, hertz);
  EXPECT_LT(punch.contact_time, shells.contact_time);
  EXPECT_GT(punch.peak_force, shells.peak_force);
}

// Fewer shells: the contact spans 1.55 spacings at 1 mm (10 shells), 0.78 at 2 mm (5 shells).
TEST(HertzImpact, FewerShells) {
  const CaseSpec fine = sample();
  const Hertz hertz = hertz_for(fine);
  CaseSpec coarse = fine;
  coarse.bodies.at(0).spacing *= 2.0;
  // Measured: contact time -0.7 %, peak force +2.3 %: still within the acceptance.
  const Impact ten = drop(coarse, hertz);
  EXPECT_NEAR(ten.contact_time / hertz.contact_time, 1.0, 0.10);
  EXPECT_NEAR(ten.peak_force / hertz.peak_force, 1.0, 0.15);
  // Five shells, 126 particles in the quarter: measured -8.8 % and -9.3 %, the contact shorter and
  // softer, as the outer shell's rings are 2 mm apart.
  coarse.bodies.at(0).spacing *= 2.0;
  const Impact five = drop(coarse, hertz);
  EXPECT_NEAR(five.contact_time / hertz.contact_time, 1.0, 0.15);
  EXPECT_NEAR(five.peak_force / hertz.peak_force, 1.0, 0.15);
}

// The same quarter sphere on the relaxed fill (fill = "relaxed", preprocessor/relaxed_fill.hpp):
// the cubic lattice of one octant relaxed in the sphere's level set with the three coordinate
// planes as mirrors, mirrored into the ball, so that the quarter model's symmetry planes lie
// between particles as the polar fill's do. Issue 29's acceptance: contact time within 10 %, peak
// force within 15 %. Measured (Release, one thread): 8388 particles in the quarter, 1089 steps,
// contact time +4.4 %, peak force -7.1 %, rebound -1.8 % (the lattice: -32.9 % and +27.9 %,
// above); 43 s with the relaxation.
TEST(HertzImpact, RelaxedFillMeetsHertz) {
  CaseSpec spec = sample();
  const Hertz hertz = hertz_for(spec);
  spec.bodies.at(0).shape.fill = FillMethod::relaxed;
  const Impact relaxed = drop(spec, hertz);
  EXPECT_NEAR(relaxed.contact_time / hertz.contact_time, 1.0, 0.10);
  EXPECT_NEAR(relaxed.peak_force / hertz.peak_force, 1.0, 0.15);
  EXPECT_GT(relaxed.rebound, 0.8 * hertz.V);
  EXPECT_LE(relaxed.rebound, 1.0 * hertz.V);
}

// Two equal spheres meeting at +-V through the penalty contact (contact/body_contact.hpp): by
// symmetry each is pressed as on a rigid frictionless wall (for two equal spheres 1/R_eff = 2/R,
// m_eff = m/2, E*_pair = E*/2 at the approach speed 2V: the same t_c and F), so Hertz's figures
// are the wall's. The contact's potential acts at a distance (its kernel reaches 2 h_c), so the
// contact time is taken where the force is above 1 % of its peak.
struct SpherePair {
  double contact_time = 0.0;  ///< s, while the force is above 1 % of its peak
  double peak_force = 0.0;    ///< N, on the whole spheres
};

/// The sample's sphere and its mirror image below the plane z = 0, meeting at +-V through the
/// contact, at `spacing_factor` times the sample's spacing and (when given) the contact stiffness.
SpherePair meet(double spacing_factor, std::optional<double> stiffness) {
  CaseSpec spec = sample();
  const Hertz hertz = hertz_for(spec);
  spec.bodies.at(0).spacing *= spacing_factor;
  BodySpec lower = spec.bodies.at(0);
  lower.name = lower.continuum = "lower";  // a continuum of its own: it meets the other by contact
  lower.shape.centre[2] = -spec.bodies.at(0).shape.centre[2];
  lower.velocity[2] = -spec.bodies.at(0).velocity[2];
  spec.bodies.push_back(lower);
  std::erase_if(spec.boundaries,
                [](const BoundarySpec& b) { return b.type == BoundaryType::rigid_plane; });
  ContactSpec contact;
  contact.pairs = {{spec.bodies.at(0).name, lower.name}};
  contact.stiffness = stiffness;
  spec.contacts = {contact};

  Simulation<3> simulation(build_model<3>(spec));
  const double whole =
      std::pow(2.0, static_cast<double>(simulation.model().symmetry_planes.size()));
  std::vector<std::pair<double, double>> history;  // (t, |F| between the spheres)
  SpherePair pair;
  while (!simulation.finished()) {
    simulation.step();
    const double F = whole * simulation.package<BodyContact<3>>().interaction_forces()[0][2];
    history.emplace_back(simulation.time(), std::abs(F));
    pair.peak_force = std::max(pair.peak_force, std::abs(F));
  }
  double first = -1.0, last = -1.0;
  for (const auto& [t, F] : history)
    if (F > 0.01 * pair.peak_force) {
      if (first < 0.0) first = t;
      last = t;
    }
  pair.contact_time = last - first;
  std::printf(
      "Hertz impact, two equal spheres through the contact, spacing %.3g mm, stiffness %s: %zu "
      "particles, %ld steps\n"
      "  contact time (force above 1 %% of its peak) %.4f ms, Hertz %.4f ms (%+.1f %%)\n"
      "  peak force %.4f N, Hertz %.4f N (%+.1f %%)\n",
      spec.bodies.at(0).spacing * 1e3,
      stiffness ? (std::to_string(*stiffness) + " Pa").c_str() : "the rule's",
      simulation.particles().size(), simulation.step_index(), pair.contact_time * 1e3,
      hertz.contact_time * 1e3, 100 * (pair.contact_time / hertz.contact_time - 1), pair.peak_force,
      hertz.peak_force, 100 * (pair.peak_force / hertz.peak_force - 1));
  return pair;
}

// The penalty contact adds a compliance of its own: its potential acts over the kernel of h_c
// about each particle (contact/contact_potential.hpp), a layer about a spacing thick at the
// softer body's stiffness rho c^2, which lengthens the contact and lowers the peak force by a part
// that falls with the spacing. Measured: contact time +27.2 % and peak force -19.2 % at 10
// shells (1 mm), +17.7 % and -9.2 % at 20 shells (0.5 mm, 16 700 particles): converging, but at
// 20 shells the contact time is outside Hertz's 10 %. A contact ten times stiffer than the rule
// (1.35e8 Pa) at 1 mm struck with a force spike 29 times Hertz's (the penalty potential's
// steepness), so the rule's stiffness is kept.
TEST(HertzImpact, TwoEqualSpheresThroughTheContactConvergeToHertz) {
  const Hertz hertz = hertz_for(sample());
  const SpherePair ten = meet(2.0, std::nullopt);
  const SpherePair twenty = meet(1.0, std::nullopt);
  EXPECT_LT(std::abs(twenty.contact_time / hertz.contact_time - 1.0),
            std::abs(ten.contact_time / hertz.contact_time - 1.0));
  EXPECT_LT(std::abs(twenty.peak_force / hertz.peak_force - 1.0),
            std::abs(ten.peak_force / hertz.peak_force - 1.0));
  EXPECT_NEAR(twenty.contact_time / hertz.contact_time, 1.0, 0.25);
  EXPECT_NEAR(twenty.peak_force / hertz.peak_force, 1.0, 0.15);
}

}  // namespace
}  // namespace shard
