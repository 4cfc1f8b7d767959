// The case-file reader on bad input: each refusal names the file, the line, the key and the
// problem (docs/case-file.md, "Error messages").
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "case_reader_test_support.hpp"

namespace shard {
namespace {

using namespace case_testing;

// ---- the file itself ------------------------------------------------------------------------

TEST(CaseReader, RefusesAMissingFile) {
  const std::filesystem::path path = temporary_path("absent.toml");
  try {
    read_case_file(path);
    ADD_FAILURE() << "read a file that does not exist";
  } catch (const CaseError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.line(), 0);
    EXPECT_EQ(std::string(error.what()),
              path.string() + ": cannot open the case file: no such file");
  }
}

TEST(CaseReader, RefusesADirectory) {
  const std::filesystem::path path = temporary_path("directory.toml");
  std::filesystem::create_directories(path);
  try {
    read_case_file(path);
    ADD_FAILURE() << "read a directory";
  } catch (const CaseError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_NE(std::string(error.what()).find(path.string() + ": "), std::string::npos);
    EXPECT_NE(error.problem().find("directory"), std::string::npos) << error.what();
  }
  std::filesystem::remove(path);
}

TEST(CaseReader, RefusesAnUnreadableFile) {
  const std::filesystem::path path = temporary_path("locked.toml");
  std::ofstream(path) << sod_case;
  std::filesystem::permissions(path, std::filesystem::perms::none);
  if (std::ifstream(path)) {
    std::filesystem::remove(path);
    GTEST_SKIP() << "permissions do not stop this user (root?) from reading";
  }
  try {
    read_case_file(path);
    ADD_FAILURE() << "read a file without read permission";
  } catch (const CaseError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_NE(std::string(error.what()).find(path.string() + ": cannot open"), std::string::npos)
        << error.what();
  }
  std::filesystem::remove(path);
}

// ---- TOML syntax ----------------------------------------------------------------------------

TEST(CaseReader, RefusesMalformedTomlAtTheParsersPosition) {
  const std::string text = replace(sod_case, "density = 1.0", "density = ");
  try {
    read_case_string(text, "case.toml");
    ADD_FAILURE() << "accepted malformed TOML";
  } catch (const CaseError& error) {
    EXPECT_EQ(error.line(), 30) << error.what();
    EXPECT_EQ(error.key(), "");
    EXPECT_NE(std::string(error.what()).find("case.toml:30:"), std::string::npos) << error.what();
  }
}

TEST(CaseReader, RefusesARedefinedKey) {
  const std::string text = replace(sod_case, "cfl = 0.3", "cfl = 0.3\ncfl = 0.4");
  try {
    read_case_string(text, "case.toml");
    ADD_FAILURE() << "accepted a key given twice";
  } catch (const CaseError& error) {
    EXPECT_EQ(error.line(), 10) << error.what();
    EXPECT_NE(std::string(error.what()).find("case.toml:10:"), std::string::npos) << error.what();
  }
}

// ---- unknown keys ---------------------------------------------------------------------------

TEST(CaseReader, RefusesAnUnknownTopLevelKey) {
  const std::string text = replace(sod_case, "title =", "titel =");
  expect_refused(text, 1, "titel", "unknown key; did you mean 'title'?");
}

TEST(CaseReader, RefusesAnUnknownRunKey) {
  const std::string text = replace(sod_case, "dimension =", "dimesnion =");
  expect_refused(text, 3, "run.dimesnion", "unknown key; did you mean 'dimension'?");
}

TEST(CaseReader, RefusesAnUnknownArtificialViscosityKey) {
  const std::string text = replace(sod_case, "alpha =", "alpah =");
  expect_refused(text, 16, "artificial_viscosity.alpah", "did you mean 'alpha'?");
}

TEST(CaseReader, RefusesAnUnknownOutputKey) {
  const std::string text = replace(sod_case, "interval = 0.02", "intervall = 0.02");
  expect_refused(text, 34, "output.intervall", "did you mean 'interval'?");
}

TEST(CaseReader, RefusesAnUnknownMaterialKey) {
  const std::string text = replace(sod_case, "gamma =", "gama =");
  expect_refused(text, 23, "materials[0].gama", "did you mean 'gamma'?");
}

TEST(CaseReader, RefusesAnUnknownBodyKeyBeforeTheValueItLacks) {
  const std::string text = replace(sod_case, "density =", "densty =");
  expect_refused(text, 30, "bodies[0].densty", "unknown key; did you mean 'density'?");
  try {
    read_case_string(text, "sod.toml");
  } catch (const CaseError& error) {
    EXPECT_EQ(std::string(error.what()),
              "sod.toml:30:1: bodies[0].densty: unknown key; did you mean 'density'?");
  }
}

TEST(CaseReader, RefusesAnUnknownKeyInTheSecondBody) {
  const std::string text = with_right_state("colour = \"red\"\n");
  expect_refused_at(text, "colour", "bodies[1].colour", "unknown key; known keys here: 'name'");
}

TEST(CaseReader, RefusesAnUnknownShapeKeyAtItsColumn) {
  const std::string text = replace(sod_case, "min = [-0.5]", "mn = [-0.5]");
  expect_refused(text, 28, "bodies[0].shape.mn", "did you mean 'min'?");
  try {
    read_case_string(text, "case.toml");
  } catch (const CaseError& error) {
    EXPECT_EQ(error.column(), 25);
  }
}

TEST(CaseReader, RefusesTheFirstUnknownKeyInTheFile) {
  const std::string text = replace(replace(sod_case, "cfl =", "zzz = 1\ncfl ="),
                                   "force_factor =", "aaa = 1\nforce_factor =");
  expect_refused(text, 9, "run.zzz", "unknown key");
}

TEST(CaseReader, SuggestsNothingForAKeyFarFromAllKnownOnes) {
  const std::string text = replace(sod_case, "cfl = 0.3", "courant_number = 0.3");
  expect_refused(text, 9, "run.courant_number", "unknown key; known keys here: 'dimension'");
  try {
    read_case_string(text, "case.toml");
  } catch (const CaseError& error) {
    EXPECT_EQ(std::string(error.what()).find("did you mean"), std::string::npos) << error.what();
  }
}

// ---- missing values -------------------------------------------------------------------------

TEST(CaseReader, RefusesAMissingRunTable) {
  const std::string text(minimal_case.substr(minimal_case.find("[[materials]]")));
  expect_refused(text, 1, "run", "missing required table [run]");
}

TEST(CaseReader, RefusesAMissingDimension) {
  const std::string text = replace(sod_case, "dimension = 1\n", "");
  expect_refused(text, 2, "run.dimension", "missing required value");
}

TEST(CaseReader, RefusesAMissingEndTime) {
  const std::string text = replace(sod_case, "end_time = 0.2\n", "");
  expect_refused(text, 2, "run.end_time", "missing required value");
}

TEST(CaseReader, RefusesACaseWithoutMaterials) {
  const std::string text = replace(sod_case,
                                   "[[materials]]\nname = \"air\"\neos = \"ideal-gas\"\n"
                                   "gamma = 1.4\n",
                                   "");
  expect_refused(text, 1, "materials", "at least one [[materials]] entry is required");
}

TEST(CaseReader, RefusesAnEmptyMaterialsArray) {
  const std::string text =
      replace(sod_case, "[[materials]]\nname = \"air\"\neos = \"ideal-gas\"\ngamma = 1.4\n", "")
          .insert(0, "materials = []\n");
  expect_refused(text, 1, "materials", "at least one [[materials]] entry is required");
}

TEST(CaseReader, RefusesACaseWithoutBodies) {
  const std::string text(minimal_case.substr(0, minimal_case.find("[[bodies]]")));
  expect_refused(text, 1, "bodies", "at least one [[bodies]] entry is required");
}

TEST(CaseReader, RefusesAMaterialWithoutName) {
  const std::string text = replace(sod_case, "name = \"air\"\n", "");
  expect_refused(text, 20, "materials[0].name", "missing required value");
}

TEST(CaseReader, RefusesABodyWithoutName) {
  const std::string text = replace(sod_case, "name = \"left\"\n", "");
  expect_refused(text, 24, "bodies[0].name", "missing required value");
}

TEST(CaseReader, RefusesABodyWithoutMaterial) {
  const std::string text = replace(sod_case, "material = \"air\"\n", "");
  expect_refused(text, 24, "bodies[0].material", "missing required value");
}

TEST(CaseReader, RefusesABodyWithoutShape) {
  const std::string text =
      replace(sod_case, "shape = { type = \"box\", min = [-0.5], max = [0.5] }\n", "");
  expect_refused(text, 24, "bodies[0].shape", "missing required value");
}

TEST(CaseReader, RefusesABodyWithoutSpacing) {
  const std::string text = replace(sod_case, "spacing = 0.0025\n", "");
  expect_refused(text, 24, "bodies[0].spacing", "missing required value");
}

TEST(CaseReader, RefusesABodyWithoutDensity) {
  const std::string text = replace(sod_case, "density = 1.0\n", "");
  expect_refused(text, 24, "bodies[0].density", "missing required value");
}

TEST(CaseReader, RefusesAShapeWithoutMin) {
  const std::string text = replace(sod_case, "min = [-0.5], ", "");
  expect_refused(text, 28, "bodies[0].shape.min", "missing required value");
}

TEST(CaseReader, RefusesAShapeWithoutMax) {
  const std::string text = replace(sod_case, ", max = [0.5]", "");
  expect_refused(text, 28, "bodies[0].shape.max", "missing required value");
}

// ---- wrong types ----------------------------------------------------------------------------

TEST(CaseReader, RefusesAStringWhereANumberIsExpected) {
  const std::string text = replace(sod_case, "end_time = 0.2", "end_time = \"0.2\"");
  expect_refused(text, 4, "run.end_time", "expected a number, got a string");
}

TEST(CaseReader, RefusesAFloatWhereAnIntegerIsExpected) {
  const std::string text = replace(sod_case, "dimension = 1", "dimension = 1.0");
  expect_refused(text, 3, "run.dimension", "expected an integer, got a floating-point number");
}

TEST(CaseReader, RefusesAStringWhereABooleanIsExpected) {
  const std::string text =
      replace(sod_case, "variable_smoothing_length = true", "variable_smoothing_length = \"yes\"");
  expect_refused(text, 8, "run.variable_smoothing_length", "expected a boolean");
}

TEST(CaseReader, RefusesANumberWhereAStringIsExpected) {
  const std::string text = replace(sod_case, "title = \"Sod shock tube\"", "title = 1");
  expect_refused(text, 1, "title", "expected a string, got an integer");
}

TEST(CaseReader, RefusesAShapeMinOfTheWrongLength) {
  const std::string text = replace(sod_case, "min = [-0.5]", "min = [-0.5, 0.0]");
  expect_refused(text, 28, "bodies[0].shape.min",
                 "expected 1 number, one per dimension (run.dimension = 1), got 2");
}

TEST(CaseReader, RefusesAShapeMaxOfTheWrongLength) {
  const std::string text = replace(minimal_case, "max = [1, 2]", "max = [1, 2, 3]");
  expect_refused(text, 11, "bodies[0].shape.max", "got 3");
}

TEST(CaseReader, RefusesAVelocityOfTheWrongLength) {
  const std::string text = replace(sod_case, "velocity = [0.0]", "velocity = []");
  expect_refused(text, 31, "bodies[0].velocity", "got 0");
}

TEST(CaseReader, RefusesAScalarWhereAVectorIsExpected) {
  const std::string text = replace(sod_case, "velocity = [0.0]", "velocity = 0.0");
  expect_refused(text, 31, "bodies[0].velocity",
                 "expected an array of 1 number, got a floating-point number");
}

TEST(CaseReader, RefusesAStringInAVector) {
  const std::string text = replace(minimal_case, "min = [0, 0]", "min = [0, \"0\"]");
  expect_refused(text, 11, "bodies[0].shape.min[1]", "expected a number, got a string");
}

TEST(CaseReader, RefusesAShapeThatIsNotATable) {
  const std::string text =
      replace(sod_case, "shape = { type = \"box\", min = [-0.5], max = [0.5] }", "shape = \"box\"");
  expect_refused(text, 28, "bodies[0].shape", "expected a table, got a string");
}

TEST(CaseReader, RefusesMaterialsThatAreATable) {
  const std::string text = replace(sod_case, "[[materials]]", "[materials]");
  expect_refused(text, 20, "materials", "expected an array of tables ([[materials]]), got a table");
}

TEST(CaseReader, RefusesARunThatIsNotATable) {
  const std::string text = replace(minimal_case, "[run]\n", "run = 3\n[runs]\n");
  expect_refused(text, 2, "runs", "unknown key; did you mean 'run'?");
  const std::string not_a_table =
      replace(minimal_case, "[run]\ndimension = 2\nend_time = 1e-3\n", "run = 3\n");
  expect_refused(not_a_table, 1, "run", "expected a table, got an integer");
}

// ---- impossible values ----------------------------------------------------------------------

TEST(CaseReader, RefusesADimensionOtherThanOneTwoOrThree) {
  expect_refused(replace(sod_case, "dimension = 1", "dimension = 4"), 3, "run.dimension",
                 "must be 1, 2 or 3 (got 4)");
  expect_refused(replace(sod_case, "dimension = 1", "dimension = 0"), 3, "run.dimension",
                 "must be 1, 2 or 3 (got 0)");
}

TEST(CaseReader, RefusesANonPositiveEndTime) {
  expect_refused(replace(sod_case, "end_time = 0.2", "end_time = 0"), 4, "run.end_time",
                 "must be > 0 (got 0)");
  expect_refused(replace(sod_case, "end_time = 0.2", "end_time = -0.2"), 4, "run.end_time",
                 "must be > 0 (got -0.2)");
}

TEST(CaseReader, RefusesANonFiniteNumber) {
  expect_refused(replace(sod_case, "end_time = 0.2", "end_time = inf"), 4, "run.end_time",
                 "must be a finite number");
  expect_refused(replace(sod_case, "pressure = 1.0", "pressure = nan"), 32, "bodies[0].pressure",
                 "must be a finite number");
}

TEST(CaseReader, RefusesANonPositiveDensity) {
  expect_refused(replace(sod_case, "density = 1.0", "density = 0.0"), 30, "bodies[0].density",
                 "must be > 0 (got 0)");
  expect_refused(replace(sod_case, "density = 1.0", "density = -1"), 30, "bodies[0].density",
                 "must be > 0 (got -1)");
}

TEST(CaseReader, RefusesANonPositiveSpacing) {
  expect_refused(replace(sod_case, "spacing = 0.0025", "spacing = 0"), 29, "bodies[0].spacing",
                 "must be > 0");
  expect_refused(replace(sod_case, "spacing = 0.0025", "spacing = -0.0025"), 29,
                 "bodies[0].spacing", "must be > 0 (got -0.0025)");
}

TEST(CaseReader, RefusesAShapeWhoseMaxIsNotAboveMin) {
  expect_refused(replace(sod_case, "max = [0.5]", "max = [-0.5]"), 28, "bodies[0].shape.max",
                 "must exceed min in every dimension (max[0] = -0.5 <= min[0] = -0.5)");
  expect_refused(replace(minimal_case, "max = [1, 2]", "max = [1, -2]"), 11, "bodies[0].shape.max",
                 "(max[1] = -2 <= min[1] = 0)");
}

TEST(CaseReader, RefusesAGammaNotAboveOne) {
  expect_refused(replace(sod_case, "gamma = 1.4", "gamma = 1.0"), 23, "materials[0].gamma",
                 "must be > 1 (got 1)");
  expect_refused(replace(sod_case, "gamma = 1.4", "gamma = 0.5"), 23, "materials[0].gamma",
                 "must be > 1");
}

TEST(CaseReader, RefusesACflOutsideZeroToOne) {
  expect_refused(replace(sod_case, "cfl = 0.3", "cfl = 0"), 9, "run.cfl", "must be in (0, 1]");
  expect_refused(replace(sod_case, "cfl = 0.3", "cfl = 1.5"), 9, "run.cfl",
                 "must be in (0, 1] (got 1.5)");
  EXPECT_DOUBLE_EQ(read_case_string(replace(sod_case, "cfl = 0.3", "cfl = 1"), "case.toml").run.cfl,
                   1.0);
}

// The guards' keys (docs/case-file.md): a fraction in [0, 1), an error >= 0.
TEST(CaseReader, RefusesGuardThresholdsOutOfRange) {
  const auto with = [](const std::string& line) {
    return replace(sod_case, "cfl = 0.3", "cfl = 0.3\n" + line);
  };
  expect_refused(with("min_time_step_fraction = 1.0"), 10, "run.min_time_step_fraction",
                 "must be in [0, 1) (got 1)");
  expect_refused(with("min_time_step_fraction = -1e-3"), 10, "run.min_time_step_fraction",
                 "must be in [0, 1)");
  expect_refused(with("max_energy_error = -0.1"), 10, "run.max_energy_error",
                 "must be >= 0 (got -0.1)");
  const CaseSpec off =
      read_case_string(with("min_time_step_fraction = 0\nmax_energy_error = 0"), "case.toml");
  EXPECT_DOUBLE_EQ(off.run.min_time_step_fraction, 0.0);
  EXPECT_DOUBLE_EQ(off.run.max_energy_error, 0.0);
  const CaseSpec defaults = read_case_string(sod_case, "case.toml");
  EXPECT_DOUBLE_EQ(defaults.run.min_time_step_fraction, 1e-3);
  EXPECT_DOUBLE_EQ(defaults.run.max_energy_error, 0.05);
}

TEST(CaseReader, RefusesANegativePressure) {
  expect_refused(replace(sod_case, "pressure = 1.0", "pressure = -1e5"), 32, "bodies[0].pressure",
                 "must be >= 0 (got -1e+05)");
}

TEST(CaseReader, RefusesANegativeSpecificInternalEnergy) {
  expect_refused(
      replace(minimal_case, "specific_internal_energy = 2.5", "specific_internal_energy = -2.5"),
      14, "bodies[0].specific_internal_energy", "must be >= 0 (got -2.5)");
}

// moving-referential integrates its own continuity equation: a summed density is refused at the
// key, and the formulation is accepted with the continuity density.
TEST(CaseReader, RefusesSummationDensityWithTheMovingReferentialFormulation) {
  const std::string moving =
      replace(sod_case, "formulation = \"standard\"", "formulation = \"moving-referential\"");
  const std::string summed = replace(moving, "kernel = \"cubic-spline\"",
                                     "kernel = \"cubic-spline\"\ndensity = \"summation\"");
  expect_refused(summed, 7, "run.density", "moving-referential formulation integrates its own");
  EXPECT_EQ(read_case_string(moving, "moving.toml").run.formulation,
            FormulationKind::moving_referential);
}

// stress-point needs a bulk viscosity (the default, Monaghan's, is refused at the formulation or at
// the viscosity type), box bodies, and no summation density.
TEST(CaseReader, RefusesWhatTheStressPointFormulationCannotTake) {
  const std::string staggered =
      replace(sod_case, "formulation = \"standard\"", "formulation = \"stress-point\"");
  expect_refused(staggered, line_of(staggered, "type = \"monaghan\""), "artificial_viscosity.type",
                 "von Neumann-Richtmyer bulk viscosity");
  const std::string bulk =
      replace(staggered, "type = \"monaghan\"", "type = \"von-neumann-richtmyer\"");
  EXPECT_EQ(read_case_string(bulk, "bar.toml").run.formulation, FormulationKind::stress_point);
  expect_refused(replace(bulk, "kernel = \"cubic-spline\"",
                         "kernel = \"cubic-spline\"\ndensity = \"summation\""),
                 7, "run.density", "stress-point formulation integrates its own");
}

// [stress_point] sets the zero-energy-mode viscosity (formulations/stress_point.hpp), 0.1 when
// absent, for the stress-point formulation only.
TEST(CaseReader, TakesStressPointSettingsForThatFormulationOnly) {
  const std::string bulk =
      replace(replace(sod_case, "formulation = \"standard\"", "formulation = \"stress-point\""),
              "type = \"monaghan\"", "type = \"von-neumann-richtmyer\"");
  EXPECT_EQ(read_case_string(bulk, "bar.toml").stress_point.hourglass_viscosity, 0.1);
  const std::string set = bulk + "\n[stress_point]\nhourglass_viscosity = 0.3\n";
  EXPECT_EQ(read_case_string(set, "bar.toml").stress_point.hourglass_viscosity, 0.3);
  EXPECT_EQ(read_case_string(replace(set, "hourglass_viscosity = 0.3", "hourglass_viscosity = 0"),
                             "bar.toml")
                .stress_point.hourglass_viscosity,
            0.0)
      << "0 switches it off";
  expect_refused(replace(set, "hourglass_viscosity = 0.3", "hourglass_viscosity = -0.3"),
                 line_of(set, "hourglass_viscosity"), "stress_point.hourglass_viscosity",
                 "must be >= 0");
  const std::string standard =
      std::string(sod_case) + "\n[stress_point]\nhourglass_viscosity = 0.3\n";
  expect_refused(standard, line_of(standard, "[stress_point]"), "stress_point",
                 "settings of the 'stress-point' formulation");
}

// [moving_referential] picks the continuity form (formulations/moving_referential.hpp), the
// presentation's mass-weighted one when absent, for the moving-referential formulation only.
TEST(CaseReader, TakesMovingReferentialSettingsForThatFormulationOnly) {
  const std::string moving =
      replace(sod_case, "formulation = \"standard\"", "formulation = \"moving-referential\"");
  EXPECT_EQ(read_case_string(moving, "tube.toml").moving_referential.continuity,
            ContinuityForm::mass_weighted);
  const std::string set = moving + "\n[moving_referential]\ncontinuity = \"volume-weighted\"\n";
  EXPECT_EQ(read_case_string(set, "tube.toml").moving_referential.continuity,
            ContinuityForm::volume_weighted);
  expect_refused(replace(set, "\"volume-weighted\"", "\"volume\""), line_of(set, "continuity ="),
                 "moving_referential.continuity", "volume-weighted");
  const std::string standard =
      std::string(sod_case) + "\n[moving_referential]\ncontinuity = \"volume-weighted\"\n";
  expect_refused(standard, line_of(standard, "[moving_referential]"), "moving_referential",
                 "settings of the 'moving-referential' formulation");
}

TEST(CaseReader, RefusesNegativeArtificialViscosityCoefficients) {
  expect_refused(replace(sod_case, "alpha = 1.0", "alpha = -1.0"), 16, "artificial_viscosity.alpha",
                 "must be >= 0");
  expect_refused(replace(sod_case, "beta = 2.0", "beta = -2"), 17, "artificial_viscosity.beta",
                 "must be >= 0");
  expect_refused(replace(sod_case, "quadratic = 2.0", "quadratic = -0.1"), 18,
                 "artificial_viscosity.quadratic", "must be >= 0");
  expect_refused(replace(sod_case, "linear = 0.2", "linear = -0.2"), 19,
                 "artificial_viscosity.linear", "must be >= 0 (got -0.2)");
}

TEST(CaseReader, RefusesANegativeOutputInterval) {
  expect_refused(replace(sod_case, "interval = 0.02", "interval = -0.02"), 34, "output.interval",
                 "must be >= 0 (got -0.02)");
}

TEST(CaseReader, RefusesADiagnosticsIntervalThatIsNotPositiveOrLongerThanTheOutputs) {
  expect_refused(replace(sod_case, "interval = 0.02", "interval = 0.02\ndiagnostics_interval = 0"),
                 35, "output.diagnostics_interval", "must be > 0 (got 0)");
  expect_refused(
      replace(sod_case, "interval = 0.02", "interval = 0.02\ndiagnostics_interval = 0.05"), 35,
      "output.diagnostics_interval", "must not be longer than output.interval (0.02 s)");
}

TEST(CaseReader, ReadsTheDiagnosticsIntervalAndTheFieldsWithTheirLines) {
  const CaseSpec spec = read_case_string(
      replace(sod_case, "interval = 0.02",
              "interval = 0.02\ndiagnostics_interval = 0.001\nfields = [\"pressure\",\n "
              "\"velocity\"]"),
      "sod.toml");
  ASSERT_TRUE(spec.output.diagnostics_interval.has_value());
  EXPECT_DOUBLE_EQ(*spec.output.diagnostics_interval, 0.001);
  EXPECT_EQ(spec.output.fields, (std::vector<std::string>{"pressure", "velocity"}));
  ASSERT_EQ(spec.output.field_positions.size(), 2u);
  EXPECT_EQ(spec.output.field_positions[0].line, 36);
  EXPECT_EQ(spec.output.field_positions[1].line, 37);
}

TEST(CaseReader, RefusesFieldsThatAreNotANonEmptyListOfDistinctNames) {
  expect_refused(replace(sod_case, "interval = 0.02", "interval = 0.02\nfields = []"), 35,
                 "output.fields", "expected a non-empty array of field names");
  expect_refused(replace(sod_case, "interval = 0.02", "interval = 0.02\nfields = \"pressure\""), 35,
                 "output.fields", "expected a non-empty array of field names");
  expect_refused(replace(sod_case, "interval = 0.02", "interval = 0.02\nfields = [\"p\", 3]"), 35,
                 "output.fields[1]", "expected a string");
  expect_refused(replace(sod_case, "interval = 0.02",
                         "interval = 0.02\nfields = [\"pressure\", \"pressure\"]"),
                 35, "output.fields[1]", "given twice");
}

TEST(CaseReader, RefusesANegativeMaxSteps) {
  expect_refused(replace(sod_case, "max_steps = 0", "max_steps = -1"), 12, "run.max_steps",
                 "must be >= 0 (got -1)");
}

TEST(CaseReader, RefusesAnEmptyName) {
  expect_refused(replace(sod_case, "name = \"left\"", "name = \"\""), 25, "bodies[0].name",
                 "must not be empty");
}

// ---- unknown names and inconsistent entries -------------------------------------------------

TEST(CaseReader, RefusesAnUnknownFormulation) {
  expect_refused(replace(sod_case, "formulation = \"standard\"", "formulation = \"standart\""), 5,
                 "run.formulation", "unknown formulation 'standart'; did you mean 'standard'?");
}

TEST(CaseReader, RefusesAnUnknownKernel) {
  expect_refused(replace(sod_case, "kernel = \"cubic-spline\"", "kernel = \"gaussian\""), 6,
                 "run.kernel", "unknown kernel 'gaussian'; known: 'cubic-spline' or 'wendland-c2'");
  expect_refused(replace(sod_case, "kernel = \"cubic-spline\"", "kernel = \"wendland\""), 6,
                 "run.kernel", "did you mean 'wendland-c2'?");
}

TEST(CaseReader, RefusesAnUnknownArtificialViscosityType) {
  expect_refused(replace(sod_case, "type = \"monaghan\"", "type = \"monahgan\""), 15,
                 "artificial_viscosity.type",
                 "unknown artificial viscosity type 'monahgan'; did you mean 'monaghan'?");
}

TEST(CaseReader, RefusesAnUnknownEquationOfState) {
  expect_refused(replace(sod_case, "eos = \"ideal-gas\"", "eos = \"sesame\""), 22,
                 "materials[0].eos", "unknown equation of state 'sesame'; known: 'ideal-gas'");
}

TEST(CaseReader, RefusesAnUnknownShapeType) {
  expect_refused(replace(sod_case, "type = \"box\"", "type = \"sphre\""), 28,
                 "bodies[0].shape.type", "unknown shape type 'sphre'; did you mean 'sphere'?");
  expect_refused(replace(sod_case, "type = \"box\"", "type = \"polygon\""), 28,
                 "bodies[0].shape.type",
                 "unknown shape type 'polygon'; known: 'box', 'plate', 'cylinder', 'sphere', "
                 "'disc', 'annulus', 'file' or 'particles'");
}

TEST(CaseReader, RefusesABodyOfAnUnknownMaterial) {
  expect_refused(replace(sod_case, "material = \"air\"", "material = \"ari\""), 26,
                 "bodies[0].material", "unknown material 'ari'; did you mean 'air'?");
  expect_refused(replace(sod_case, "material = \"air\"", "material = \"steel\""), 26,
                 "bodies[0].material", "unknown material 'steel'; the [[materials]] are: 'air'");
}

TEST(CaseReader, RefusesDuplicateMaterialNames) {
  const std::string text =
      replace(sod_case, "[[bodies]]", "[[materials]]\nname = \"air\"\ngamma = 1.3\n[[bodies]]");
  expect_refused(text, 25, "materials[1].name",
                 "duplicate material name 'air' (first given at line 20)");
}

TEST(CaseReader, RefusesDuplicateBodyNames) {
  const std::string text = replace(with_right_state(), "name = \"right\"", "name = \"left\"");
  expect_refused_at(text, "name = \"left\"\nmaterial = \"air\"\nshape", "bodies[1].name",
                    "duplicate body name 'left' (first given at line 24)");
}

TEST(CaseReader, RefusesABodyWithBothPressureAndSpecificInternalEnergy) {
  const std::string text =
      replace(sod_case, "pressure = 1.0", "pressure = 1.0\nspecific_internal_energy = 2.5");
  expect_refused(text, 33, "bodies[0].specific_internal_energy",
                 "give either pressure or specific_internal_energy, not both");
}

TEST(CaseReader, RefusesABodyWithNeitherPressureNorSpecificInternalEnergy) {
  const std::string text = replace(sod_case, "pressure = 1.0\n", "");
  expect_refused(text, 24, "bodies[0]",
                 "missing initial state: give pressure or specific_internal_energy");
}

}  // namespace
}  // namespace shard
