// Spall of a brittle target with Grady-Kipp damage (damage/grady_kipp_model.hpp), the case of
// samples/brittle-spall: a basalt flyer of thickness d strikes a basalt target of thickness 2d in
// uniaxial strain (3D, rollers on y and z). The releases from both free surfaces meet at the
// target's mid-plane at 3 d / c_l after impact, c_l = sqrt((K + 4 G / 3) / rho0), where the
// tension reaches the impact stress rho0 c_l V / 2 (the symmetric elastic impact).
// Acceptance:
// - at the sample's speed (an impact stress above the strength of the target's weakest flaw), at
//   the sample's spacing and at half of it: the first flaws activate, and the first particles
//   fail, within 2 spacings of the mid-plane on average; the flyer's flaws activate only after
//   the target has failed; the scab behind the spall plane flies off faster than the rest; the
//   time of the first activation, extrapolated to zero spacing, is 3 d / c_l within 5 %;
// - at 4 m/s, an impact stress 27 % below the strength of the target's weakest flaw
//   (E (1 / (k V))^(1/m)), no flaw activates anywhere.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "shard/case/case_reader.hpp"
#include "shard/damage/fragments.hpp"
#include "shard/damage/grady_kipp_model.hpp"
#include "shard/damage/pair_damage.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/sample_path.hpp"

namespace shard {
namespace {

struct SpallRun {
  double d = 0.0;                               ///< m, flyer thickness
  double mid_plane = 0.0;                       ///< m, x of the target's mid-plane
  double spacing = 0.0;                         ///< m
  double wave_speed = 0.0;                      ///< c_l, m/s
  double impact_stress = 0.0;                   ///< rho0 c_l V / 2, Pa
  double weakest_flaw_stress = 0.0;             ///< E eps_1 of the target, Pa
  long activated = 0;                           ///< flaws active at the end, all particles
  long flyer_activated = 0;                     ///< of them in the flyer
  std::optional<double> first_activation_time;  ///< s after impact
  double first_activation_x = 0.0;              ///< m, mean initial x of the first activated
  std::optional<double> first_failure_x;        ///< m, mean initial x of the first failed
  std::optional<double> first_failure_time;     ///< s after impact
  std::optional<double> flyer_activation_time;  ///< s: the first flaw activated in the flyer
  double scab_velocity = 0.0;     ///< m/s, mean v_x of the target beyond the mid-plane + 2 spacings
  double front_velocity = 0.0;    ///< m/s, mean v_x of the target before the mid-plane - 2 spacings
  int target_pieces = 0;          ///< fragments of the target of 10 particles or more
  double scab_piece_front = 0.0;  ///< m: lowest initial x of the piece with the target's back face
  double fragment_mass_error = 0.0;  ///< |sum of the fragments' masses / total - 1|
};

SpallRun run_spall(std::optional<double> flyer_speed, std::optional<double> spacing = {}) {
  CaseSpec spec = read_case_file(testing::sample_path("brittle-spall/brittle-spall.toml"));
  ShapeSpec& flyer = spec.bodies.at(0).shape;
  const ShapeSpec& target = spec.bodies.at(1).shape;
  if (flyer_speed) spec.bodies[0].velocity[0] = *flyer_speed;
  if (spacing) spec.bodies[0].spacing = spec.bodies[1].spacing = *spacing;
  SpallRun run;
  run.d = flyer.max[0] - flyer.min[0];
  run.mid_plane = 0.5 * (target.min[0] + target.max[0]);
  run.spacing = spec.bodies[1].spacing;
  const double V = spec.bodies[0].velocity[0];

  Simulation<3> simulation(build_model<3>(spec));
  const Particles<3>& p = simulation.particles();
  const Material& basalt = simulation.model().materials.at(0);
  const double rho0 = basalt.reference_density;
  const double G = basalt.strength->shear_modulus(strength_state(basalt, p, 0));
  run.wave_speed = p.c[0];  // the longitudinal speed at rest
  run.impact_stress = rho0 * run.wave_speed * V / 2.0;
  const double K = rho0 * run.wave_speed * run.wave_speed - 4.0 * G / 3.0;
  const GradyKippParameters& flaws = *basalt.tensile_damage;
  double target_volume = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] == 1) target_volume += p.m[i] / p.rho[i];
  run.weakest_flaw_stress = youngs_modulus(K, G) * flaw_threshold(flaws, 1.0, target_volume);

  std::vector<double> x0(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    x0.at(static_cast<std::size_t>(p.id[i])) = p.x[i][0];
  while (!simulation.finished()) {
    simulation.step();
    double activated_x = 0.0, failed_x = 0.0;
    int activated = 0, failed = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double x = x0.at(static_cast<std::size_t>(p.id[i]));
      if (p.flaws_active[i] > 0) {
        activated_x += x;
        ++activated;
        if (p.body[i] == 0 && !run.flyer_activation_time)
          run.flyer_activation_time = simulation.time();
      }
      if (p.D_t[i] >= 1.0) {
        failed_x += x;
        ++failed;
      }
    }
    if (activated > 0 && !run.first_activation_time) {
      run.first_activation_time = simulation.time();
      run.first_activation_x = activated_x / activated;
    }
    if (failed > 0 && !run.first_failure_x) {
      run.first_failure_x = failed_x / failed;
      run.first_failure_time = simulation.time();
    }
  }
  double scab = 0.0, front = 0.0;
  int scab_count = 0, front_count = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    run.activated += p.flaws_active[i];
    if (p.body[i] == 0) run.flyer_activated += p.flaws_active[i];
    if (p.body[i] != 1) continue;
    const double x = x0.at(static_cast<std::size_t>(p.id[i]));
    if (x > run.mid_plane + 2 * run.spacing) {
      scab += p.v[i][0];
      ++scab_count;
    } else if (x < run.mid_plane - 2 * run.spacing) {
      front += p.v[i][0];
      ++front_count;
    }
  }
  run.scab_velocity = scab / scab_count;
  run.front_velocity = front / front_count;
  // The fragments, through the bonds the damage package keeps for Grady-Kipp damage.
  const PairDamage<3>& damage = simulation.package<PairDamage<3>>();
  const FragmentTable<3> table =
      find_fragments(p, damage.bonds(), damage.bond_damage(), Kernel<3>::support());
  double fragment_mass = 0.0, total_mass = 0.0;
  for (const Fragment<3>& f : table.fragments) {
    fragment_mass += f.mass;
    if (f.body == 1 && f.particle_count >= 10) ++run.target_pieces;
  }
  std::size_t back = 0;  // the target's particle farthest along x
  for (std::size_t i = 0; i < p.size(); ++i) {
    total_mass += p.m[i];
    if (p.body[i] == 1 && p.x[i][0] > p.x[back][0]) back = i;
  }
  run.fragment_mass_error = std::abs(fragment_mass / total_mass - 1.0);
  run.scab_piece_front = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (table.fragment_of[i] == table.fragment_of[back])
      run.scab_piece_front =
          std::min(run.scab_piece_front, x0.at(static_cast<std::size_t>(p.id[i])));
  return run;
}

void print(const char* label, const SpallRun& run) {
  std::printf(
      "%s (spacing %.2f mm): impact stress %.1f MPa, weakest flaw of the target %.1f MPa; first "
      "activation at t = %.3f us, x = %.2f mm; first failures at t = %.3f us, x = %.2f mm; flyer's "
      "first activation %.3f us; scab %.2f m/s, target front %.2f m/s; %d target pieces, the "
      "scab's "
      "from x = %.2f mm\n",
      label, run.spacing * 1e3, run.impact_stress / 1e6, run.weakest_flaw_stress / 1e6,
      run.first_activation_time.value_or(-1) * 1e6, run.first_activation_x * 1e3,
      run.first_failure_time.value_or(-1) * 1e6, run.first_failure_x.value_or(-1) * 1e3,
      run.flyer_activation_time.value_or(-1) * 1e6, run.scab_velocity, run.front_velocity,
      run.target_pieces, run.scab_piece_front * 1e3);
}

TEST(BrittleSpall, TheTargetSpallsAtItsMidPlaneAndNotBelowItsWeakestFlaw) {
  const SpallRun coarse = run_spall(std::nullopt);  // the sample, spacing 0.5 mm
  const SpallRun fine = run_spall(std::nullopt, 0.5 * coarse.spacing);
  print("sample", coarse);
  print("fine", fine);
  for (const SpallRun* run : {&coarse, &fine}) {
    ASSERT_TRUE(run->first_activation_time && run->first_failure_x) << "no spall";
    EXPECT_GT(run->impact_stress, run->weakest_flaw_stress);
    EXPECT_NEAR(run->first_activation_x, run->mid_plane, 2 * run->spacing);
    EXPECT_NEAR(*run->first_failure_x, run->mid_plane, 2 * run->spacing);
    // The flyer is loaded in tension only by what the spall leaves ringing in it.
    if (run->flyer_activation_time) {
      EXPECT_GT(*run->flyer_activation_time, *run->first_failure_time);
    }
    EXPECT_GT(run->scab_velocity, run->front_velocity + 1.0);
    // The spall cuts the target in two: the scab, which starts beyond the failed layer, and the
    // part against the flyer; the fragments hold the whole mass.
    EXPECT_EQ(run->target_pieces, 2);
    EXPECT_GT(run->scab_piece_front, run->mid_plane);
    EXPECT_LT(run->fragment_mass_error, 1e-12);
  }
  // The tension at the mid-plane rises over the smeared release fronts, so the weakest flaw
  // activates late by a time proportional to the spacing (measured 3.220 and 2.925 us against
  // 3 d / c_l = 2.612 us); extrapolated to zero spacing (first order) it is 2.63 us.
  const double expected_time = 3.0 * coarse.d / coarse.wave_speed;
  const double extrapolated = 2.0 * *fine.first_activation_time - *coarse.first_activation_time;
  std::printf("first activation extrapolated to zero spacing %.3f us, 3 d / c_l = %.3f us\n",
              extrapolated * 1e6, expected_time * 1e6);
  EXPECT_NEAR(extrapolated, expected_time, 0.05 * expected_time);
  EXPECT_LT(*fine.first_activation_time - expected_time,
            *coarse.first_activation_time - expected_time);

  const SpallRun slow = run_spall(4.0);
  std::printf("at 4 m/s: impact stress %.1f MPa, flaws activated %ld\n", slow.impact_stress / 1e6,
              slow.activated);
  EXPECT_LT(slow.impact_stress, 0.8 * slow.weakest_flaw_stress);
  EXPECT_EQ(slow.activated, 0);
}

}  // namespace
}  // namespace shard
