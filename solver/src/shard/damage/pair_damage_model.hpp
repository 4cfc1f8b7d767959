#pragma once
// Inter-particle (pair) damage: the damage D_ij of a bond, the pair of particles i, j that were
// neighbours in the initial configuration, grows from 0 to 1 by a criterion on the pair and a law
// of evolution. The pair's stress force is scaled by (1 - D_ij) (the reference presentation,
// "Damage Modelling": F_i = sum_j [sigma_i rho_j / rho_i + sigma_j rho_i / rho_j] A_ij (1 - D_ij),
// after Vignjevic, Campbell & Libersky; Swegle's inter-particle area A_ij), and at D_ij = 1 the
// particles cease to be neighbours. The quantities on the pair are symmetric in i and j, so both
// entries of a bond evolve identically.
//
// Pair quantities (docs/solver.md "Damage"):
//   normal stress  sigma_n = e_ij . (sigma_i + sigma_j) / 2 . e_ij, sigma = S - p I, tension > 0,
//                  e_ij = x_ij / r_ij (the spall stress of a plane normal to the bond);
//   stretch        epsilon = r_ij / r0_ij - 1, r0_ij the bond's initial length.
//
// Criteria (when the bond starts to fail):
//   stress         sigma_n >= strength (a spall strength, the spall criterion of the issue);
//   strain         epsilon >= strain;
//   tuler-butcher  integral of max(sigma_n - strength, 0)^lambda dt >= K_f (Tuler & Butcher, Int.
//   J.
//                  Fract. Mech. 4, 431, 1968): rate-dependent spall, the threshold is `strength`.
// Evolution (from the onset on):
//   instantaneous  D = 1 at the onset;
//   linear-strain  D = (epsilon_max - epsilon_onset) / softening_strain, capped at 1 (a linear
//                  cohesive softening: the bond loses its stiffness over a further stretch);
//   linear-time    D = (t - t_onset) / failure_time, capped at 1 (a finite crack-opening time, in
//                  the spirit of Grady & Kipp's crack growth at a limited speed).
// D never decreases.
//
// Flaws: with a Weibull modulus m > 0 each bond's threshold (strength, strain or K_f) is the
// model's times its own factor f = (-ln(1 - U))^(1/m) / Gamma(1 + 1/m), U uniform in (0, 1) drawn
// once per bond from a hash of its two particle ids and the seed (so the same for both entries and
// for every run and thread count): a Weibull distribution of mean 1, the statistical flaws of
// Mott's and Grady's fragmentation (Grady & Kipp 1980 use a Weibull flaw density). m = 0: none.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "shard/core/splitmix64.hpp"

namespace shard {

enum class PairDamageCriterion { stress, strain, tuler_butcher };
/// How the particles of a separated pair (a broken bond, or a pair across a crack) meet again:
/// through the SPH sums while the pair is in compression (sph), or only through the crack
/// contact's penalty force (contact; contact/crack_contact.hpp).
enum class CrackClosure { sph, contact };
enum class PairDamageEvolution { instantaneous, linear_strain, linear_time };

struct PairDamageModel {
  PairDamageCriterion criterion = PairDamageCriterion::stress;
  double strength = 0.0;  ///< Pa: sigma_n at the onset (stress), threshold sigma_0 (tuler-butcher)
  double strain = 0.0;    ///< 1: stretch at the onset (strain criterion)
  double tuler_butcher_exponent = 2.0;  ///< lambda, 1
  double tuler_butcher_integral = 0.0;  ///< K_f, Pa^lambda s
  PairDamageEvolution evolution = PairDamageEvolution::instantaneous;
  double softening_strain = 0.0;  ///< 1: further stretch from the onset to D = 1 (linear-strain)
  double failure_time = 0.0;      ///< s: time from the onset to D = 1 (linear-time)
  double weibull_modulus = 0.0;   ///< m of the bonds' threshold scatter; 0: every bond alike
  std::uint64_t seed = 1;         ///< of the bonds' draws
  CrackClosure closure = CrackClosure::sph;

  /// Throws std::invalid_argument naming the first parameter out of range for the chosen
  /// criterion and evolution.
  void validate() const {
    auto require = [](bool ok, const char* what) {
      if (!ok) throw std::invalid_argument(what);
    };
    switch (criterion) {
      case PairDamageCriterion::stress:
        require(strength > 0.0 && std::isfinite(strength), "damage strength must be > 0 (Pa)");
        break;
      case PairDamageCriterion::strain:
        require(strain > 0.0 && std::isfinite(strain), "damage strain must be > 0");
        break;
      case PairDamageCriterion::tuler_butcher:
        require(strength >= 0.0 && std::isfinite(strength), "damage strength must be >= 0 (Pa)");
        require(tuler_butcher_exponent >= 1.0 && std::isfinite(tuler_butcher_exponent),
                "damage tuler_butcher_exponent must be >= 1");
        require(tuler_butcher_integral > 0.0 && std::isfinite(tuler_butcher_integral),
                "damage tuler_butcher_integral must be > 0 (Pa^lambda s)");
        break;
    }
    if (evolution == PairDamageEvolution::linear_strain)
      require(softening_strain > 0.0 && std::isfinite(softening_strain),
              "damage softening_strain must be > 0 with evolution = 'linear-strain'");
    require(weibull_modulus >= 0.0 && std::isfinite(weibull_modulus),
            "damage weibull_modulus must be >= 0 (0: no scatter)");
    if (evolution == PairDamageEvolution::linear_time)
      require(failure_time > 0.0 && std::isfinite(failure_time),
              "damage failure_time must be > 0 (s) with evolution = 'linear-time'");
  }
};

/// The state of one bond: its damage and what its laws remember.
struct BondDamageState {
  double damage = 0.0;       ///< D in [0, 1]
  double onset = -1.0;       ///< stretch (linear-strain) or time (others) at the onset; < 0: none
  double integral = 0.0;     ///< the Tuler-Butcher integral so far, Pa^lambda s
  double max_stretch = 0.0;  ///< the largest stretch so far (linear-strain)
};

/// The threshold factor of the bond between the particles of ids a and b (see "Flaws" above); 1
/// without scatter.
inline double bond_threshold_factor(const PairDamageModel& model, std::int64_t a, std::int64_t b) {
  if (!(model.weibull_modulus > 0.0)) return 1.0;
  // splitmix64 of the ordered pair and the seed: a well-mixed 64-bit value per bond.
  const std::uint64_t z =
      splitmix64_mix((static_cast<std::uint64_t>(std::min(a, b)) * 0x9E3779B97F4A7C15ULL) ^
                     (static_cast<std::uint64_t>(std::max(a, b)) + 0x632BE59BD9B4E019ULL) ^
                     (model.seed * 0xD1B54A32D192ED03ULL));
  const double U = (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;  // in (0, 1)
  const double inverse_m = 1.0 / model.weibull_modulus;
  return std::pow(-std::log1p(-U), inverse_m) / std::tgamma(1.0 + inverse_m);
}

/// Advances one bond over a step of dt ending at time t, with the pair's normal stress sigma_n (Pa)
/// and stretch (1) at the end of the step; `threshold` scales the onset threshold (strength,
/// strain or K_f) of this bond (bond_threshold_factor).
inline void advance_bond_damage(const PairDamageModel& model, BondDamageState& bond, double sigma_n,
                                double stretch, double t, double dt, double threshold = 1.0) {
  if (bond.damage >= 1.0) return;
  bond.max_stretch = std::max(bond.max_stretch, stretch);
  if (bond.onset < 0.0) {
    bool onset = false;
    switch (model.criterion) {
      case PairDamageCriterion::stress:
        onset = sigma_n >= threshold * model.strength;
        break;
      case PairDamageCriterion::strain:
        onset = stretch >= threshold * model.strain;
        break;
      case PairDamageCriterion::tuler_butcher:
        if (sigma_n > model.strength)
          bond.integral += std::pow(sigma_n - model.strength, model.tuler_butcher_exponent) * dt;
        onset = bond.integral >= threshold * model.tuler_butcher_integral;
        break;
    }
    if (!onset) return;
    bond.onset = model.evolution == PairDamageEvolution::linear_strain ? std::max(stretch, 0.0) : t;
  }
  double damage = 1.0;
  switch (model.evolution) {
    case PairDamageEvolution::instantaneous:
      break;
    case PairDamageEvolution::linear_strain:
      damage = (bond.max_stretch - bond.onset) / model.softening_strain;
      break;
    case PairDamageEvolution::linear_time:
      damage = (t - bond.onset) / model.failure_time;
      break;
  }
  bond.damage = std::clamp(std::max(damage, bond.damage), 0.0, 1.0);
}

/// The names of the case file (docs/case-file.md), and back.
constexpr std::string_view to_string(PairDamageCriterion c) {
  switch (c) {
    case PairDamageCriterion::stress:
      return "stress";
    case PairDamageCriterion::strain:
      return "strain";
    case PairDamageCriterion::tuler_butcher:
      return "tuler-butcher";
  }
  return "";
}
constexpr std::string_view to_string(PairDamageEvolution e) {
  switch (e) {
    case PairDamageEvolution::instantaneous:
      return "instantaneous";
    case PairDamageEvolution::linear_strain:
      return "linear-strain";
    case PairDamageEvolution::linear_time:
      return "linear-time";
  }
  return "";
}

}  // namespace shard
