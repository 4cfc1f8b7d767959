// The strain-rate dependence of the fracture strength under Grady-Kipp damage (damage/
// grady_kipp_model.hpp), at material points: a block of basalt particles stretched in uniaxial
// strain at a constant rate eps_dot, each particle taking the exact homogeneous deformation
// (L = eps_dot e_x e_x, rho_dot = -rho eps_dot) through the solver's own stress and damage
// updates (strength_update.hpp, material.hpp, flaw_damage.hpp). The mean stress rises elastically,
// the flaws activate weakest first, and it peaks at the fracture strength sigma*.
//
// Three regimes, each checked:
// - slow loading (against the growth time R_s / c_g): B&A's cap D <= n_a / n_t holds each particle
//   at the fraction of its flaws that are active, so the strength is the quasi-static one computed
//   from the flaws themselves;
// - faster, crack growth limits the damage while flaws remain to activate: Grady & Kipp's
//   sigma* ~ eps_dot^(3/(m+3)) (Grady & Kipp 1980; Melosh, Ryan & Asphaug, JGR 97, 14735, 1992);
// - faster still, every flaw is active before the peak (the body has only about N ln N) and the
//   strength rises nearly in proportion to the rate.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "shard/damage/flaw_damage.hpp"
#include "shard/damage/grady_kipp_model.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/materials/strength_update.hpp"

namespace shard {
namespace {

constexpr double kSpacing = 1e-3;     // m: particle spacing, V_p = spacing^3
constexpr std::size_t kCount = 2000;  // particles of the block, V = 2 cm^3

struct Fracture {
  double strength = 0.0;  ///< sigma*, Pa: the peak of the mean sigma_xx
  double strain = 0.0;    ///< the strain at the peak
  double damage = 0.0;    ///< the mean D_t at the peak
  /// The quasi-static strength: the peak of sigma~ (1 - mean of n_a(eps) / n_t) along the same
  /// path, each particle at its cap at once (the limit of slow loading).
  double static_strength = 0.0;
};

/// Stretches the block at eps_dot (1/s) until its mean stress has fallen to half its peak.
Fracture stretch(double eps_dot) {
  Material material = make_material(find_material_preset("basalt"), "basalt");
  GradyKippParameters flaws_model;
  flaws_model.weibull_k = 4e35;  // 1/m^3, Benz & Asphaug 1999
  flaws_model.weibull_m = 9.0;
  material.tensile_damage = flaws_model;
  const std::vector<Material> materials{material};
  Particles<3> p;
  p.resize(kCount);
  for (std::size_t i = 0; i < kCount; ++i) {
    p.rho[i] = 2700.0;
    p.m[i] = 2700.0 * kSpacing * kSpacing * kSpacing;
    p.h[i] = 1.3 * kSpacing;
    p.id[i] = static_cast<std::int64_t>(i);
    p.L[i] = Mat<3>::Zero();
    p.L[i](0, 0) = eps_dot;
  }
  const FlawDamage<3> flaws(materials, p, 2.0);
  update_thermodynamic_state(materials, p);
  // The explicit step of an SPH run at this spacing (CFL 0.3), finer where the strain rises
  // faster than 1e-6 a step.
  const double dt = std::min(0.3 * p.h[0] / p.c[0], 1e-5 / eps_dot);
  const double G = material.strength->shear_modulus(strength_state(material, p, 0));
  Fracture peak;
  double strain = 0.0;
  for (long step = 0; step < 10000000; ++step) {
    set_deviatoric_stress_rate(materials, p);
    for (std::size_t i = 0; i < kCount; ++i) {
      p.S[i] += dt * p.dS[i];
      p.rho[i] *= std::exp(-eps_dot * dt);
    }
    strain += eps_dot * dt;
    return_to_yield_surface(materials, p, dt, true);
    update_thermodynamic_state(materials, p);
    flaws.advance(materials, p, dt);
    double sigma = 0.0, damage = 0.0, static_damage = 0.0;
    // The intact stress, the same in every particle (homogeneous and elastic), and its strain.
    const double K = p.rho[0] * p.c[0] * p.c[0] - 4.0 * G / 3.0;
    const double intact_stress = (p.S[0](0, 0) - p.p[0] / (1.0 - p.D_t[0])) / (1.0 - p.D_t[0]);
    const double local_strain = intact_stress / youngs_modulus(K, G);
    for (std::size_t i = 0; i < kCount; ++i) {
      sigma += p.S[i](0, 0) - p.p[i];
      damage += p.D_t[i];
      const auto t = flaws.thresholds(i);
      static_damage +=
          static_cast<double>(std::upper_bound(t.begin(), t.end(), local_strain) - t.begin()) /
          static_cast<double>(t.size());
    }
    sigma /= kCount;
    peak.static_strength =
        std::max(peak.static_strength, intact_stress * (1.0 - static_damage / kCount));
    if (sigma > peak.strength) peak = {sigma, strain, damage / kCount, peak.static_strength};
    if (sigma < 0.5 * peak.strength) break;
  }
  return peak;
}

TEST(GradyKippRate, FractureStrengthHasTheQuasiStaticLimitAndTheGradyKippRateDependence) {
  const double rates[] = {1e1, 1e2, 1e3, 1e4, 1e5};  // 1/s
  std::vector<Fracture> results;
  for (const double rate : rates) {
    results.push_back(stretch(rate));
    const Fracture& f = results.back();
    std::printf(
        "eps_dot %7.0e /s: sigma* %7.2f MPa at strain %.3e, mean D %.3f (static %.2f MPa)\n", rate,
        f.strength / 1e6, f.strain, f.damage, f.static_strength / 1e6);
  }
  std::vector<double> slopes;
  for (std::size_t k = 1; k < results.size(); ++k) {
    slopes.push_back(std::log(results[k].strength / results[k - 1].strength) /
                     std::log(rates[k] / rates[k - 1]));
    std::printf("d ln sigma* / d ln eps_dot from %.0e to %.0e /s: %.3f\n", rates[k - 1], rates[k],
                slopes.back());
  }
  // Slow loading (the growth time R_s / c_g = 1.1 us is 1e-5 of the loading time at 10/s): each
  // particle sits at its cap, and the strength is the quasi-static one of its flaws (measured
  // 50.29 against 50.10 MPa: 0.4 %; 3.6 % at 100/s).
  EXPECT_NEAR(results[0].strength / results[0].static_strength, 1.0, 0.01);
  // The strength never falls with the rate.
  for (std::size_t k = 1; k < results.size(); ++k)
    EXPECT_GT(results[k].strength, results[k - 1].strength) << rates[k];
  // Where crack growth limits the damage and flaws remain to activate (1e3 to 1e4 /s here), the
  // Grady-Kipp law sigma* ~ eps_dot^(3/(m+3)) = eps_dot^0.25 (measured 0.225).
  EXPECT_NEAR(slopes[2], 3.0 / (9.0 + 3.0), 0.05);
  // Faster, every flaw is active before the peak and the growth time alone bounds the damage:
  // the strength rises nearly in proportion to the rate (measured 0.75 from 1e4 to 1e5 /s), a
  // limit of the particle form with about N ln N flaws (B&A 1995).
  EXPECT_GT(slopes[3], 0.5);
}

}  // namespace
}  // namespace shard
