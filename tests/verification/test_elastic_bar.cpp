// C1 (docs/validation.md): a 1D elastic bar in uniaxial strain with a velocity step. The right half
// of the bar moves at -V onto the left half at rest; two compression waves run out from the middle
// at the longitudinal speed c_L = sqrt((K + 4G/3) / rho), leaving the material between them at -V/2
// under the stress jump sigma_xx = -rho c_L V/2 [computed]. Acceptance: wave speed within 1 %,
// stress jump within 2 %. Run with conventional SPH (continuity density), with CNSPH and with total
// Lagrangian SPH; linear EOS (K) and an elastic strength model (G) through the Jaumann stress rate.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/linear_eos.hpp"
#include "shard/materials/von_mises_strength.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/shock_tube_analysis.hpp"
#include "support/validation_record.hpp"

namespace shard {
namespace {

constexpr double rho0 = 7850.0;  // kg/m^3, a steel
constexpr double K = 160e9;      // Pa
constexpr double G = 80e9;       // Pa
constexpr double V = 10.0;       // m/s
constexpr double length = 1.0;   // m
constexpr double dx = 1.0e-3;    // m

Model<1> bar(const std::string& formulation, double eta) {
  Model<1> model;
  model.smoothing_length.factor = eta;
  const auto fill = fill_box<1>(Vec<1>(0.0), Vec<1>(length), dx);
  auto& p = model.particles;
  p.resize(fill.x.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = fill.x[i];
    p.v[i][0] = fill.x[i][0] > 0.5 * length ? -V : 0.0;
    p.m[i] = rho0 * fill.particle_volume;
    p.rho[i] = rho0;
    p.T[i] = 298.0;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  Material steel;
  steel.name = "steel";
  steel.eos = std::make_shared<LinearEos>(LinearEosParameters{rho0, K});
  steel.strength = std::make_shared<ElasticStrength>(ElasticParameters{G});
  steel.reference_density = rho0;
  model.materials = {steel};
  model.formulation = kFormulationNames.parse(formulation, "formulation");
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  model.end_time = 0.3 * length / c_L;  // the fronts travel 0.3 m, well short of the free ends
  return model;
}

void check_bar(const std::string& formulation, double eta) {
  Simulation<1> simulation(bar(formulation, eta));
  while (!simulation.finished())
    simulation.step();
  const auto& p = simulation.particles();
  std::vector<double> x, sigma, v;
  for (std::size_t i = 0; i < p.size(); ++i) {
    x.push_back(p.x[i][0]);
    sigma.push_back(p.S[i](0, 0) - p.p[i]);
    v.push_back(p.v[i][0]);
  }
  const double t = simulation.time();
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  const double sigma_exact = -rho0 * c_L * V / 2.0;
  // The plateau between the fronts, away from them and from the initial step.
  const double middle = 0.5 * length - 0.5 * V * t;
  const auto plateau =
      testing::plateau_value(x, sigma, middle - 0.5 * c_L * t, middle + 0.5 * c_L * t);
  const auto velocity =
      testing::plateau_value(x, v, middle - 0.5 * c_L * t, middle + 0.5 * c_L * t);
  // Front positions where sigma crosses half the plateau, searched outwards from the middle.
  const double left = testing::level_crossing(x, sigma, 0.5 * plateau.median,
                                              testing::SearchFrom::left, 0.0, middle);
  const double right = testing::level_crossing(x, sigma, 0.5 * plateau.median,
                                               testing::SearchFrom::right, middle, length);
  // The left front moves into material at rest; the right one into material moving at -V.
  const double speed_left = (0.5 * length - left) / t;
  const double speed_right = (right - 0.5 * length) / t + V;
  std::printf(
      "C1 %s, h = %.1f dx, %ld steps: c_L exact %.1f m/s, left front %.1f (%.2f %%), right front "
      "%.1f (%.2f %%); "
      "stress %.4g Pa exact %.4g (%.2f %%), velocity %.4f m/s exact %.4f\n",
      formulation.c_str(), eta, simulation.step_index(), c_L, speed_left,
      100 * (speed_left / c_L - 1), speed_right, 100 * (speed_right / c_L - 1), plateau.median,
      sigma_exact, 100 * (plateau.median / sigma_exact - 1), velocity.median, -V / 2);
  // The same figures for scripts/validate (docs/validation.md, C1: speed 1 %, stress jump 2 %).
  const auto record = [&](const char* figure, double value, double reference, double tolerance,
                          const char* unit) {
    testing::print_validation({"C1", figure, formulation, value, reference, tolerance,
                               testing::ValidationKind::relative, unit, dx,
                               static_cast<long>(p.size()), simulation.step_index()});
  };
  // The exact profile: sigma_exact and -V/2 between the fronts at 0.5 L - c_L t and
  // 0.5 L + (c_L - V) t; at rest (left) and at -V (right) outside, unstressed.
  std::vector<double> sigma_ref(x.size()), v_ref(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool between = x[i] > 0.5 * length - c_L * t && x[i] < 0.5 * length + (c_L - V) * t;
    sigma_ref[i] = between ? sigma_exact : 0.0;
    v_ref[i] = between ? -V / 2 : (x[i] < 0.5 * length ? 0.0 : -V);
  }
  testing::write_validation_profile("elastic-bar-" + formulation, x,
                                    {{"sigma_xx", sigma, sigma_ref}, {"v_x", v, v_ref}});
  record("left_front_speed", speed_left, c_L, 0.01, "m/s");
  record("right_front_speed", speed_right, c_L, 0.01, "m/s");
  record("stress_jump", plateau.median, sigma_exact, 0.02, "Pa");
  record("particle_velocity", velocity.median, -V / 2, 0.02, "m/s");
  EXPECT_NEAR(speed_left / c_L, 1.0, 0.01) << formulation;
  EXPECT_NEAR(speed_right / c_L, 1.0, 0.01) << formulation;
  EXPECT_NEAR(plateau.median / sigma_exact, 1.0, 0.02) << formulation;
  EXPECT_NEAR(velocity.median, -V / 2, 0.02 * V / 2) << formulation;
}

// Uncorrected SPH carries the kernel's lattice first-moment error into both the strain rate and
// the force: at h = 1.3 dx in 1D that is 2.2 % (tests/solver/kernels) and the measured front is
// 2.1 % fast. At h = 2 dx the 1D cubic spline's first moment is exact, and that is the ratio the
// standard form is accepted at. CNSPH corrects the gradient and meets 1 % at h = 1.3 dx.
TEST(ElasticBar, StandardSphWaveSpeedAndStressJump) {
  check_bar("standard", 2.0);
}
TEST(ElasticBar, CnsphWaveSpeedAndStressJump) {
  check_bar("cnsph", 1.3);
}
// Total Lagrangian SPH: the corrected reference gradient makes F exact for the uniform strain of
// the plateau; the hourglass control (default coefficient) acts on the fronts only.
TEST(ElasticBar, TotalLagrangianWaveSpeedAndStressJump) {
  check_bar("total-lagrangian", 1.3);
}
// Moving-referential SPH (Vignjevic et al. 2009): an uncorrected gradient like `standard`, so
// accepted at h = 2 dx too.
TEST(ElasticBar, MovingReferentialWaveSpeedAndStressJump) {
  check_bar("moving-referential", 2.0);
}

/// Elastic-perfectly-plastic bar (von Mises, Y0 = 1 GPa) hit at 200 m/s: the compression splits
/// into an elastic precursor at c_L carrying the Hugoniot elastic limit of uniaxial strain,
///   sigma_HEL = Y0 (K + 4G/3) / (2G)   [computed: 1.667 GPa],
/// and a slower plastic wave. The precursor plateau must sit at sigma_HEL within 2 %, every
/// particle behind the plastic front must be on the yield surface (sigma_eq within 1 % of Y0: the
/// return puts it there, the ringing behind the front unloads it slightly), no particle outside
/// it, and the plastic strain must be positive there while the precursor stays (nearly) elastic.
TEST(ElasticBar, PlasticBarCarriesTheHugoniotElasticLimit) {
  constexpr double Y0 = 1.0e9, impact = 200.0;
  Model<1> model = bar("cnsph", 1.3);
  model.materials[0].strength = std::make_shared<VonMisesStrength>(VonMisesParameters{G, Y0, 0.0});
  for (auto& v : model.particles.v)
    v[0] *= impact / V;
  Simulation<1> simulation(std::move(model));
  while (!simulation.finished())
    simulation.step();
  const auto& p = simulation.particles();
  const double t = simulation.time();
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  const double c_B = std::sqrt(K / rho0);
  const double sigma_HEL = Y0 * (K + 4.0 * G / 3.0) / (2.0 * G);
  std::vector<double> x, sigma;
  double max_eq = 0.0, min_eq_behind = 1e300, eps_p_precursor = 0.0, eps_p_behind = 1e300;
  const double elastic_front = 0.5 * length - c_L * t, plastic_front = 0.5 * length - c_B * t;
  for (std::size_t i = 0; i < p.size(); ++i) {
    x.push_back(p.x[i][0]);
    sigma.push_back(p.S[i](0, 0) - p.p[i]);
    max_eq = std::max(max_eq, p.sigma_eq[i]);
    if (p.x[i][0] > elastic_front + 0.015 && p.x[i][0] < elastic_front + 0.035)
      eps_p_precursor = std::max(eps_p_precursor, p.eps_p[i]);
    if (p.x[i][0] > plastic_front + 0.02 && p.x[i][0] < 0.45) {
      min_eq_behind = std::min(min_eq_behind, p.sigma_eq[i]);
      eps_p_behind = std::min(eps_p_behind, p.eps_p[i]);
    }
  }
  const auto precursor =
      testing::plateau_value(x, sigma, elastic_front + 0.015, plastic_front - 0.015);
  std::printf(
      "C1 plastic: precursor %.4g Pa, HEL %.4g Pa (%.2f %%); max sigma_eq %.4g Pa "
      "(Y0 %.3g); behind the plastic front min sigma_eq %.4g Pa, min eps_p %.3g\n",
      precursor.median, -sigma_HEL, 100 * (-precursor.median / sigma_HEL - 1), max_eq, Y0,
      min_eq_behind, eps_p_behind);
  EXPECT_NEAR(-precursor.median / sigma_HEL, 1.0, 0.02);
  EXPECT_LE(max_eq, Y0 * (1 + 1e-9));
  EXPECT_NEAR(min_eq_behind / Y0, 1.0, 0.01);
  EXPECT_GT(eps_p_behind, 0.0);
  // The viscous overshoot of the elastic front (above the HEL) yields a little at the front
  // itself (measured 5e-5); the precursor carries at most 1 % of the plastic strain behind.
  EXPECT_LT(eps_p_precursor, 0.01 * eps_p_behind);
}

}  // namespace
}  // namespace shard
