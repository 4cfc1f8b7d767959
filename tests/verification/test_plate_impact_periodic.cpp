// The sample samples/plate-impact-periodic: a copper flyer strikes a copper target at V = 200
// m/s in 3D, in a slab whose lateral faces are periodic (boundaries/periodic_boundary.hpp), so the
// plates are infinite and the strain uniaxial. Copper with bilinear plasticity and a linear EOS
// ("taylor-bar-copper"). The exact solution is a two-wave structure in each plate [computed]
// (tests/support/two_wave_solution.hpp): the elastic precursor to the Hugoniot elastic limit, then
// the plastic shock to the symmetric state u_2 = V / 2.
// Acceptance: the target's shocked plateau sigma_x and u within 1 % of sigma_2 and u_2; the
// plastic front (half height) within 3 spacings of its Lagrangian position 6 mm + U_L t; no
// lateral motion (|v_y|, |v_z| below 1e-9 V); momentum to round-off. Without the periodic faces
// the slab, 0.8 mm wide, releases laterally and the plateau is lost.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shard/case/case_reader.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/sample_path.hpp"
#include "support/two_wave_solution.hpp"
#include "support/validation_record.hpp"

namespace shard {
namespace {

using testing::exact_two_waves;
using testing::TwoWaves;

struct Plateau {
  double sigma = 0.0, u = 0.0;  ///< means over the target's particles with 7 mm < x0 < 10 mm
  double front = 0.0;           ///< m, where sigma_x falls through (sigma_1 + sigma_2) / 2
  double lateral_speed = 0.0;   ///< m/s, the largest |v_y|, |v_z|
  double momentum = 0.0;        ///< |P - P0| / sum m |v|
  std::size_t particles = 0;
};

Plateau run(Model<3> model, const TwoWaves& exact) {
  std::vector<double> x0(model.particles.size());
  for (std::size_t i = 0; i < model.particles.size(); ++i)
    x0[static_cast<std::size_t>(model.particles.id[i])] = model.particles.x[i][0];
  Simulation<3> simulation(std::move(model));
  const double P0 = simulation.diagnostics().momentum[0];
  while (!simulation.finished())
    simulation.step();
  const auto& p = simulation.particles();
  Plateau plateau;
  plateau.particles = p.size();
  // sigma_x (compression positive) along x, in bins of one spacing.
  constexpr double dx = 1e-4;
  std::vector<double> bin_sum(200, 0.0), bin_count(200, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double sigma_x = p.p[i] - p.S[i](0, 0);
    plateau.lateral_speed =
        std::max({plateau.lateral_speed, std::abs(p.v[i][1]), std::abs(p.v[i][2])});
    const double X = x0[static_cast<std::size_t>(p.id[i])];
    if (X > 0.007 && X < 0.010) {
      plateau.sigma += sigma_x;
      plateau.u += p.v[i][0];
      plateau.momentum += 1.0;
    }
    const auto bin = static_cast<std::size_t>(std::clamp(p.x[i][0] / dx, 0.0, 199.0));
    bin_sum[bin] += sigma_x;
    bin_count[bin] += 1.0;
  }
  plateau.sigma /= plateau.momentum;
  plateau.u /= plateau.momentum;
  const double half = 0.5 * (exact.sigma_1 + exact.sigma_2);
  for (std::size_t b = 70; b + 1 < bin_sum.size(); ++b) {
    if (bin_count[b] == 0.0 || bin_count[b + 1] == 0.0) continue;
    const double s0 = bin_sum[b] / bin_count[b], s1 = bin_sum[b + 1] / bin_count[b + 1];
    if (s0 >= half && s1 < half) {
      plateau.front = (b + 0.5 + (s0 - half) / (s0 - s1)) * dx;
      break;
    }
  }
  const Diagnostics d = simulation.diagnostics();
  plateau.momentum = std::abs(d.momentum[0] - P0) / d.momentum_scale;
  return plateau;
}

TEST(PlateImpactPeriodic, TheSampleFollowsTheTwoWaveSolutionOfUniaxialStrain) {
  const Model<3> model = build_model<3>(
      read_case_file(testing::sample_path("plate-impact-periodic/plate-impact-periodic.toml")));
  ASSERT_EQ(model.periodic_boundaries.size(), 2u);
  constexpr double V = 200.0, t = 1.5e-6;
  ASSERT_DOUBLE_EQ(model.end_time, t);
  const TwoWaves exact = exact_two_waves(find_material_preset("taylor-bar-copper"), V);
  const Plateau periodic = run(model, exact);
  // The plastic front at the Lagrangian position 6 mm + U_L t; the material ahead of it moved by
  // u_1 over the time since the precursor passed, which is below 0.1 spacing here.
  const double front = 0.006 + exact.plastic_speed * t;
  std::printf(
      "exact: HEL %.4f GPa at u_1 = %.2f m/s, plastic state %.4f GPa at u_2 = %.1f m/s, U_L = "
      "%.0f m/s; periodic slab (%zu particles): plateau %.4f GPa (%+.2f %%), u %.2f m/s (%+.2f "
      "%%), plastic front at %.3f mm (exact %.3f mm), lateral speed %.1e m/s, momentum %.1e\n",
      exact.sigma_1 * 1e-9, exact.u_1, exact.sigma_2 * 1e-9, exact.u_2, exact.plastic_speed,
      periodic.particles, periodic.sigma * 1e-9, 100.0 * (periodic.sigma / exact.sigma_2 - 1.0),
      periodic.u, 100.0 * (periodic.u / exact.u_2 - 1.0), periodic.front * 1e3, front * 1e3,
      periodic.lateral_speed, periodic.momentum);
  // The same figures for scripts/validate (docs/validation.md, H2): plateaux 1 %, the front
  // within 3 spacings (1e-4 m), no lateral motion (1e-9 V), momentum to round-off.
  const auto record = [&](const char* figure, double value, double reference, double tolerance,
                          testing::ValidationKind kind, const char* unit) {
    testing::print_validation({"H2", figure, "standard, periodic lateral faces", value, reference,
                               tolerance, kind, unit, 1e-4, static_cast<long>(periodic.particles),
                               0});
  };
  record("plateau_sigma_x", periodic.sigma, exact.sigma_2, 0.01, testing::ValidationKind::relative,
         "Pa");
  record("plateau_velocity", periodic.u, exact.u_2, 0.01, testing::ValidationKind::relative, "m/s");
  record("plastic_front_error", std::abs(periodic.front - front) / 1e-4, 3.0, 0.0,
         testing::ValidationKind::maximum, "spacings");
  record("lateral_speed_over_V", periodic.lateral_speed / V, 1e-9, 0.0,
         testing::ValidationKind::maximum, "1");
  record("momentum_change", periodic.momentum, 1e-12, 0.0, testing::ValidationKind::maximum, "1");
  EXPECT_NEAR(periodic.sigma / exact.sigma_2, 1.0, 0.01);
  EXPECT_NEAR(periodic.u / exact.u_2, 1.0, 0.01);
  EXPECT_NEAR(periodic.front, front, 3.0 * 1e-4);
  EXPECT_LT(periodic.lateral_speed, 1e-9 * V);
  EXPECT_LT(periodic.momentum, 1e-12);

  // The same slab with free lateral faces: released from the sides, it is no longer in uniaxial
  // strain and its plateau is lost.
  Model<3> free = model;
  free.periodic_boundaries.clear();
  const Plateau released = run(std::move(free), exact);
  std::printf(
      "free lateral faces: plateau %.4f GPa (%.0f %% of the exact), lateral speed %.1f m/s\n",
      released.sigma * 1e-9, 100.0 * released.sigma / exact.sigma_2, released.lateral_speed);
  EXPECT_LT(released.sigma, 0.5 * exact.sigma_2);
}

}  // namespace
}  // namespace shard
