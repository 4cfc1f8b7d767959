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
//                  the spirit of Grady & Kipp's crack growth at a limited speed);
//   crack-band     no law of the bond: its particles soften their own stress (damage/
//                  crack_band.hpp), and the bond breaks (D = 1) once both have failed
//                  (PairDamage::advance); advance_bond_damage leaves it as it is.
// D never decreases.
//
// Flaws: with a Weibull modulus m > 0 each bond's threshold (strength, strain or K_f) is the
// model's times its own factor f = (-ln(1 - U))^(1/m) / Gamma(1 + 1/m), U uniform in (0, 1) drawn
// once per bond from a hash of its two particle ids and the seed (so the same for both entries and
// for every run and thread count): a Weibull distribution of mean 1, the statistical flaws of
// Mott's and Grady's fragmentation (Grady & Kipp 1980 use a Weibull flaw density). m = 0: none.
// With the crack band the factor is the particle's, on its strength: the draw of the pair (id, id).

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "shard/core/splitmix64.hpp"
#include "shard/materials/pair_damage_parameters.hpp"

namespace shard {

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
  if (bond.damage >= 1.0 || model.evolution == PairDamageEvolution::crack_band) return;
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
    case PairDamageEvolution::crack_band:  // returned above
      return;
  }
  bond.damage = std::clamp(std::max(damage, bond.damage), 0.0, 1.0);
}

}  // namespace shard
