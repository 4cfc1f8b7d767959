// D3 (docs/validation.md): symmetric plate impact in uniaxial strain. Two copper plates of the same
// material meet at the closing speed V (each moving at V/2 towards the other, so the interface is
// at rest); by symmetry the shocked material is at rest in between, i.e. at particle velocity
// u_p = V/2 relative to either plate, and the Mie-Grueneisen (Us-up) Hugoniot gives
//   Us = c0 + s u_p,   p = rho0 Us u_p     [computed]
// (shock speed relative to the unshocked plate). Acceptance: u_p, Us and p within 3 %.
// Hydrodynamic copper (OFHC copper's Mie-Grueneisen parameters, docs/validation.md, case D2, no
// strength) so that the Hugoniot is the EOS's; continuity density, Monaghan viscosity.

#include <gtest/gtest.h>

#include <cstdio>

#include "shard/materials/material_library.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/shock_tube_analysis.hpp"
#include "support/validation_record.hpp"

namespace shard {
namespace {

constexpr double V = 500.0;      // m/s, closing speed
constexpr double length = 0.02;  // m, the two plates together
constexpr double dx = 2.0e-5;    // m

void check_plate_impact(const std::string& formulation) {
  MaterialPreset copper = find_material_preset("ofhc-copper");
  copper.strength = StrengthChoice(hydrodynamic_strength_model());
  const double rho0 = copper.density, c0 = copper.eos.value("c0"), s = copper.eos.value("s");

  Model<1> model;
  const auto fill = fill_box<1>(Vec<1>(0.0), Vec<1>(length), dx);
  auto& p = model.particles;
  p.resize(fill.x.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = fill.x[i];
    p.v[i][0] = fill.x[i][0] < 0.5 * length ? 0.5 * V : -0.5 * V;
    p.m[i] = rho0 * fill.particle_volume;
    p.rho[i] = rho0;
    p.T[i] = copper.initial_temperature;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  model.materials = {make_material(copper, "copper")};
  model.formulation = kFormulationNames.parse(formulation, "formulation");
  // Uncorrected gradients at h = 2 dx, corrected ones at 1.3 dx: see test_elastic_bar.
  const bool uncorrected = formulation == "standard" || formulation == "moving-referential";
  model.smoothing_length.factor = uncorrected ? 2.0 : 1.3;
  const double u_p = 0.5 * V, Us = c0 + s * u_p, pressure = rho0 * Us * u_p;
  model.end_time = 0.35 * length / (Us - u_p);  // the shocks travel 0.35 of a plate's length

  Simulation<1> simulation(std::move(model));
  while (!simulation.finished())
    simulation.step();
  const auto& q = simulation.particles();
  const double t = simulation.time();
  std::vector<double> x, pr, v;
  for (std::size_t i = 0; i < q.size(); ++i) {
    x.push_back(q.x[i][0]);
    pr.push_back(q.p[i]);
    v.push_back(q.v[i][0]);
  }
  // The shocked region, at rest, around the interface; each shock runs at Us - u_p in the lab.
  const double middle = 0.5 * length, reach = (Us - u_p) * t;
  const auto plateau = testing::plateau_value(x, pr, middle - 0.6 * reach, middle + 0.6 * reach);
  const auto velocity = testing::plateau_value(x, v, middle - 0.6 * reach, middle + 0.6 * reach);
  const double left =
      testing::level_crossing(x, pr, 0.5 * plateau.median, testing::SearchFrom::left, 0.0, middle);
  const double right = testing::level_crossing(x, pr, 0.5 * plateau.median,
                                               testing::SearchFrom::right, middle, length);
  // Shock speeds relative to the unshocked plates (which move at +-u_p).
  const double Us_left = (middle - left) / t + u_p;
  const double Us_right = (right - middle) / t + u_p;
  // The particle velocity jump: the plates' u_p minus the (zero) velocity of the shocked region.
  const double jump = u_p - std::abs(velocity.median);
  std::printf(
      "D3 %s, V = %.0f m/s, %ld steps: u_p %.2f m/s (exact %.2f), Us left %.1f right %.1f m/s "
      "(exact %.1f, %.2f %%), p %.4g Pa (exact %.4g, %.2f %%)\n",
      formulation.c_str(), V, simulation.step_index(), jump, u_p, Us_left, Us_right, Us,
      100 * (0.5 * (Us_left + Us_right) / Us - 1), plateau.median, pressure,
      100 * (plateau.median / pressure - 1));
  // The same figures for scripts/validate (docs/validation.md, D3: 3 %).
  const auto record = [&](const char* figure, double value, double reference, const char* unit) {
    testing::print_validation({"D3", figure, formulation, value, reference, 0.03,
                               testing::ValidationKind::relative, unit, dx,
                               static_cast<long>(q.size()), simulation.step_index()});
  };
  // The exact profile: the shocked region at rest under p between the shocks at
  // middle -+ (Us - u_p) t; the plates ahead of them at +-u_p, unloaded.
  std::vector<double> p_ref(x.size()), v_ref(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool shocked = std::abs(x[i] - middle) < reach;
    p_ref[i] = shocked ? pressure : 0.0;
    v_ref[i] = shocked ? 0.0 : (x[i] < middle ? u_p : -u_p);
  }
  testing::write_validation_profile("plate-impact-" + formulation, x,
                                    {{"p", pr, p_ref}, {"v_x", v, v_ref}});
  record("particle_velocity_jump", jump, u_p, "m/s");
  record("shock_speed_left", Us_left, Us, "m/s");
  record("shock_speed_right", Us_right, Us, "m/s");
  record("pressure", plateau.median, pressure, "Pa");
  EXPECT_NEAR(jump / u_p, 1.0, 0.03) << formulation;
  EXPECT_NEAR(Us_left / Us, 1.0, 0.03) << formulation;
  EXPECT_NEAR(Us_right / Us, 1.0, 0.03) << formulation;
  EXPECT_NEAR(plateau.median / pressure, 1.0, 0.03) << formulation;
}

TEST(PlateImpact, StandardSphFollowsTheHugoniot) {
  check_plate_impact("standard");
}
TEST(PlateImpact, CnsphFollowsTheHugoniot) {
  check_plate_impact("cnsph");
}
TEST(PlateImpact, TotalLagrangianFollowsTheHugoniot) {
  check_plate_impact("total-lagrangian");
}
TEST(PlateImpact, MovingReferentialFollowsTheHugoniot) {
  check_plate_impact("moving-referential");
}

}  // namespace
}  // namespace shard
