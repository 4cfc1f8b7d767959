// The case reader's [materials.damage] (docs/case-file.md): the pair-damage model of a material,
// each criterion and evolution with its keys, and the located refusals.
#include <gtest/gtest.h>

#include "case_reader_test_support.hpp"

namespace shard {
namespace {

using namespace case_testing;

/// A solid material "steel" (a preset) with the damage table `damage`.
std::string with_damage(std::string_view damage) {
  return std::string(minimal_case) +
         "\n[[materials]]\nname = \"steel\"\npreset = \"4340-steel\"\n[materials.damage]\n" +
         std::string(damage) + "\n";
}

TEST(CaseReaderDamage, ReadsEachCriterionAndEvolution) {
  CaseSpec spec = read_case_string(with_damage("strength = 1.35e9"), "case.toml");
  ASSERT_EQ(spec.materials.size(), 2u);
  EXPECT_FALSE(spec.materials[0].damage.has_value());
  ASSERT_TRUE(spec.materials[1].damage.has_value());
  EXPECT_EQ(spec.materials[1].damage->criterion, PairDamageCriterion::stress);
  EXPECT_EQ(spec.materials[1].damage->evolution, PairDamageEvolution::instantaneous);
  EXPECT_EQ(spec.materials[1].damage->strength, 1.35e9);
  EXPECT_EQ(spec.materials[1].damage->closure, CrackClosure::sph);
  spec = read_case_string(with_damage("strength = 1.35e9\nclosure = \"contact\""), "case.toml");
  EXPECT_EQ(spec.materials[1].damage->closure, CrackClosure::contact);
  expect_refused_at(with_damage("strength = 1.35e9\nclosure = \"penalty\""), "closure",
                    "materials[1].damage.closure", "contact");

  spec = read_case_string(
      with_damage("criterion = \"strain\"\nstrain = 0.05\nevolution = \"linear-strain\"\n"
                  "softening_strain = 0.1"),
      "case.toml");
  EXPECT_EQ(spec.materials[1].damage->criterion, PairDamageCriterion::strain);
  EXPECT_EQ(spec.materials[1].damage->strain, 0.05);
  EXPECT_EQ(spec.materials[1].damage->evolution, PairDamageEvolution::linear_strain);
  EXPECT_EQ(spec.materials[1].damage->softening_strain, 0.1);

  spec = read_case_string(
      with_damage("criterion = \"tuler-butcher\"\nstrength = 1e9\ntuler_butcher_exponent = 2\n"
                  "tuler_butcher_integral = 1e12\nevolution = \"linear-time\"\n"
                  "failure_time = 1e-7"),
      "case.toml");
  EXPECT_EQ(spec.materials[1].damage->criterion, PairDamageCriterion::tuler_butcher);
  EXPECT_EQ(spec.materials[1].damage->tuler_butcher_integral, 1e12);
  EXPECT_EQ(spec.materials[1].damage->failure_time, 1e-7);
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
}

/// The preset steel (Johnson-Cook strength) with the failure table `failure`.
std::string with_failure(std::string_view failure) {
  return std::string(minimal_case) +
         "\n[[materials]]\nname = \"steel\"\npreset = \"4340-steel\"\n[materials.failure]\n" +
         std::string(failure) + "\n";
}

TEST(CaseReaderDamage, ReadsJohnsonCookFailureWithTheStrengthsTemperatures) {
  const CaseSpec spec = read_case_string(
      with_failure("D1 = 0.05\nD2 = 3.44\nD3 = -2.12\nD4 = 0.002\nD5 = 0.61"), "case.toml");
  ASSERT_TRUE(spec.materials[1].failure.has_value());
  const JohnsonCookFailureParameters& f = *spec.materials[1].failure;
  EXPECT_EQ(f.D3, -2.12);
  EXPECT_EQ(f.melt_temperature, spec.materials[1].model.strength.value("melt_temperature"));
  EXPECT_EQ(f.reference_strain_rate,
            spec.materials[1].model.strength.value("reference_strain_rate"));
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
  EXPECT_FALSE(spec.materials[1].failure.has_value());
  ASSERT_TRUE(spec.materials[1].tensile_damage.has_value());
  EXPECT_EQ(spec.materials[1].tensile_damage->weibull_k, 4e35);
  EXPECT_EQ(spec.materials[1].tensile_damage->weibull_m, 9.0);
  EXPECT_EQ(spec.materials[1].tensile_damage->crack_speed_factor, 0.4);
  EXPECT_EQ(spec.materials[1].tensile_damage->seed, 3u);
  expect_refused_at(with_failure("model = \"grady-kipp\"\nweibull_m = 9"), "[materials.failure]",
                    "materials[1].failure.weibull_k", "missing");
  expect_refused_at(with_failure("model = \"grady-kipp\"\nweibull_k = 4e35\nweibull_m = 9\nD1 = 1"),
                    "D1 = 1", "materials[1].failure.D1", "not a parameter of model = 'grady-kipp'");
  expect_refused_at(with_failure("D1 = 0.05\nD2 = 3.44\nD3 = -2.12\nD4 = 0.002\nD5 = 0.61\n"
                                 "weibull_m = 9"),
                    "weibull_m = 9", "materials[1].failure.weibull_m",
                    "not a parameter of model = 'johnson-cook'");
  expect_refused_at(with_failure("model = \"grady-kipp\"\nweibull_k = 4e35\nweibull_m = 9\n"
                                 "crack_speed_factor = 2"),
                    "[materials.failure]", "materials[1].failure",
                    "crack_speed_factor must be in (0, 1]");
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
