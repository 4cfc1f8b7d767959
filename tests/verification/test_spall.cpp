// F1 (docs/validation.md): 1D spall. A copper flyer of thickness d at V strikes a copper target of
// thickness 2d at rest. The release waves from the flyer's and the target's free surfaces meet at
// the target's mid-plane, x = 2d from the flyer's back, at t = 3d / c after impact, where the
// tension reaches about the impact stress sigma = rho0 Us u_p (u_p = V / 2, Us = c0 + s u_p: the
// symmetric impact of test_plate_impact). With the pair-damage stress criterion at copper's spall
// strength 1.35 GPa (docs/validation.md, case F1) the target spalls at its mid-plane when sigma
// exceeds the strength, and not below. Acceptance: the spall plane (the mean initial position of
// the first bonds to break) within 2 particle spacings of the mid-plane, at 3 d / c0 after impact
// within 10 %; the scab (the fragment of the target's back face) starts within a kernel support of
// the mid-plane and flies off; at the low speed no bond breaks. Hydrodynamic copper (OFHC copper's
// Mie-Grueneisen EOS; in 1D there is no deviatoric stress), standard SPH, Monaghan viscosity.

#include <gtest/gtest.h>

#include <cstdio>

#include "shard/damage/fragments.hpp"
#include "shard/damage/pair_damage.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

constexpr double d = 2e-3;                 // m, flyer thickness; the target is 2d
constexpr double dx = d / 100;             // m
constexpr double spall_strength = 1.35e9;  // Pa, docs/validation.md, case F1

struct SpallResult {
  double impact_stress;     // Pa, rho0 Us u_p
  std::size_t broken;       // bonds
  double first_break;       // m, mean initial position of the bonds broken first
  double first_break_time;  // s after impact
  std::size_t fragments;
  double scab_front;  // m: the lowest initial position of the fragment with the target's back face
  double scab_velocity, rest_velocity;  // m/s
};

SpallResult run_spall(double V, const std::string& formulation) {
  MaterialPreset copper = find_material_preset("ofhc-copper");
  copper.strength = StrengthChoice(hydrodynamic_strength_model());
  const double rho0 = copper.density;
  Model<1> model;
  const auto fill = fill_box<1>(Vec<1>(0.0), Vec<1>(3 * d), dx);
  auto& p = model.particles;
  p.resize(fill.x.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = fill.x[i];
    p.v[i][0] = fill.x[i][0] < d ? V : 0.0;
    p.m[i] = rho0 * fill.particle_volume;
    p.rho[i] = rho0;
    p.T[i] = copper.initial_temperature;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  Material material = make_material(copper, "copper");
  PairDamageModel spall;
  spall.strength = spall_strength;
  material.pair_damage = spall;
  model.materials = {material};
  model.formulation = kFormulationNames.parse(formulation, "formulation");
  model.smoothing_length.factor = formulation == "standard" ? 2.0 : 1.3;  // see test_plate_impact
  const double u_p = 0.5 * V, Us = copper.eos.value("c0") + copper.eos.value("s") * u_p;
  model.end_time = 5.0 * d / copper.eos.value("c0");  // spall at ~3 d / c, then the scab flies

  SpallResult result{};
  result.impact_stress = rho0 * Us * u_p;
  Simulation<1> simulation(std::move(model));
  std::vector<double> X0(simulation.particles().size());
  for (std::size_t i = 0; i < X0.size(); ++i)
    X0[static_cast<std::size_t>(simulation.particles().id[i])] = simulation.particles().x[i][0];
  while (!simulation.finished()) {
    simulation.step();
    const auto& damage = simulation.package<PairDamage<1>>();
    if (result.broken == 0 && damage.broken_bond_count() > 0) {
      const auto& q = simulation.particles();
      const auto D = damage.bond_damage();
      double sum = 0.0;
      std::size_t count = 0;
      for (std::size_t i = 0; i < q.size(); ++i)
        for (std::size_t k = damage.bonds().offsets[i]; k < damage.bonds().offsets[i + 1]; ++k)
          if (D[k] >= 1.0) {
            sum += 0.5 * (X0[q.id[i]] + X0[q.id[damage.bonds().neighbours[k]]]);
            ++count;
          }
      result.first_break = sum / static_cast<double>(count);
      result.first_break_time = simulation.time();
    }
    result.broken = damage.broken_bond_count();
  }
  const auto& q = simulation.particles();
  const auto table =
      find_fragments(q, simulation.package<PairDamage<1>>().bonds(),
                     simulation.package<PairDamage<1>>().bond_damage(), Kernel<1>::support());
  result.fragments = table.fragments.size();
  // The scab: the fragment of the particle that started at the target's back face.
  std::size_t back = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (X0[q.id[i]] > X0[q.id[back]]) back = i;
  const std::int32_t scab = table.fragment_of[back];
  result.scab_front = 3 * d;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (table.fragment_of[i] == scab) result.scab_front = std::min(result.scab_front, X0[q.id[i]]);
  result.scab_velocity = table.fragments[static_cast<std::size_t>(scab)].velocity[0];
  result.rest_velocity = table.fragments.size() < 2
                             ? result.scab_velocity
                             : table.fragments[scab == 0 ? 1 : 0].velocity[0];
  std::printf(
      "F1 %s V = %.0f m/s: impact stress %.3g GPa (strength %.3g GPa), %zu bonds broken, first at "
      "x0 = %.4f mm (mid-plane %.4f mm, %.2f dx) at %.3g us, %zu fragments, scab from %.4f mm "
      "(%.2f dx from the mid-plane) at %.1f m/s, the rest at %.1f m/s\n",
      formulation.c_str(), V, result.impact_stress * 1e-9, spall_strength * 1e-9, result.broken,
      result.first_break * 1e3, 2 * d * 1e3, (result.first_break - 2 * d) / dx,
      result.first_break_time * 1e6, result.fragments, result.scab_front * 1e3,
      (result.scab_front - 2 * d) / dx, result.scab_velocity, result.rest_velocity);
  return result;
}

void check_spall(const std::string& formulation, double scab_tolerance) {
  // Above the strength: the impact stress at V = 100 m/s is 1.33 times it.
  const SpallResult high = run_spall(100.0, formulation);
  EXPECT_GT(high.impact_stress, spall_strength);
  EXPECT_GT(high.broken, 0u);
  EXPECT_NEAR(high.first_break, 2 * d, 2 * dx);
  // The first bonds break when the release waves meet, 3 d / c0 after impact (within 10 %).
  EXPECT_NEAR(high.first_break_time / (3 * d / find_material_preset("ofhc-copper").eos.value("c0")),
              1.0, 0.1);
  // The scab is the target's back beyond a damaged zone about a kernel support thick.
  EXPECT_NEAR(high.scab_front, 2 * d, scab_tolerance);
  EXPECT_GE(high.fragments, 2u);
  EXPECT_GT(high.scab_velocity, high.rest_velocity + 10.0);  // the spall plane opens
  // Below the strength: the impact stress at V = 60 m/s is 0.79 times it.
  const SpallResult low = run_spall(60.0, formulation);
  EXPECT_LT(low.impact_stress, spall_strength);
  EXPECT_EQ(low.broken, 0u);
  EXPECT_EQ(low.fragments, 1u);
}

// The scab tolerance is the kernel support, 2 h: standard SPH takes h = 2 dx here, total-lagrangian
// 1.3 dx.
TEST(Spall, StandardSpallsAtTheTargetMidPlaneAboveTheStrengthOnly) {
  check_spall("standard", 4 * dx);
}
TEST(Spall, TotalLagrangianSpallsAtTheTargetMidPlaneAboveTheStrengthOnly) {
  check_spall("total-lagrangian", 2.6 * dx);
}

}  // namespace
}  // namespace shard
