// A 1D elastic-plastic plate impact at the default smoothing length (docs/validation.md, the
// two-wave solution of uniaxial strain; docs/solver.md, "Smoothing length"): two copper plates
// with bilinear plasticity and a linear EOS ("taylor-bar-copper") meet at V = 200 m/s (each at
// 100 m/s), conventional SPH, the case giving no smoothing_length_factor, so 1D's default eta = 2.
// The exact solution (tests/support/two_wave_solution.hpp) is an elastic precursor to the Hugoniot
// elastic limit and a plastic shock to the state at rest between the plates. Acceptance: the
// target's plateau sigma_x and particle velocity within 1 % of the Rankine-Hugoniot values, the
// plastic front's speed U_L (half height, in the particles' initial coordinates, fitted over
// 0.3-1.2 us) within 1 %, and the front within 2 h of its exact position X_i + U_L t at 1.2 us.
// Measured at dx = 20 um: plateau +0.01 %, U_L -0.45 %, front -1.44 h; the front lags by about
// 1 h from the shock's formation on (-1.04 h at 0.3 us), an offset that scales with h (at 10 um:
// U_L -0.21 %, front -1.25 h at 0.3 us, -1.61 h at 1.2 us, of the halved h). At eta = 1.3 the cubic
// spline's uncorrected lattice gradient is 2.2 % high (kernels/lattice_moments.hpp): the plateau
// is the same but U_L is 1.9 % fast (2.0 % at 10 um: a bias, not a resolution error), and the
// case's runner warns (case/smoothing_length_choice.hpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "shard/case/case_reader.hpp"
#include "shard/case/smoothing_length_choice.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/two_wave_solution.hpp"

namespace shard {
namespace {

constexpr double V = 200.0;         // m/s, closing speed
constexpr double interface = 4e-3;  // m, where the flyer meets the target
constexpr double dx = 2e-5;         // m
constexpr double t_end = 1.2e-6;    // s: the plastic front 4.6 mm into the 8 mm target,
                                    // before the flyer's release catches it

std::string plate_case(const std::string& run_extra) {
  return R"(title = "1D plate impact"
[run]
dimension = 1
end_time = 1.2e-6
formulation = "standard"
)" + run_extra +
         R"(
[[materials]]
name = "copper"
preset = "taylor-bar-copper"

[[bodies]]
name = "flyer"
material = "copper"
continuum = "plates"
shape = { type = "box", min = [0.0], max = [0.004] }
spacing = 2.0e-5
velocity = [100.0]

[[bodies]]
name = "target"
material = "copper"
continuum = "plates"
shape = { type = "box", min = [0.004], max = [0.012] }
spacing = 2.0e-5
velocity = [-100.0]

[output]
interval = 6.0e-7
)";
}

struct Front {
  double t = 0.0;  ///< s
  double X = 0.0;  ///< m, initial coordinate where sigma_x falls through the mid value
};

struct Waves {
  double sigma = 0.0, u = 0.0;  ///< the target's plateau at the end: sigma_x, u + V/2
  std::vector<Front> fronts;    ///< the plastic front at 0.3, 0.6, 0.9, 1.2 us
  double h = 0.0;               ///< m, the particles' smoothing length at the start
  /// U_L measured: the least-squares slope of X against t.
  double speed() const {
    double st = 0, sx = 0, stt = 0, stx = 0;
    const double n = static_cast<double>(fronts.size());
    for (const Front& f : fronts) {
      st += f.t;
      sx += f.X;
      stt += f.t * f.t;
      stx += f.t * f.X;
    }
    return (stx - st * sx / n) / (stt - st * st / n);
  }
};

/// The target's particles in their initial order, (X, sigma_x = p - S_xx).
std::vector<std::pair<double, double>> target_profile(const Particles<1>& p,
                                                      const std::vector<double>& X0) {
  std::vector<std::pair<double, double>> profile;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double X = X0[static_cast<std::size_t>(p.id[i])];
    if (X > interface) profile.emplace_back(X, p.p[i] - p.S[i](0, 0));
  }
  std::sort(profile.begin(), profile.end());
  return profile;
}

/// Where sigma_x falls through `level` ahead of the interface (the plastic front).
double front_at(const std::vector<std::pair<double, double>>& profile, double level) {
  for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
    const auto [X_a, s_a] = profile[k];
    const auto [X_b, s_b] = profile[k + 1];
    if (X_a > interface + 2e-4 && s_a >= level && s_b < level)
      return X_a + (s_a - level) / (s_a - s_b) * (X_b - X_a);
  }
  return 0.0;
}

Waves run(const CaseSpec& spec, const testing::TwoWaves& exact) {
  Model<1> model = build_model<1>(spec);
  std::vector<double> X0(model.particles.size());
  for (std::size_t i = 0; i < model.particles.size(); ++i)
    X0[static_cast<std::size_t>(model.particles.id[i])] = model.particles.x[i][0];
  Simulation<1> simulation(std::move(model));
  Waves w;
  w.h = simulation.particles().h[0];
  const double half = 0.5 * (exact.sigma_1 + exact.sigma_2);
  for (const double t : {0.3e-6, 0.6e-6, 0.9e-6, 1.2e-6}) {
    while (!simulation.finished() && simulation.time() < t * (1 - 1e-9))
      simulation.step();
    w.fronts.push_back(
        {simulation.time(), front_at(target_profile(simulation.particles(), X0), half)});
  }
  const auto& p = simulation.particles();
  double count = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double X = X0[static_cast<std::size_t>(p.id[i])];
    if (X > interface + 5e-4 && X < interface + 3.5e-3) {  // behind the plastic front
      w.sigma += p.p[i] - p.S[i](0, 0);
      w.u += p.v[i][0] + 0.5 * V;
      count += 1.0;
    }
  }
  w.sigma /= count;
  w.u /= count;
  return w;
}

TEST(PlateImpact1D, TheDefaultSmoothingLengthGivesTheRankineHugoniotTwoWaves) {
  const testing::TwoWaves exact =
      testing::exact_two_waves(find_material_preset("taylor-bar-copper"), V);
  const double front = interface + exact.plastic_speed * t_end;
  const CaseSpec by_default = read_case_string(plate_case(""), "plate-impact-1d.toml");
  ASSERT_EQ(by_default.run.smoothing_length_factor, 2.0);
  EXPECT_FALSE(smoothing_length_warning(by_default.run).has_value());
  const Waves w = run(by_default, exact);
  const CaseSpec biased =
      read_case_string(plate_case("smoothing_length_factor = 1.3\n"), "plate-impact-1d.toml");
  EXPECT_TRUE(smoothing_length_warning(biased.run).has_value());
  const Waves b = run(biased, exact);
  const auto report = [&](const char* label, const Waves& r) {
    std::printf(
        "%s: plateau %.4f GPa (%+.2f %%), u %.3f m/s (%+.2f %%), U_L %.1f m/s (%+.2f %%), "
        "front at %.2f us %.4f mm (%+.2f h, h = %.1f um)\n",
        label, r.sigma * 1e-9, 100 * (r.sigma / exact.sigma_2 - 1), r.u,
        100 * (r.u / exact.u_2 - 1), r.speed(), 100 * (r.speed() / exact.plastic_speed - 1),
        r.fronts.back().t * 1e6, r.fronts.back().X * 1e3, (r.fronts.back().X - front) / r.h,
        r.h * 1e6);
  };
  std::printf(
      "exact: HEL %.4f GPa at u_1 = %.2f m/s, plastic %.4f GPa at u_2 = %.1f m/s, U_L = "
      "%.1f m/s, front at %.4f mm\n",
      exact.sigma_1 * 1e-9, exact.u_1, exact.sigma_2 * 1e-9, exact.u_2, exact.plastic_speed,
      front * 1e3);
  report("eta = 2 (default)", w);
  for (const Front& f : w.fronts)
    std::printf("  t %.2f us: front %.4f mm, exact %.4f mm (%+.2f h)\n", f.t * 1e6, f.X * 1e3,
                (interface + exact.plastic_speed * f.t) * 1e3,
                (f.X - interface - exact.plastic_speed * f.t) / w.h);
  report("eta = 1.3", b);
  EXPECT_NEAR(w.sigma / exact.sigma_2, 1.0, 0.01);
  EXPECT_NEAR(w.u / exact.u_2, 1.0, 0.01);
  EXPECT_NEAR(w.speed() / exact.plastic_speed, 1.0, 0.01);
  EXPECT_NEAR(w.fronts.back().X, front, 2.0 * w.h);
  // The biased choice: the same plateau, but the front runs at m U_L.
  EXPECT_NEAR(b.sigma / exact.sigma_2, 1.0, 0.01);
  EXPECT_GT(b.speed() / exact.plastic_speed - 1.0, 0.015);
}

}  // namespace
}  // namespace shard
