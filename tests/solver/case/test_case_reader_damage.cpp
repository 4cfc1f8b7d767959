// The case reader's [materials.damage] (docs/case-file.md): the pair-damage model of a material,
// each criterion and evolution with its keys, and the located refusals.
#include <gtest/gtest.h>

#include "case_reader_test_support.hpp"

namespace shard {
namespace {

using namespace case_testing;

/// The solver's material of the case's material k (make_material: its failure and damage models
/// set from the choices the reader made).
Material material_of(const CaseSpec& spec, std::size_t k) {
  return make_material(spec.materials[k].model, spec.materials[k].name);
}

/// A solid material "steel" (a preset) with the damage table `damage`.
std::string with_damage(std::string_view damage) {
  return std::string(minimal_case) +
         "\n[[materials]]\nname = \"steel\"\npreset = \"4340-steel\"\n[materials.damage]\n" +
         std::string(damage) + "\n";
}

TEST(CaseReaderDamage, ReadsEachCriterionAndEvolution) {
  CaseSpec spec = read_case_string(with_damage("strength = 1.35e9"), "case.toml");
  ASSERT_EQ(spec.materials.size(), 2u);
  EXPECT_FALSE(spec.materials[0].model.damage.has_value());
  EXPECT_FALSE(material_of(spec, 0).pair_damage.has_value());
  ASSERT_TRUE(spec.materials[1].model.damage.has_value());
  Material steel = material_of(spec, 1);
  ASSERT_TRUE(steel.pair_damage.has_value());
  EXPECT_EQ(steel.pair_damage->criterion, PairDamageCriterion::stress);
  EXPECT_EQ(steel.pair_damage->evolution, PairDamageEvolution::instantaneous);
  EXPECT_EQ(steel.pair_damage->strength, 1.35e9);
  EXPECT_EQ(steel.pair_damage->closure, CrackClosure::sph);
  EXPECT_EQ(steel.pair_damage->tuler_butcher_exponent, 2.0);
  EXPECT_EQ(steel.pair_damage->weibull_modulus, 0.0);
  EXPECT_EQ(steel.pair_damage->seed, 1u);
  EXPECT_FALSE(steel.failure.has_value());
  EXPECT_FALSE(steel.tensile_damage.has_value());
  spec = read_case_string(with_damage("strength = 1.35e9\nclosure = \"contact\""), "case.toml");
  EXPECT_EQ(material_of(spec, 1).pair_damage->closure, CrackClosure::contact);
  expect_refused_at(with_damage("strength = 1.35e9\nclosure = \"penalty\""), "closure",
                    "materials[1].damage.closure", "contact");

  spec = read_case_string(
      with_damage("criterion = \"strain\"\nstrain = 0.05\nevolution = \"linear-strain\"\n"
                  "softening_strain = 0.1\nweibull_modulus = 8\nseed = 12345678901234"),
      "case.toml");
  steel = material_of(spec, 1);
  EXPECT_EQ(steel.pair_damage->criterion, PairDamageCriterion::strain);
  EXPECT_EQ(steel.pair_damage->strain, 0.05);
  EXPECT_EQ(steel.pair_damage->strength, 0.0);
  EXPECT_EQ(steel.pair_damage->evolution, PairDamageEvolution::linear_strain);
  EXPECT_EQ(steel.pair_damage->softening_strain, 0.1);
  EXPECT_EQ(steel.pair_damage->weibull_modulus, 8.0);
  EXPECT_EQ(steel.pair_damage->seed, 12345678901234u);

  spec = read_case_string(
      with_damage("criterion = \"tuler-butcher\"\nstrength = 1e9\ntuler_butcher_exponent = 2\n"
                  "tuler_butcher_integral = 1e12\nevolution = \"linear-time\"\n"
                  "failure_time = 1e-7"),
      "case.toml");
  steel = material_of(spec, 1);
  EXPECT_EQ(steel.pair_damage->criterion, PairDamageCriterion::tuler_butcher);
  EXPECT_EQ(steel.pair_damage->strength, 1e9);
  EXPECT_EQ(steel.pair_damage->tuler_butcher_integral, 1e12);
  EXPECT_EQ(steel.pair_damage->evolution, PairDamageEvolution::linear_time);
  EXPECT_EQ(steel.pair_damage->failure_time, 1e-7);
  // The Tuler-Butcher threshold may be 0 (its row's bounds), the spall strength may not.
  spec = read_case_string(with_damage("criterion = \"tuler-butcher\"\nstrength = 0\n"
                                      "tuler_butcher_integral = 1e12"),
                          "case.toml");
  EXPECT_EQ(material_of(spec, 1).pair_damage->strength, 0.0);
  expect_refused_at(with_damage("strength = 0"), "strength = 0", "materials[1].damage.strength",
                    "must be > 0 (got 0)");
}

// The crack band (evolution = "crack-band", damage/crack_band.hpp): fracture_energy with the
// particles' tensile strength, refused with the bond laws' keys, and the bond laws' keys with it.
TEST(CaseReaderDamage, ReadsTheCrackBandAndRefusesItsForeignKeys) {
  const CaseSpec spec = read_case_string(
      with_damage("strength = 2e8\nevolution = \"crack-band\"\nfracture_energy = 300"),
      "case.toml");
  const Material steel = material_of(spec, 1);
  ASSERT_TRUE(steel.pair_damage.has_value());
  EXPECT_EQ(steel.pair_damage->criterion, PairDamageCriterion::stress);
  EXPECT_EQ(steel.pair_damage->evolution, PairDamageEvolution::crack_band);
  EXPECT_EQ(steel.pair_damage->strength, 2e8);
  EXPECT_EQ(steel.pair_damage->fracture_energy, 300.0);
  expect_refused_at(with_damage("strength = 2e8\nfracture_energy = 300"), "fracture_energy",
                    "materials[1].damage.fracture_energy", "(only with evolution = 'crack-band')");
  expect_refused_at(
      with_damage("strength = 2e8\nevolution = \"crack-band\"\nfracture_energy = 300\n"
                  "softening_strain = 0.01"),
      "softening_strain", "materials[1].damage.softening_strain",
      "(only with evolution = 'linear-strain')");
  expect_refused_at(with_damage("strength = 2e8\nevolution = \"crack-band\""), "[materials.damage]",
                    "materials[1].damage.fracture_energy",
                    "required with evolution = 'crack-band'");
  expect_refused_at(with_damage("strength = 2e8\nevolution = \"crack-band\"\nfracture_energy = -1"),
                    "fracture_energy = -1", "materials[1].damage.fracture_energy", "> 0");
  expect_refused_at(with_damage("criterion = \"strain\"\nstrain = 0.01\nevolution = "
                                "\"crack-band\"\nfracture_energy = 300"),
                    "[materials.damage]", "materials[1].damage", "takes criterion = 'stress'");
  // A formulation that does not soften the particles' stress: refused at run.formulation.
  const std::string band =
      with_damage("strength = 2e8\nevolution = \"crack-band\"\nfracture_energy = 300");
  for (const char* formulation : {"standard", "cnsph", "total-lagrangian"})
    EXPECT_NO_THROW(read_case_string(
        replace(band, "end_time = 1e-3",
                "end_time = 1e-3\nformulation = \"" + std::string(formulation) + "\""),
        "case.toml"))
        << formulation;
  expect_refused_at(
      replace(band, "end_time = 1e-3", "end_time = 1e-3\nformulation = \"moving-referential\""),
      "formulation", "run.formulation", "with material 'steel' at case.toml line 17");
}

// [run].stop_when (docs/case-file.md; simulation/broken_bonds_settled.hpp): the window and the
// fraction, and the refusals located at the key.
TEST(CaseReaderDamage, ReadsTheStopCriterionOnBrokenBondsAndRefusesBadValues) {
  const auto with_stop = [](std::string_view stop, bool damage = true) {
    const std::string text = replace(minimal_case, "end_time = 1e-3",
                                     "end_time = 1e-3\nstop_when = " + std::string(stop));
    return damage ? text +
                        "\n[[materials]]\nname = \"steel\"\npreset = \"4340-steel\"\n"
                        "[materials.damage]\nstrength = 1.35e9\n"
                  : text;
  };
  EXPECT_FALSE(read_case_string(with_damage("strength = 1.35e9"), "case.toml").run.stop_when);
  CaseSpec spec = read_case_string(with_stop("{ broken_bonds_settled = 5e-5 }"), "case.toml");
  ASSERT_TRUE(spec.run.stop_when.has_value());
  EXPECT_EQ(spec.run.stop_when->window, 5e-5);
  EXPECT_EQ(spec.run.stop_when->new_fraction, 0.0);
  spec = read_case_string(with_stop("{ broken_bonds_settled = 5e-5, new_bond_fraction = 0.01 }"),
                          "case.toml");
  EXPECT_EQ(spec.run.stop_when->new_fraction, 0.01);

  expect_refused_at(with_stop("5e-5"), "stop_when", "run.stop_when", "expected a table");
  expect_refused_at(with_stop("{ settle_time = 5e-5 }"), "stop_when", "run.stop_when.settle_time",
                    "unknown key");
  expect_refused_at(with_stop("{ new_bond_fraction = 0.01 }"), "stop_when",
                    "run.stop_when.broken_bonds_settled", "missing required value");
  expect_refused_at(with_stop("{ broken_bonds_settled = 0 }"), "stop_when",
                    "run.stop_when.broken_bonds_settled", "must be > 0 (got 0)");
  expect_refused_at(with_stop("{ broken_bonds_settled = 1e-3 }"), "stop_when",
                    "run.stop_when.broken_bonds_settled",
                    "must be shorter than run.end_time (0.001 s)");
  expect_refused_at(with_stop("{ broken_bonds_settled = 5e-5, new_bond_fraction = 1 }"),
                    "stop_when", "run.stop_when.new_bond_fraction", "must be in [0, 1) (got 1)");
  expect_refused_at(with_stop("{ broken_bonds_settled = 5e-5, new_bond_fraction = -0.1 }"),
                    "stop_when", "run.stop_when.new_bond_fraction", "must be in [0, 1)");
  // No material whose bonds can break: the criterion could never be met.
  expect_refused_at(with_stop("{ broken_bonds_settled = 5e-5 }", false), "stop_when",
                    "run.stop_when", "no material has pair damage");
}

TEST(CaseReaderDamage, RefusesMissingForeignAndBadValues) {
  expect_refused_at(with_damage("criterion = \"strain\""), "[materials.damage]",
                    "materials[1].damage.strain", "missing the pair stretch");
  expect_refused_at(with_damage("strength = 1e9\nstrain = 0.1"), "strain = 0.1",
                    "materials[1].damage.strain", "not a parameter of criterion = 'stress'");
  expect_refused_at(with_damage("strength = -1"), "strength = -1", "materials[1].damage.strength",
                    "> 0");
  expect_refused_at(with_damage("strength = 1e9\nevolution = \"linear-time\""),
                    "[materials.damage]", "materials[1].damage.failure_time", "missing");
  expect_refused_at(with_damage("criterion = \"spall\"\nstrength = 1e9"), "criterion",
                    "materials[1].damage.criterion", "stress");
  expect_refused_at(with_damage("strenght = 1e9"), "strenght", "materials[1].damage.strenght",
                    "strength");
  // A key of another choice is refused at the key, naming the choice it belongs to.
  expect_refused_at(with_damage("strength = 1e9\nfailure_time = 1e-6"), "failure_time",
                    "materials[1].damage.failure_time",
                    "not a parameter of criterion = 'stress' with evolution = 'instantaneous' "
                    "(only with evolution = 'linear-time')");
  expect_refused_at(with_damage("criterion = \"strain\"\nstrain = 0.1\nstrength = 1e9"),
                    "strength = 1e9", "materials[1].damage.strength",
                    "(only with criterion = 'stress' or criterion = 'tuler-butcher')");
  expect_refused_at(with_damage("criterion = \"strain\""), "[materials.damage]",
                    "materials[1].damage.strain", "required with criterion = 'strain'");
  // An integer is never a real: a seed of 2.5 (or 2.0) is refused, not rounded.
  expect_refused_at(with_damage("strength = 1e9\nseed = 2.5"), "seed = 2.5",
                    "materials[1].damage.seed", "expected an integer, got a floating-point number");
  expect_refused_at(with_damage("strength = 1e9\nseed = 2.0"), "seed = 2.0",
                    "materials[1].damage.seed", "expected an integer");
  expect_refused_at(with_damage("strength = 1e9\nseed = -1"), "seed = -1",
                    "materials[1].damage.seed", "must be >= 0 (got -1)");
  expect_refused_at(with_damage("strength = 1e9\nweibull_modulus = -2"), "weibull_modulus",
                    "materials[1].damage.weibull_modulus", ">= 0");
}

/// The preset steel (Johnson-Cook strength) with the failure table `failure`.
std::string with_failure(std::string_view failure) {
  return std::string(minimal_case) +
         "\n[[materials]]\nname = \"steel\"\npreset = \"4340-steel\"\n[materials.failure]\n" +
         std::string(failure) + "\n";
}

TEST(CaseReaderDamage, ReadsJohnsonCookFailureWithTheStrengthsTemperatures) {
  CaseSpec spec = read_case_string(
      with_failure("D1 = 0.05\nD2 = 3.44\nD3 = -2.12\nD4 = 0.002\nD5 = 0.61"), "case.toml");
  ASSERT_TRUE(spec.materials[1].model.failure.has_value());
  const Material steel = material_of(spec, 1);
  ASSERT_TRUE(steel.failure.has_value());
  EXPECT_FALSE(steel.tensile_damage.has_value());
  EXPECT_FALSE(steel.pair_damage.has_value());
  const JohnsonCookFailureParameters& f = *steel.failure;
  EXPECT_EQ(f.D1, 0.05);
  EXPECT_EQ(f.D2, 3.44);
  EXPECT_EQ(f.D3, -2.12);
  EXPECT_EQ(f.D4, 0.002);
  EXPECT_EQ(f.D5, 0.61);
  EXPECT_EQ(f.melt_temperature, spec.materials[1].model.strength.value("melt_temperature"));
  EXPECT_EQ(f.room_temperature, spec.materials[1].model.strength.value("room_temperature"));
  EXPECT_EQ(f.reference_strain_rate,
            spec.materials[1].model.strength.value("reference_strain_rate"));
  // The table's values override the strength's.
  spec = read_case_string(with_failure("D1 = 0.05\nD2 = 3.44\nD3 = -2.12\nD4 = 0.002\nD5 = 0.61\n"
                                       "melt_temperature = 1500\nreference_strain_rate = 2"),
                          "case.toml");
  EXPECT_EQ(material_of(spec, 1).failure->melt_temperature, 1500.0);
  EXPECT_EQ(material_of(spec, 1).failure->reference_strain_rate, 2.0);
  // Without a Johnson-Cook strength the temperatures and the rate are required.
  const std::string von_mises =
      std::string(minimal_case) +
      "\n[[materials]]\nname = \"iron\"\npreset = \"taylor-bar-copper\"\n[materials.failure]\n"
      "D1 = 0.05\nD2 = 3.44\nD3 = -2.12\nD4 = 0.002\nD5 = 0.61\n";
  expect_refused_at(von_mises, "[materials.failure]", "materials[1].failure.reference_strain_rate",
                    "missing eps_dot_0, the reference strain rate (1/s); its default is the "
                    "material's johnson_cook.reference_strain_rate");
  spec = read_case_string(
      von_mises + "reference_strain_rate = 1\nroom_temperature = 293\nmelt_temperature = 1356\n",
      "case.toml");
  EXPECT_EQ(material_of(spec, 1).failure->room_temperature, 293.0);
  expect_refused_at(
      von_mises + "reference_strain_rate = 1\nroom_temperature = 293\nmelt_temperature = 200\n",
      "[materials.failure]", "materials[1].failure",
      "melt_temperature must exceed room_temperature");
  expect_refused_at(with_failure("D1 = 0.05\nD2 = 3.44\nD3 = -2.12\nD4 = 0.002\nD5 = 0.61\n"
                                 "melt_temperatur = 1500"),
                    "melt_temperatur", "materials[1].failure.melt_temperatur",
                    "did you mean 'melt_temperature'?");
  expect_refused_at(with_failure("D1 = 0.05\nD2 = 3.44\nD3 = -2.12\nD4 = 0.002"),
                    "[materials.failure]", "materials[1].failure.D5", "missing");
  expect_refused_at(
      with_failure("D1 = 0.05\nD2 = 3.44\nD3 = -2.12\nD4 = 0.002\nD5 = 0.61\nmodel = \"jc\""),
      "model", "materials[1].failure.model", "johnson-cook");
  // A fluid cannot fail by plastic strain.
  const std::string gas = replace(std::string(minimal_case), "name = \"gas\"\n",
                                  "name = \"gas\"\n[materials.failure]\nD1 = 1\n");
  expect_refused_at(gas, "[materials.failure]", "materials[0].failure", "without strength");
}

TEST(CaseReaderDamage, ReadsGradyKippTensileDamageAndRefusesForeignKeys) {
  CaseSpec spec = read_case_string(
      with_failure("model = \"grady-kipp\"\nweibull_k = 4e35\nweibull_m = 9\nseed = 3"),
      "case.toml");
  const Material steel = material_of(spec, 1);
  EXPECT_FALSE(steel.failure.has_value());
  ASSERT_TRUE(steel.tensile_damage.has_value());
  EXPECT_EQ(steel.tensile_damage->weibull_k, 4e35);
  EXPECT_EQ(steel.tensile_damage->weibull_m, 9.0);
  EXPECT_EQ(steel.tensile_damage->crack_speed_factor, 0.4);
  EXPECT_EQ(steel.tensile_damage->seed, 3u);
  expect_refused_at(with_failure("model = \"grady-kipp\"\nweibull_k = 4e35\nweibull_m = 9\n"
                                 "seed = 2.5"),
                    "seed = 2.5", "materials[1].failure.seed", "expected an integer");
  expect_refused_at(with_failure("model = \"grady-kipp\"\nweibull_m = 9"), "[materials.failure]",
                    "materials[1].failure.weibull_k", "missing");
  expect_refused_at(with_failure("model = \"grady-kipp\"\nweibull_k = 4e35\nweibull_m = 9\nD1 = 1"),
                    "D1 = 1", "materials[1].failure.D1", "not a parameter of model = 'grady-kipp'");
  expect_refused_at(with_failure("D1 = 0.05\nD2 = 3.44\nD3 = -2.12\nD4 = 0.002\nD5 = 0.61\n"
                                 "weibull_m = 9"),
                    "weibull_m = 9", "materials[1].failure.weibull_m",
                    "not a parameter of model = 'johnson-cook' (a parameter of 'grady-kipp')");
  expect_refused_at(with_failure("model = \"grady-kipp\"\nweibull_k = 4e35\nweibull_m = 9\n"
                                 "crack_speed_factor = 2"),
                    "crack_speed_factor = 2", "materials[1].failure.crack_speed_factor",
                    "must be in (0, 1] (got 2)");
  const std::string gas = replace(std::string(minimal_case), "name = \"gas\"\n",
                                  "name = \"gas\"\n[materials.failure]\nmodel = \"grady-kipp\"\n");
  expect_refused_at(gas, "[materials.failure]", "materials[0].failure",
                    "Grady-Kipp damage needs a solid with strength");
}

// [[initial_cracks]]: a plane (and an optional extent) of bonds broken at the start; refused
// without a material with pair damage, with a zero normal or a bad extent.
TEST(CaseReaderDamage, ReadsInitialCracks) {
  const std::string damaged = with_damage("strength = 1e9");
  CaseSpec spec = read_case_string(
      damaged +
          "\n[[initial_cracks]]\npoint = [0.5, 1]\nnormal = [1, 0]\n\n"
          "[[initial_cracks]]\npoint = [0.2, 0.3]\nnormal = [0, 2]\nextent = 0.1\n",
      "case.toml");
  ASSERT_EQ(spec.initial_cracks.size(), 2u);
  EXPECT_EQ(spec.initial_cracks[0].point[0], 0.5);
  EXPECT_EQ(spec.initial_cracks[0].normal[0], 1.0);
  EXPECT_FALSE(spec.initial_cracks[0].extent.has_value());
  EXPECT_EQ(spec.initial_cracks[1].normal[1], 2.0);
  EXPECT_EQ(spec.initial_cracks[1].extent.value(), 0.1);
  expect_refused_at(damaged + "\n[[initial_cracks]]\npoint = [0, 0]\nnormal = [0, 0]\n",
                    "normal = [0, 0]", "initial_cracks[0].normal", "must not be zero");
  expect_refused_at(damaged +
                        "\n[[initial_cracks]]\npoint = [0, 0]\nnormal = [1, 0]\n"
                        "extent = -1\n",
                    "extent = -1", "initial_cracks[0].extent", "> 0");
  expect_refused_at(damaged + "\n[[initial_cracks]]\nnormal = [1, 0]\n", "[[initial_cracks]]",
                    "initial_cracks[0].point", "missing");
  const std::string undamaged =
      std::string(minimal_case) + "\n[[initial_cracks]]\npoint = [0, 0]\nnormal = [1, 0]\n";
  expect_refused_at(undamaged, "[[initial_cracks]]", "initial_cracks[0]",
                    "no material has [materials.damage]");
}

}  // namespace
}  // namespace shard
