// The registry's description of pair damage (pair_damage_parameters.hpp; the laws in
// damage/pair_damage_model.hpp): the keys of [materials.damage] (docs/case-file.md), each
// criterion's and evolution's only with it.

#include <iterator>

#include "shard/materials/fracture_model_descriptor.hpp"
#include "shard/materials/material.hpp"
#include "shard/materials/pair_damage_parameters.hpp"

namespace shard {
namespace {

constexpr PairDamageModel kDefaults{};

// The rows in the order of the case file's table; a choice's default is the index of its name.
constexpr ModelParameter kPairDamageParameters[] = {
    {"criterion", "-", 0.0, kAnyValue,
     "when a bond starts to fail: sigma_n >= strength, stretch >= strain, or the Tuler-Butcher "
     "integral reaching tuler_butcher_integral",
     ParameterKind::choice, kPairDamageCriterionNames.names_},
    {"strength",
     "Pa",
     kNoDefault,
     kPositive,
     "the pair's tensile strength",
     ParameterKind::real,
     {},
     {"criterion", "stress"}},
    {"strength",
     "Pa",
     kNoDefault,
     kNonNegative,
     "the threshold stress sigma_0",
     ParameterKind::real,
     {},
     {"criterion", "tuler-butcher"}},
    {"strain",
     "1",
     kNoDefault,
     kPositive,
     "the pair stretch at which bonds fail",
     ParameterKind::real,
     {},
     {"criterion", "strain"}},
    {"tuler_butcher_exponent",
     "1",
     kDefaults.tuler_butcher_exponent,
     ParameterBounds{1.0},
     "lambda, the exponent of (sigma_n - sigma_0) in the integral",
     ParameterKind::real,
     {},
     {"criterion", "tuler-butcher"}},
    {"tuler_butcher_integral",
     "Pa^lambda s",
     kNoDefault,
     kPositive,
     "the critical integral K_f",
     ParameterKind::real,
     {},
     {"criterion", "tuler-butcher"}},
    {"evolution", "-", 0.0, kAnyValue,
     "how D grows from the onset: at once to 1, linearly over a further stretch, linearly over "
     "a time, or by the particles' crack band (their stress softens so that a crack takes "
     "fracture_energy per unit area; criterion = \"stress\", whose strength is the onset)",
     ParameterKind::choice, kPairDamageEvolutionNames.names_},
    {"softening_strain",
     "1",
     kNoDefault,
     kPositive,
     "the further stretch from the onset to D = 1",
     ParameterKind::real,
     {},
     {"evolution", "linear-strain"}},
    {"failure_time",
     "s",
     kNoDefault,
     kPositive,
     "the time from the onset to D = 1",
     ParameterKind::real,
     {},
     {"evolution", "linear-time"}},
    {"fracture_energy",
     "J/m^2",
     kNoDefault,
     kPositive,
     "G_c, the energy a crack takes per unit area",
     ParameterKind::real,
     {},
     {"evolution", "crack-band"}},
    {"weibull_modulus", "1", kDefaults.weibull_modulus, kNonNegative,
     "m of the bonds' threshold scatter (a Weibull factor of mean 1); 0: every bond alike"},
    {"seed", "1", static_cast<double>(kDefaults.seed), kNonNegative,
     "of the bonds' threshold draws", ParameterKind::integer},
    {"closure", "-", 0.0, kAnyValue,
     "how separated particles meet again: through the SPH sums in compression, or by the crack "
     "contact's penalty force",
     ParameterKind::choice, kCrackClosureNames.names_},
};

}  // namespace

const DamageDescriptor& pair_damage_model() {
  static const DamageDescriptor model{
      "pair",
      "pair_damage",
      "after Vignjevic, Campbell & Libersky (pair forces scaled by 1 - D_ij); Tuler & Butcher "
      "1968 (Int. J. Fract. Mech. 4, 431); crack band: Bazant & Oh 1983 (Mater. Constr. 16, 155)",
      {std::begin(kPairDamageParameters), std::end(kPairDamageParameters)},
      "",
      [](const ModelValues& v, Material& material) {
        PairDamageModel d;
        d.criterion = v.choice("criterion", kPairDamageCriterionNames);
        d.evolution = v.choice("evolution", kPairDamageEvolutionNames);
        d.closure = v.choice("closure", kCrackClosureNames);
        if (v.applies("strength")) d.strength = v.real("strength");
        if (v.applies("strain")) d.strain = v.real("strain");
        if (v.applies("tuler_butcher_exponent"))
          d.tuler_butcher_exponent = v.real("tuler_butcher_exponent");
        if (v.applies("tuler_butcher_integral"))
          d.tuler_butcher_integral = v.real("tuler_butcher_integral");
        if (v.applies("softening_strain")) d.softening_strain = v.real("softening_strain");
        if (v.applies("failure_time")) d.failure_time = v.real("failure_time");
        if (v.applies("fracture_energy")) d.fracture_energy = v.real("fracture_energy");
        d.weibull_modulus = v.real("weibull_modulus");
        d.seed = static_cast<std::uint64_t>(v.integer("seed"));  // >= 0: make checked the bounds
        d.validate();
        material.pair_damage = d;
      }};
  return model;
}

}  // namespace shard
