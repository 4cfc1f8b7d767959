// A planar detonation (1D) under the programmed burn (materials/programmed_burn.hpp): a 60 mm bar
// of Comp B (preset `comp-b`, JWL), free at both ends, lit at x = 0 at t = 0, standard SPH. Behind
// a steady detonation the products are at the Chapman-Jouguet state, then expand in the Taylor
// wave (Fickett & Davis, Detonation, 1979, ch. 2): checked, when the front has run 45 mm, that the
// peak pressure is p_CJ and the particle velocity there u_CJ = D (1 - V_CJ) (both from
// JwlEos::chapman_jouguet_state(): 29.8 GPa and 2162 m/s), that the peak sits at the prescribed
// front x = D t, and that the burn adds no energy. A burn that did not switch the pressure on, or
// on at the wrong place or rate, fails all three.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "shard/case/case_reader.hpp"
#include "shard/materials/jwl_eos.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

constexpr double bar_length = 0.060;  // m
constexpr double front_run = 0.045;   // m, where the front is when it is measured

struct DetonationProfile {
  double peak_pressure = 0.0;   ///< Pa
  double peak_position = 0.0;   ///< m
  double peak_velocity = 0.0;   ///< m/s, the particle velocity where p peaks
  double front_position = 0.0;  ///< m, D t
  double energy_change = 0.0;   ///< (E_end - E_0) / E_0
  double h = 0.0;               ///< m, the smoothing length ahead of the front
};

/// The case file, with END, LENGTH and DX replaced by the end time, bar length and spacing.
constexpr std::string_view case_template = R"([run]
dimension = 1
end_time = END
[[materials]]
name = "comp-b"
preset = "comp-b"
[[bodies]]
name = "charge"
material = "comp-b"
shape = { min = [0], max = [LENGTH] }
spacing = DX
[[detonations]]
point = [0]
)";

/// The bar at this spacing when the front, at D, has run front_run.
DetonationProfile run_bar(double spacing, double D) {
  std::string text(case_template);
  const auto set = [&](std::string_view name, double value) {
    char number[32];
    std::snprintf(number, sizeof number, "%.17g", value);
    text.replace(text.find(name), name.size(), number);
  };
  set("END", front_run / D);
  set("LENGTH", bar_length);
  set("DX", spacing);
  Simulation<1> simulation(build_model<1>(read_case_string(text, "bar.toml")));
  const double E0 = simulation.diagnostics().total_energy();
  while (!simulation.finished())
    simulation.step();
  const auto& p = simulation.particles();
  DetonationProfile profile;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.p[i] <= profile.peak_pressure) continue;
    profile.peak_pressure = p.p[i];
    profile.peak_position = p.x[i][0];
    profile.peak_velocity = p.v[i][0];
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.x[i][0] > bar_length - 5e-3) profile.h = p.h[i];
  profile.front_position = D * simulation.time();
  profile.energy_change = simulation.diagnostics().total_energy() / E0 - 1.0;
  std::printf(
      "planar detonation, spacing %.3f mm, %ld steps: peak p %.2f GPa at x = %.2f mm (front D t "
      "= %.2f mm), u there %.0f m/s, energy change %.1e\n",
      spacing * 1e3, simulation.step_index(), profile.peak_pressure * 1e-9,
      profile.peak_position * 1e3, profile.front_position * 1e3, profile.peak_velocity,
      profile.energy_change);
  return profile;
}

ChapmanJouguetState comp_b_cj() {
  const MaterialPreset& preset = find_material_preset("comp-b");
  return JwlEos(JwlParameters{preset.density, preset.eos.value("A"), preset.eos.value("B"),
                              preset.eos.value("R1"), preset.eos.value("R2"),
                              preset.eos.value("omega"), preset.eos.value("E0")})
      .chapman_jouguet_state();
}

// Measured at spacings 0.2, 0.1, 0.05, 0.025 mm: peak p 31.44, 31.53, 31.56, 31.55 GPa (+5.8 %
// over p_CJ = 29.82 GPa at every spacing: the smeared front's spike, which does not shrink with
// the spacing), u there 2278, 2282, 2294, 2283 m/s (+5.5 %); p / (rho0 u), the speed of the
// front that momentum conservation across it gives, 8013 to 8049 m/s (D_CJ = 8026 m/s). Without
// the compression burn F2 the same bar overdrives itself (a peak of 92 GPa after 25 mm).
TEST(PlanarDetonation, ReachesTheChapmanJouguetStateBehindThePrescribedFront) {
  const ChapmanJouguetState cj = comp_b_cj();
  const double rho0 = cj.density * cj.relative_volume;
  const double u_cj = cj.velocity * (1.0 - cj.relative_volume);  // 2164 m/s
  const DetonationProfile bar = run_bar(0.1e-3, cj.velocity);
  EXPECT_NEAR(bar.peak_pressure / cj.pressure, 1.0, 0.08);
  EXPECT_NEAR(bar.peak_velocity / u_cj, 1.0, 0.08);
  EXPECT_NEAR(bar.peak_pressure / (rho0 * bar.peak_velocity) / cj.velocity, 1.0, 0.01)
      << "the front runs at D";
  EXPECT_NEAR(bar.peak_position, bar.front_position, 3.0 * bar.h);
  EXPECT_LT(std::abs(bar.energy_change), 1e-3);
}

// Other spacings (SHARD_DETONATION_SPACING in m, default 0.025 mm), not run in CI: run with
// --gtest_also_run_disabled_tests.
TEST(PlanarDetonation, DISABLED_Measurement) {
  const char* spacing = std::getenv("SHARD_DETONATION_SPACING");
  const DetonationProfile bar =
      run_bar(spacing ? std::atof(spacing) : 0.025e-3, comp_b_cj().velocity);
  EXPECT_GT(bar.peak_pressure, 0.0);
}

}  // namespace
}  // namespace shard
