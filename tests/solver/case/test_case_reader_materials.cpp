// The case reader's [[materials]] section: library presets with overridden parameters, materials
// defined by their EOS and strength model, the defaults a body takes from its material, and the
// located refusals of each (docs/case-file.md, "[[materials]]").
#include <gtest/gtest.h>

#include <cmath>

#include "case_reader_test_support.hpp"

namespace shard {
namespace {

using namespace case_testing;

/// A 2D block of the material given by material_table (the [[materials]] entry's lines).
std::string solid_case(std::string_view material_table, std::string_view body_extra = "") {
  return std::string(R"([run]
dimension = 2
end_time = 1e-5

[[materials]]
name = "metal"
)") + std::string(material_table) +
         R"(
[[bodies]]
name = "block"
material = "metal"
shape = { min = [0, 0], max = [0.01, 0.01] }
spacing = 0.001
)" + std::string(body_extra);
}

TEST(CaseReaderMaterials, TakesAPresetWithItsParameters) {
  const CaseSpec spec = read_case_string(solid_case("preset = \"ofhc-copper\"\n"), "case.toml");
  const MaterialSpec& m = spec.materials.at(0);
  EXPECT_EQ(m.preset, "ofhc-copper");
  EXPECT_EQ(m.model.eos.model->name, "mie-gruneisen");
  EXPECT_EQ(m.model.strength.model->name, "johnson-cook");
  EXPECT_DOUBLE_EQ(m.model.strength.value("A"), 90e6);  // docs/validation.md, case D2
  EXPECT_DOUBLE_EQ(m.model.eos.value("c0"), 3940.0);
}

TEST(CaseReaderMaterials, OverridesParametersByDottedOrQuotedKey) {
  const CaseSpec spec = read_case_string(solid_case(R"(preset = "ofhc-copper"
[materials.parameters]
density = 8930
johnson_cook.A = 1.2e8
"mie_gruneisen.s" = 1.5
)"),
                                         "case.toml");
  const MaterialPreset& model = spec.materials.at(0).model;
  EXPECT_DOUBLE_EQ(model.density, 8930.0);
  EXPECT_DOUBLE_EQ(model.strength.value("A"), 1.2e8);
  EXPECT_DOUBLE_EQ(model.eos.value("s"), 1.5);
  EXPECT_DOUBLE_EQ(model.strength.value("B"), 292e6)
      << "a parameter not overridden keeps its value";
}

TEST(CaseReaderMaterials, TakesAMaterialDefinedByItsModels) {
  const CaseSpec spec = read_case_string(solid_case(R"(eos = "linear"
strength = "elastic"
parameters = { density = 1010, linear.bulk_modulus = 7.33e8, elastic.shear_modulus = 1.61e8 }
)"),
                                         "case.toml");
  const MaterialSpec& m = spec.materials.at(0);
  EXPECT_TRUE(m.preset.empty());
  EXPECT_EQ(m.model.eos.model->name, "linear");
  EXPECT_EQ(m.model.strength.model->name, "elastic");
  EXPECT_DOUBLE_EQ(m.model.eos.value("bulk_modulus"), 7.33e8);
  EXPECT_DOUBLE_EQ(m.model.strength.value("shear_modulus"), 1.61e8);
}

TEST(CaseReaderMaterials, TakesElasticConstantsInAnyPair) {
  // E and nu on the linear-EOS preset: K = E / (3 (1 - 2 nu)), G = E / (2 (1 + nu)).
  const CaseSpec linear = read_case_string(
      solid_case("preset = \"taylor-bar-copper\"\nelastic_constants = { youngs_modulus = 2.0e11, "
                 "poisson_ratio = 0.3 }\n"),
      "case.toml");
  const MaterialSpec& steel = linear.materials.at(0);
  EXPECT_NEAR(steel.model.eos.value("bulk_modulus"), 2.0e11 / 1.2, 1.0);
  EXPECT_NEAR(steel.model.strength.value("shear_modulus"), 2.0e11 / 2.6, 1.0);
  ASSERT_TRUE(steel.elastic.has_value());
  EXPECT_NEAR(steel.elastic->youngs_modulus(), 2.0e11, 1.0);
  // K and G on a Mie-Grueneisen preset: c0 = sqrt(K / rho0) with the preset's rho0.
  const CaseSpec mie = read_case_string(
      solid_case("preset = \"ofhc-copper\"\nelastic_constants = { bulk_modulus = 1.4e11, "
                 "shear_modulus = 4.5e10 }\n"),
      "case.toml");
  const MaterialSpec& copper = mie.materials.at(0);
  EXPECT_NEAR(copper.model.eos.value("c0"), std::sqrt(1.4e11 / copper.model.density), 1e-9);
  EXPECT_DOUBLE_EQ(copper.model.strength.value("shear_modulus"), 4.5e10);
  // A material defined in the case takes them in place of its parameters.
  const CaseSpec defined = read_case_string(solid_case(R"(eos = "linear"
strength = "elastic"
parameters = { density = 1010 }
elastic_constants = { bulk_sound_speed = 852.0, shear_modulus = 1.61e8 }
)"),
                                            "case.toml");
  EXPECT_NEAR(defined.materials.at(0).model.eos.value("bulk_modulus"), 1010.0 * 852.0 * 852.0,
              1e-3);
}

TEST(CaseReaderMaterials, RefusesElasticConstantsThatCannotApply) {
  expect_refused_at(
      solid_case("preset = \"taylor-bar-copper\"\nelastic_constants = { youngs_modulus = 2e11 }\n"),
      "elastic_constants", "materials[0].elastic_constants", "exactly two elastic constants");
  expect_refused_at(solid_case("preset = \"taylor-bar-copper\"\nelastic_constants = { "
                               "youngs_modulus = 2e11, poisson_ratio = 0.5 }\n"),
                    "elastic_constants", "materials[0].elastic_constants",
                    "not those of a stable isotropic solid");
  expect_refused_at(solid_case("preset = \"taylor-bar-copper\"\nelastic_constants = { "
                               "youngs_modulus = 2e11, poison_ratio = 0.3 }\n"),
                    "elastic_constants", "materials[0].elastic_constants.poison_ratio",
                    "poisson_ratio");
  expect_refused_at(solid_case(R"(preset = "taylor-bar-copper"
elastic_constants = { youngs_modulus = 2e11, poisson_ratio = 0.3 }
parameters = { linear.bulk_modulus = 1.5e11 }
)"),
                    "elastic_constants", "materials[0].elastic_constants",
                    "parameters.linear.bulk_modulus and elastic_constants both set it");
  expect_refused_at(solid_case(R"(eos = "linear"
parameters = { density = 1000, linear.bulk_modulus = 2e9 }
elastic_constants = { bulk_modulus = 2e9, shear_modulus = 1e9 }
)"),
                    "elastic_constants", "materials[0].elastic_constants", "has no shear modulus");
}

TEST(CaseReaderMaterials, TakesATillotsonMaterialDefinedByItsParameters) {
  // docs/validation.md, case F4 aluminium, defined in the case with a von Mises strength.
  const CaseSpec spec = read_case_string(solid_case(R"(eos = "tillotson"
strength = "von-mises"
[materials.parameters]
density = 2700
tillotson.A = 75.2e9
tillotson.B = 65e9
tillotson.E0 = 5e6
tillotson.E_iv = 3e6
tillotson.E_cv = 13.9e6
tillotson.a = 0.5
tillotson.b = 1.63
"tillotson.alpha" = 5
tillotson.beta = 5
von_mises = { shear_modulus = 26.9e9, yield_stress = 0.3e9 }
)"),
                                         "case.toml");
  const MaterialSpec& m = spec.materials.at(0);
  EXPECT_EQ(m.model.eos.model->name, "tillotson");
  EXPECT_EQ(m.model.strength.model->name, "von-mises");
  EXPECT_DOUBLE_EQ(m.model.density, 2700.0);
  EXPECT_DOUBLE_EQ(m.model.eos.value("A"), 75.2e9);
  EXPECT_DOUBLE_EQ(m.model.eos.value("B"), 65e9);
  EXPECT_DOUBLE_EQ(m.model.eos.value("E0"), 5e6);
  EXPECT_DOUBLE_EQ(m.model.eos.value("E_iv"), 3e6);
  EXPECT_DOUBLE_EQ(m.model.eos.value("E_cv"), 13.9e6);
  EXPECT_DOUBLE_EQ(m.model.eos.value("a"), 0.5);
  EXPECT_DOUBLE_EQ(m.model.eos.value("b"), 1.63);
  EXPECT_DOUBLE_EQ(m.model.eos.value("alpha"), 5.0);
  EXPECT_DOUBLE_EQ(m.model.eos.value("beta"), 5.0);
  EXPECT_DOUBLE_EQ(m.model.strength.value("yield_stress"), 0.3e9);
  // A body of it starts at rho0 with e = 0, at zero pressure.
  EXPECT_DOUBLE_EQ(spec.bodies.at(0).density, 2700.0);
  EXPECT_EQ(*spec.bodies.at(0).specific_internal_energy, 0.0);
}

TEST(CaseReaderMaterials, RefusesABadTillotsonParameter) {
  // E_cv below E_iv: the model refuses it, located at the parameters table.
  const std::string order = solid_case(R"(eos = "tillotson"
[materials.parameters]
density = 2700
tillotson = { A = 75.2e9, B = 65e9, E0 = 5e6, E_iv = 3e6, E_cv = 1e6, a = 0.5, b = 1.63 }
)");
  expect_refused_at(order, "[materials.parameters]", "materials[0].parameters",
                    "E_cv must be > E_iv");
  // A misspelt Tillotson name, with the nearest.
  const std::string typo = solid_case(R"(eos = "tillotson"
[materials.parameters]
density = 2700
tillotson.Eiv = 3e6
)");
  expect_refused_at(typo, "tillotson.Eiv", "materials[0].parameters.tillotson.Eiv",
                    "unknown key; did you mean 'E_iv'?");
  // A Tillotson material without A (its default 0).
  const std::string missing = solid_case("eos = \"tillotson\"\nparameters = { density = 2700 }\n");
  expect_refused_at(missing, "parameters =", "materials[0].parameters", "A must be > 0");
}

TEST(CaseReaderMaterials, ABodyOfDetonationProductsStartsWithTheDetonationEnergy) {
  // JWL: e = E0 / rho0 by default (jwl_eos.hpp), here 7e9 / 1630 J/kg.
  const CaseSpec spec = read_case_string(solid_case("preset = \"tnt\"\n"), "case.toml");
  EXPECT_EQ(spec.materials.at(0).model.eos.model->name, "jwl");
  const BodySpec& body = spec.bodies.at(0);
  EXPECT_DOUBLE_EQ(body.density, 1630.0);
  ASSERT_TRUE(body.specific_internal_energy.has_value());
  EXPECT_DOUBLE_EQ(*body.specific_internal_energy, 7.0e9 / 1630.0);
  // A given energy is kept.
  const CaseSpec given = read_case_string(
      solid_case("preset = \"tnt\"\n", "specific_internal_energy = 1e6\n"), "case.toml");
  EXPECT_DOUBLE_EQ(*given.bodies.at(0).specific_internal_energy, 1e6);
}

TEST(CaseReaderMaterials, ABodyOfASolidTakesItsDensityAndAZeroEnergy) {
  const CaseSpec spec = read_case_string(solid_case("preset = \"4340-steel\"\n"), "case.toml");
  const BodySpec& body = spec.bodies.at(0);
  EXPECT_DOUBLE_EQ(body.density, find_material_preset("4340-steel").density);
  ASSERT_TRUE(body.specific_internal_energy.has_value());
  EXPECT_EQ(*body.specific_internal_energy, 0.0);
  EXPECT_FALSE(body.pressure.has_value());
}

TEST(CaseReaderMaterials, ABodyOfAnIdealGasStillNeedsItsDensityAndState) {
  const std::string no_density = replace(minimal_case, "density = 3\n", "");
  expect_refused(no_density, line_of(no_density, "[[bodies]]"), "bodies[0].density",
                 "missing required value");
  const std::string no_state = replace(minimal_case, "specific_internal_energy = 2.5\n", "");
  expect_refused(no_state, line_of(no_state, "[[bodies]]"), "bodies[0]",
                 "give pressure or specific_internal_energy");
}

TEST(CaseReaderMaterials, TakesTheArtificialStressWithStandardSph) {
  const std::string text = std::string(minimal_case) + "[artificial_stress]\nepsilon = 0.2\n";
  const CaseSpec spec = read_case_string(text, "case.toml");
  ASSERT_TRUE(spec.artificial_stress.has_value());
  EXPECT_DOUBLE_EQ(spec.artificial_stress->epsilon, 0.2);
  EXPECT_DOUBLE_EQ(spec.artificial_stress->exponent, 4.0);
  EXPECT_FALSE(read_case_string(minimal_case, "case.toml").artificial_stress.has_value());
}

// ---- refusals -------------------------------------------------------------------------------

TEST(CaseReaderMaterials, RefusesAnUnknownPresetWithTheNearestName) {
  const std::string text = solid_case("preset = \"ofhc-coper\"\n");
  expect_refused_at(text, "ofhc-coper", "materials[0].preset",
                    "unknown material preset 'ofhc-coper'; did you mean 'ofhc-copper'?");
}

TEST(CaseReaderMaterials, RefusesModelsGivenWithAPreset) {
  const std::string text = solid_case("preset = \"ofhc-copper\"\nstrength = \"von-mises\"\n");
  expect_refused_at(text, "strength =", "materials[0].strength", "a preset fixes its models");
}

TEST(CaseReaderMaterials, RefusesAParameterTheModelsDoNotTake) {
  const std::string misspelt =
      solid_case("preset = \"ofhc-copper\"\nparameters = { densty = 1 }\n");
  expect_refused_at(misspelt, "densty", "materials[0].parameters.densty",
                    "unknown key; did you mean 'density'?");
  // von Mises parameters on a Johnson-Cook preset.
  const std::string other_model = solid_case(
      "preset = \"ofhc-copper\"\n[materials.parameters]\nvon_mises.yield_stress = 1e8\n");
  expect_refused_at(other_model, "von_mises", "materials[0].parameters.von_mises", "unknown key");
  const std::string other_field =
      solid_case("preset = \"ofhc-copper\"\n[materials.parameters]\njohnson_cook.Q = 1e8\n");
  expect_refused_at(other_field, "johnson_cook.Q", "materials[0].parameters.johnson_cook.Q",
                    "unknown key");
}

TEST(CaseReaderMaterials, RefusesAParameterThatIsNotANumber) {
  const std::string text =
      solid_case("preset = \"ofhc-copper\"\n[materials.parameters]\ndensity = \"heavy\"\n");
  expect_refused_at(text, "density =", "materials[0].parameters.density", "expected a number");
  const std::string group =
      solid_case("preset = \"ofhc-copper\"\n[materials.parameters]\njohnson_cook = 3\n");
  expect_refused_at(group, "johnson_cook =", "materials[0].parameters.johnson_cook", "as a table");
}

TEST(CaseReaderMaterials, RefusesAnImpossibleParameterValue) {
  const std::string text = solid_case(
      "preset = \"taylor-bar-copper\"\n[materials.parameters]\nlinear.bulk_modulus = -1\n");
  expect_refused_at(text, "[materials.parameters]", "materials[0].parameters", "bulk_modulus");
}

TEST(CaseReaderMaterials, RefusesADefinedMaterialWithoutItsDensity) {
  const std::string text =
      solid_case("eos = \"linear\"\nparameters = { linear.bulk_modulus = 1e9 }\n");
  expect_refused_at(text, "parameters =", "materials[0].parameters.density", "reference density");
  const std::string none = solid_case("eos = \"linear\"\n");
  expect_refused_at(none, "[[materials]]", "materials[0].parameters.density", "reference density");
}

TEST(CaseReaderMaterials, RefusesTemperatureSofteningWithoutASpecificHeat) {
  const std::string text =
      solid_case("preset = \"ofhc-copper\"\n[materials.parameters]\nspecific_heat = 0\n");
  expect_refused_at(text, "[materials.parameters]", "materials[0].parameters", "specific_heat");
}

TEST(CaseReaderMaterials, RefusesStrengthOrParametersForAnIdealGas) {
  const std::string strong =
      replace(minimal_case, "name = \"gas\"\n", "name = \"gas\"\nstrength = \"elastic\"\n");
  expect_refused_at(strong, "strength", "materials[0].strength", "an ideal gas has no strength");
  const std::string parameters =
      replace(minimal_case, "name = \"gas\"\n", "name = \"gas\"\nparameters = { density = 1 }\n");
  expect_refused_at(parameters, "parameters", "materials[0].parameters", "gamma only");
}

TEST(CaseReaderMaterials, RefusesGammaForAnotherEos) {
  const std::string text = solid_case(
      "eos = \"linear\"\ngamma = 1.4\nparameters = { density = 1, linear.bulk_modulus = 1 }\n");
  expect_refused_at(text, "gamma", "materials[0].gamma", "ideal gas");
}

TEST(CaseReaderMaterials, TakesTotalLagrangianSettingsForThatFormulationOnly) {
  const std::string tl =
      replace(minimal_case, "end_time = 1e-3\n",
              "end_time = 1e-3\nformulation = \"total-lagrangian\"\n") +
      "[total_lagrangian]\nhourglass_coefficient = 0.5\nreference_update_strain = 0.2\n";
  const CaseSpec spec = read_case_string(tl, "case.toml");
  EXPECT_EQ(spec.total_lagrangian.hourglass_coefficient, 0.5);
  EXPECT_EQ(spec.total_lagrangian.reference_update_strain, 0.2);
  EXPECT_EQ(read_case_string(minimal_case, "case.toml").total_lagrangian.reference_update_strain,
            0.0)
      << "no updates by default";
  const std::string standard =
      std::string(minimal_case) + "[total_lagrangian]\nreference_update_strain = 0.2\n";
  expect_refused_at(standard, "[total_lagrangian]", "total_lagrangian",
                    "settings of the 'total-lagrangian' formulation");
  expect_refused_at(replace(tl, "= 0.2", "= -0.2"), "reference_update_strain",
                    "total_lagrangian.reference_update_strain", "must be >= 0");
  // The hourglass control in plastic flow: the elastic spring by default, or viscous.
  EXPECT_EQ(spec.total_lagrangian.plastic_hourglass, PlasticHourglass::elastic);
  EXPECT_EQ(read_case_string(tl + "plastic_hourglass = \"viscous\"\n", "case.toml")
                .total_lagrangian.plastic_hourglass,
            PlasticHourglass::viscous);
  expect_refused_at(tl + "plastic_hourglass = \"spring\"\n", "plastic_hourglass",
                    "total_lagrangian.plastic_hourglass", "viscous");
}

TEST(CaseReaderMaterials, RefusesTheArtificialStressWithOtherFormulations) {
  const std::string text =
      replace(minimal_case, "end_time = 1e-3\n", "end_time = 1e-3\nformulation = \"cnsph\"\n") +
      "[artificial_stress]\n";
  expect_refused_at(text, "[artificial_stress]", "artificial_stress", "'standard' formulation");
  const std::string negative = std::string(minimal_case) + "[artificial_stress]\nexponent = -4\n";
  expect_refused_at(negative, "exponent", "artificial_stress.exponent", "must be > 0");
}

}  // namespace
}  // namespace shard
