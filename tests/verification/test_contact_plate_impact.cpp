// docs/validation.md, case E1: the symmetric impact of two elastic-plastic steel blocks in 2D plane
// strain, 20 x 50 particles each, meeting at 2 x 200 m/s through the penalty-potential contact
// (samples/plate-impact-2d, run as it ships). Expected: total momentum zero to round-off; no
// interpenetration (the closest particles of the two blocks stay more than 0.5 spacing apart);
// the deformation mirror-symmetric about the contact plane x = 0 (relative error below 1e-8).
// Run with each formulation; the energy (kinetic + internal + contact) drift is reported.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <vector>

#include "shard/case/case_reader.hpp"
#include "shard/contact/body_contact.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/sample_path.hpp"

namespace shard {
namespace {

struct ImpactFigures {
  double largest_momentum = 0.0;       ///< max over steps of |P| / sum m|v|
  double closest = 1.0;                ///< m, closest inter-body particle distance over the run
  double mirror_error = 0.0;           ///< max over steps of the mirror mismatch / block thickness
  double energy_drift = 0.0;           ///< |E_end - E_0| / E_0
  double rebound = 0.0;                ///< m/s, the left block's mean x velocity at the end
  double peak_contact_pressure = 0.0;  ///< Pa
  long steps = 0;
};

ImpactFigures run_impact(const std::string& formulation) {
  CaseSpec spec = read_case_file(testing::sample_path("plate-impact-2d/plate-impact-2d.toml"));
  spec.run.formulation = kFormulationNames.parse(formulation, "formulation");
  Simulation<2> simulation(build_model<2>(spec));
  const double thickness = 0.02;  // m, of each block along x

  // Mirror partner of each left particle: the right one at (-x, y), found at t = 0 by id.
  const auto& p0 = simulation.particles();
  std::vector<std::int64_t> mirror_id(p0.size(), -1);
  for (std::size_t i = 0; i < p0.size(); ++i) {
    if (p0.body[i] != 0) continue;
    double best = std::numeric_limits<double>::max();
    for (std::size_t j = 0; j < p0.size(); ++j) {
      if (p0.body[j] != 1) continue;
      const double d = (Vec<2>(-p0.x[i][0], p0.x[i][1]) - p0.x[j]).norm();
      if (d < best) {
        best = d;
        mirror_id[static_cast<std::size_t>(p0.id[i])] = p0.id[j];
      }
    }
    EXPECT_LT(best, 1e-12) << "the sample's blocks are mirror images at t = 0";
  }

  ImpactFigures figures;
  const Diagnostics start = simulation.diagnostics();
  std::vector<std::size_t> index_of_id(p0.size());
  while (!simulation.finished()) {
    simulation.step();
    const auto& p = simulation.particles();
    const Diagnostics d = simulation.diagnostics();
    figures.largest_momentum =
        std::max({figures.largest_momentum, std::abs(d.momentum[0]) / d.momentum_scale,
                  std::abs(d.momentum[1]) / d.momentum_scale});
    for (std::size_t i = 0; i < p.size(); ++i)
      index_of_id[static_cast<std::size_t>(p.id[i])] = i;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.body[i] != 0) continue;
      const std::size_t j = index_of_id[static_cast<std::size_t>(mirror_id[p.id[i]])];
      const double mismatch = (Vec<2>(-p.x[i][0], p.x[i][1]) - p.x[j]).norm();
      figures.mirror_error = std::max(figures.mirror_error, mismatch / thickness);
    }
    // The closest pair across the interface is among the contact pairs.
    const PairList& contacts = simulation.contact_pairs();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (const std::uint32_t j : contacts.of(i))
        figures.closest = std::min(figures.closest, (p.x[i] - p.x[j]).norm());
    for (const double pressure : simulation.package<BodyContact<2>>().particle_pressures())
      figures.peak_contact_pressure = std::max(figures.peak_contact_pressure, pressure);
  }
  const Diagnostics end = simulation.diagnostics();
  figures.energy_drift = std::abs(end.total_energy() - start.total_energy()) / start.total_energy();
  const auto& p = simulation.particles();
  double momentum = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] != 0) continue;
    momentum += p.m[i] * p.v[i][0];
    mass += p.m[i];
  }
  figures.rebound = momentum / mass;
  figures.steps = simulation.step_index();
  return figures;
}

TEST(ContactPlateImpact, MomentumNoInterpenetrationAndMirrorSymmetry) {
  const double dp = 1e-3;
  for (const std::string formulation : {"standard", "cnsph", "total-lagrangian"}) {
    const ImpactFigures f = run_impact(formulation);
    std::printf(
        "%s: %ld steps, largest |P| / sum m|v| %.2e, closest approach %.3f dp, mirror error "
        "%.2e, energy drift %.2e, rebound %.1f m/s, peak contact pressure %.3g Pa\n",
        formulation.c_str(), f.steps, f.largest_momentum, f.closest / dp, f.mirror_error,
        f.energy_drift, f.rebound, f.peak_contact_pressure);
    EXPECT_LT(f.largest_momentum, 1e-13) << formulation;
    EXPECT_GT(f.closest, 0.5 * dp) << formulation;
    EXPECT_LT(f.mirror_error, 1e-8) << formulation;
    EXPECT_LT(f.rebound, 0.0) << formulation << ": the blocks separate";
    EXPECT_LT(f.energy_drift, 1e-2) << formulation;
  }
}

/// The E1 sample as it ships, or with `formulation` and, for stress-point, the von
/// Neumann-Richtmyer viscosity and blocks of 51 cells across (y in +-25.5 mm), so that the plane
/// y = 0 lies between two node layers and cuts the middle cells between their Gauss points.
CaseSpec plate_impact_spec(const std::string& formulation) {
  CaseSpec spec = read_case_file(testing::sample_path("plate-impact-2d/plate-impact-2d.toml"));
  spec.run.formulation = kFormulationNames.parse(formulation, "formulation");
  if (formulation == "stress-point") {
    spec.artificial_viscosity.type = ArtificialViscosityType::von_neumann_richtmyer;
    for (BodySpec& body : spec.bodies) {
      body.shape.min[1] = -0.0255;
      body.shape.max[1] = 0.0255;
    }
  }
  return spec;
}

// Symmetry planes with contact: the half y > 0 of the E1 impact (a symmetry plane at y = 0,
// which cuts both blocks; the mirrored particles of each block are contact partners of the other)
// must follow the whole impact, and its contact energy be half the whole's, to round-off. For
// stress-point the stress particles beside the plane interpolate the accelerations of mirrored
// velocity particles, which must include the contact's force on their sources.
void expect_half_follows_whole(const std::string& formulation) {
  const CaseSpec whole_spec = plate_impact_spec(formulation);
  CaseSpec half_spec = whole_spec;
  BoundarySpec plane;
  plane.type = BoundaryType::symmetry_plane;
  plane.normal = {0.0, 1.0, 0.0};
  half_spec.boundaries.push_back(plane);
  Simulation<2> whole(build_model<2>(whole_spec));
  Simulation<2> half(build_model<2>(half_spec));
  ASSERT_EQ(2 * half.particles().size(), whole.particles().size());
  // The whole block's particle at each half particle's initial position, by id.
  std::map<std::int64_t, std::int64_t> whole_id_of;
  for (std::size_t i = 0; i < half.particles().size(); ++i)
    for (std::size_t j = 0; j < whole.particles().size(); ++j)
      if ((half.particles().x[i] - whole.particles().x[j]).norm() < 1e-12)
        whole_id_of[half.particles().id[i]] = whole.particles().id[j];
  ASSERT_EQ(whole_id_of.size(), half.particles().size());
  double worst_x = 0.0, worst_v = 0.0, worst_energy = 0.0, peak_contact_energy = 0.0;
  while (!whole.finished()) {
    whole.step();
    half.step();
    ASSERT_NEAR(half.time(), whole.time(), 1e-12 * whole.time());  // dt from round-off a
    const auto& w = whole.particles();
    const auto& p = half.particles();
    std::map<std::int64_t, std::size_t> index_of;
    for (std::size_t j = 0; j < w.size(); ++j)
      index_of[w.id[j]] = j;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::size_t j = index_of.at(whole_id_of.at(p.id[i]));
      worst_x = std::max(worst_x, (p.x[i] - w.x[j]).norm() / 1e-3);
      worst_v = std::max(worst_v, (p.v[i] - w.v[j]).norm() / 200.0);
    }
    const double e_whole = whole.package<BodyContact<2>>().energy();
    peak_contact_energy = std::max(peak_contact_energy, e_whole);
    worst_energy =
        std::max(worst_energy, std::abs(2.0 * half.package<BodyContact<2>>().energy() - e_whole));
  }
  worst_energy /= peak_contact_energy;
  std::printf(
      "%s, half impact against the whole: %ld steps, x %.2e dp, v %.2e V, contact energy %.2e "
      "of its peak (%.3g J/m)\n",
      formulation.c_str(), whole.step_index(), worst_x, worst_v, worst_energy, peak_contact_energy);
  EXPECT_GT(peak_contact_energy, 0.0);
  EXPECT_LT(worst_x, 1e-9);
  EXPECT_LT(worst_v, 1e-8);
  EXPECT_LT(worst_energy, 1e-9);
  EXPECT_NEAR(2.0 * half.diagnostics().total_energy(), whole.diagnostics().total_energy(),
              1e-9 * whole.diagnostics().total_energy());
}

TEST(ContactPlateImpact, AHalfModelWithASymmetryPlaneFollowsTheWholeImpact) {
  expect_half_follows_whole("standard");
}

TEST(ContactPlateImpact, AHalfStressPointModelWithASymmetryPlaneFollowsTheWholeImpact) {
  expect_half_follows_whole("stress-point");
}

}  // namespace
}  // namespace shard
