#pragma once
// The parameters of a material's inter-particle (pair) damage: the criterion that starts a bond's
// failure, the law of its evolution, the bonds' threshold scatter and how separated pairs meet
// again. The laws themselves are in damage/pair_damage_model.hpp; the parameters live here, at the
// level of the material that holds them (materials/material.hpp), so that materials/ does not
// include damage/.

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "shard/core/name_table.hpp"

namespace shard {

enum class PairDamageCriterion { stress, strain, tuler_butcher };
/// How the particles of a separated pair (a broken bond, or a pair across a crack) meet again:
/// through the SPH sums while the pair is in compression (sph), or only through the crack
/// contact's penalty force (contact; contact/crack_contact.hpp).
enum class CrackClosure { sph, contact };
/// crack_band: not a law of the bond but of its particles, which soften their own stress so that a
/// crack takes the fracture energy G_c per unit area (damage/crack_band.hpp); the bonds break once
/// both their particles have failed.
enum class PairDamageEvolution { instantaneous, linear_strain, linear_time, crack_band };

struct PairDamageModel {
  PairDamageCriterion criterion = PairDamageCriterion::stress;
  double strength = 0.0;  ///< Pa: sigma_n at the onset (stress), threshold sigma_0 (tuler-butcher)
  double strain = 0.0;    ///< 1: stretch at the onset (strain criterion)
  double tuler_butcher_exponent = 2.0;  ///< lambda, 1
  double tuler_butcher_integral = 0.0;  ///< K_f, Pa^lambda s
  PairDamageEvolution evolution = PairDamageEvolution::instantaneous;
  double softening_strain = 0.0;  ///< 1: further stretch from the onset to D = 1 (linear-strain)
  double failure_time = 0.0;      ///< s: time from the onset to D = 1 (linear-time)
  double fracture_energy = 0.0;   ///< J/m^2: G_c, the energy per unit crack area (crack-band)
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
    if (evolution == PairDamageEvolution::crack_band) {
      require(criterion == PairDamageCriterion::stress,
              "damage evolution = 'crack-band' takes criterion = 'stress' (its strength is the "
              "particles' tensile strength)");
      require(fracture_energy > 0.0 && std::isfinite(fracture_energy),
              "damage fracture_energy must be > 0 (J/m^2) with evolution = 'crack-band'");
    }
    if (evolution == PairDamageEvolution::linear_time)
      require(failure_time > 0.0 && std::isfinite(failure_time),
              "damage failure_time must be > 0 (s) with evolution = 'linear-time'");
  }
};

/// The names of the case file (docs/case-file.md): [materials.damage] criterion, evolution and
/// closure.
inline constexpr NameTable<PairDamageCriterion, 3> kPairDamageCriterionNames{{{
    {PairDamageCriterion::stress, "stress"},
    {PairDamageCriterion::strain, "strain"},
    {PairDamageCriterion::tuler_butcher, "tuler-butcher"},
}}};
inline constexpr NameTable<PairDamageEvolution, 4> kPairDamageEvolutionNames{{{
    {PairDamageEvolution::instantaneous, "instantaneous"},
    {PairDamageEvolution::linear_strain, "linear-strain"},
    {PairDamageEvolution::linear_time, "linear-time"},
    {PairDamageEvolution::crack_band, "crack-band"},
}}};
inline constexpr NameTable<CrackClosure, 2> kCrackClosureNames{{{
    {CrackClosure::sph, "sph"},
    {CrackClosure::contact, "contact"},
}}};
static_assert(is_complete(kPairDamageCriterionNames, 3));
static_assert(is_complete(kPairDamageEvolutionNames, 4));
static_assert(is_complete(kCrackClosureNames, 2));

}  // namespace shard
