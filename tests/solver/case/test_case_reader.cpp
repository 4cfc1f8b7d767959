// The case-file reader: a valid case reads back every value and its defaults, and every kind of
// bad input is refused with a message naming the file, the line and the key.

#include "shard/case/case_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace shard {
namespace {

/// The example of docs/case-file.md: a 1D Sod shock tube's left state, every key given.
constexpr std::string_view sod_case = R"(title = "Sod shock tube"
[run]
dimension = 1
end_time = 0.2
formulation = "standard"
kernel = "cubic-spline"
smoothing_length_factor = 1.3
variable_smoothing_length = true
cfl = 0.3
force_factor = 0.25
max_time_step = 0.0
max_steps = 0
neighbour_skin = 0.1
[artificial_viscosity]
type = "monaghan"
alpha = 1.0
beta = 2.0
quadratic = 2.0
linear = 0.2
[[materials]]
name = "air"
eos = "ideal-gas"
gamma = 1.4
[[bodies]]
name = "left"
material = "air"
continuum = "gas"
shape = { type = "box", min = [-0.5], max = [0.5] }
spacing = 0.0025
density = 1.0
velocity = [0.0]
pressure = 1.0
[output]
interval = 0.02
name = "result"
progress_interval = 1.0
)";

/// The fewest keys a case needs.
constexpr std::string_view minimal_case = R"([run]
dimension = 2
end_time = 1e-3

[[materials]]
name = "gas"

[[bodies]]
name = "block"
material = "gas"
shape = { min = [0, 0], max = [1, 2] }
spacing = 0.1
density = 3
specific_internal_energy = 2.5
)";

/// text with its only occurrence of from replaced by to; throws (failing the test) otherwise.
std::string replace(std::string_view text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  if (at == std::string_view::npos || text.find(from, at + 1) != std::string_view::npos) {
    throw std::logic_error("test setup: '" + std::string(from) + "' is not in the text once");
  }
  std::string result(text);
  result.replace(at, from.size(), to);
  return result;
}

/// The 1-based line of the first occurrence of fragment in text.
int line_of(std::string_view text, std::string_view fragment) {
  const std::size_t at = text.find(fragment);
  if (at == std::string_view::npos) throw std::logic_error("test setup: fragment not in text");
  int line = 1;
  for (std::size_t i = 0; i < at; ++i)
    line += text[i] == '\n' ? 1 : 0;
  return line;
}

/// Reads text as "case.toml", expecting a CaseError: checks its line, key, that what() carries
/// "case.toml:LINE:" and the key, and that the problem mentions problem_part.
void expect_refused(std::string_view text, int line, const std::string& key,
                    const std::string& problem_part) {
  try {
    read_case_string(text, "case.toml");
    ADD_FAILURE() << "accepted a case that should be refused for " << key << ": " << problem_part;
  } catch (const CaseError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.file(), std::filesystem::path("case.toml")) << message;
    EXPECT_EQ(error.line(), line) << message;
    EXPECT_GT(error.column(), 0) << message;
    EXPECT_EQ(error.key(), key) << message;
    EXPECT_NE(message.find("case.toml:" + std::to_string(line) + ":"), std::string::npos)
        << message;
    EXPECT_NE(message.find(key + ": "), std::string::npos) << message;
    EXPECT_NE(error.problem().find(problem_part), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
  }
}

/// As expect_refused, with the line found as that of the fragment the error is about.
void expect_refused_at(std::string_view text, std::string_view fragment, const std::string& key,
                       const std::string& problem_part) {
  expect_refused(text, line_of(text, fragment), key, problem_part);
}

/// A second body (and material) appended to the Sod case.
std::string with_right_state(std::string_view body_extra = "",
                             std::string_view material_name = "air") {
  std::string text(sod_case);
  text += "[[bodies]]\nname = \"right\"\nmaterial = \"" + std::string(material_name) +
          "\"\nshape = { min = [0.5], max = [1.0] }\nspacing = 0.02\ndensity = 0.125\n"
          "pressure = 0.1\n" +
          std::string(body_extra);
  return text;
}

/// A fresh path under the test's temporary directory.
std::filesystem::path temporary_path(const std::string& name) {
  const auto* test = testing::UnitTest::GetInstance()->current_test_info();
  return std::filesystem::path(testing::TempDir()) /
         (std::string("shard_") + test->name() + "_" + name);
}

// ---- valid cases ----------------------------------------------------------------------------

TEST(CaseReader, ReadsEveryValueOfTheSodExample) {
  const CaseSpec spec = read_case_string(sod_case, "sod.toml");
  EXPECT_EQ(spec.file, std::filesystem::path("sod.toml"));
  EXPECT_EQ(spec.title, "Sod shock tube");

  EXPECT_EQ(spec.run.dimension, 1);
  EXPECT_DOUBLE_EQ(spec.run.end_time, 0.2);
  EXPECT_EQ(spec.run.formulation, "standard");
  EXPECT_EQ(spec.run.kernel, "cubic-spline");
  EXPECT_DOUBLE_EQ(spec.run.smoothing_length_factor, 1.3);
  EXPECT_TRUE(spec.run.variable_smoothing_length);
  EXPECT_DOUBLE_EQ(spec.run.cfl, 0.3);
  EXPECT_DOUBLE_EQ(spec.run.force_factor, 0.25);
  EXPECT_DOUBLE_EQ(spec.run.max_time_step, 0.0);
  EXPECT_EQ(spec.run.max_steps, 0);
  EXPECT_DOUBLE_EQ(spec.run.neighbour_skin, 0.1);

  EXPECT_EQ(spec.artificial_viscosity.type, "monaghan");
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.alpha, 1.0);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.beta, 2.0);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.quadratic, 2.0);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.linear, 0.2);

  ASSERT_EQ(spec.materials.size(), 1u);
  EXPECT_EQ(spec.materials[0].name, "air");
  EXPECT_EQ(spec.materials[0].eos, "ideal-gas");
  EXPECT_DOUBLE_EQ(spec.materials[0].gamma, 1.4);

  ASSERT_EQ(spec.bodies.size(), 1u);
  const BodySpec& body = spec.bodies[0];
  EXPECT_EQ(body.name, "left");
  EXPECT_EQ(body.material, "air");
  EXPECT_EQ(body.continuum, "gas");
  EXPECT_EQ(body.shape.type, "box");
  EXPECT_DOUBLE_EQ(body.shape.min[0], -0.5);
  EXPECT_DOUBLE_EQ(body.shape.max[0], 0.5);
  EXPECT_DOUBLE_EQ(body.shape.min[1], 0.0);
  EXPECT_DOUBLE_EQ(body.shape.max[2], 0.0);
  EXPECT_DOUBLE_EQ(body.spacing, 0.0025);
  EXPECT_DOUBLE_EQ(body.density, 1.0);
  EXPECT_DOUBLE_EQ(body.velocity[0], 0.0);
  ASSERT_TRUE(body.pressure.has_value());
  EXPECT_DOUBLE_EQ(*body.pressure, 1.0);
  EXPECT_FALSE(body.specific_internal_energy.has_value());

  EXPECT_DOUBLE_EQ(spec.output.interval, 0.02);
  EXPECT_EQ(spec.output.name, "result");
  EXPECT_DOUBLE_EQ(spec.output.progress_interval, 1.0);
}

TEST(CaseReader, ReadsValuesThatDifferFromTheDefaults) {
  // Every value differs from its default, so a key that was not read would show.
  constexpr std::string_view text = R"(
[run]
dimension = 3
end_time = 5e-5
formulation = "standard"
kernel = "wendland-c2"
smoothing_length_factor = 1.5
variable_smoothing_length = false
cfl = 0.5
force_factor = 0.1
max_time_step = 1e-7
max_steps = 1000
neighbour_skin = 0.25

[artificial_viscosity]
type = "von-neumann-richtmyer"
alpha = 0.5
beta = 1.0
quadratic = 1.5
linear = 0.1

[[materials]]
name = "helium"
gamma = 1.6667

[[materials]]
name = "argon"
eos = "ideal-gas"
gamma = 1.67

[[bodies]]
name = "jet"
material = "argon"
spacing = 1e-3
density = 1.78
velocity = [100, -2.5, 0.25]
specific_internal_energy = 2e5
[bodies.shape]
type = "box"
min = [0, 0, 0]
max = [0.01, 0.02, 0.03]

[[bodies]]
name = "bath"
material = "helium"
continuum = "jet"
shape = { min = [-1, -2, -3], max = [1, 2, 3] }
spacing = 0.5
density = 2
pressure = 0

[output]
interval = 1e-6
name = "jet_run"
progress_interval = 10
)";
  const CaseSpec spec = read_case_string(text, "jet.toml");
  EXPECT_EQ(spec.title, "");
  EXPECT_EQ(spec.run.dimension, 3);
  EXPECT_DOUBLE_EQ(spec.run.end_time, 5e-5);
  EXPECT_EQ(spec.run.kernel, "wendland-c2");
  EXPECT_DOUBLE_EQ(spec.run.smoothing_length_factor, 1.5);
  EXPECT_FALSE(spec.run.variable_smoothing_length);
  EXPECT_DOUBLE_EQ(spec.run.cfl, 0.5);
  EXPECT_DOUBLE_EQ(spec.run.force_factor, 0.1);
  EXPECT_DOUBLE_EQ(spec.run.max_time_step, 1e-7);
  EXPECT_EQ(spec.run.max_steps, 1000);
  EXPECT_DOUBLE_EQ(spec.run.neighbour_skin, 0.25);

  EXPECT_EQ(spec.artificial_viscosity.type, "von-neumann-richtmyer");
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.alpha, 0.5);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.beta, 1.0);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.quadratic, 1.5);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.linear, 0.1);

  ASSERT_EQ(spec.materials.size(), 2u);
  EXPECT_EQ(spec.materials[0].name, "helium");
  EXPECT_DOUBLE_EQ(spec.materials[0].gamma, 1.6667);
  EXPECT_EQ(spec.materials[1].name, "argon");
  EXPECT_DOUBLE_EQ(spec.materials[1].gamma, 1.67);

  ASSERT_EQ(spec.bodies.size(), 2u);
  const BodySpec& jet = spec.bodies[0];
  EXPECT_EQ(jet.name, "jet");
  EXPECT_EQ(jet.material, "argon");
  EXPECT_EQ(jet.continuum, "jet");
  EXPECT_DOUBLE_EQ(jet.spacing, 1e-3);
  EXPECT_DOUBLE_EQ(jet.density, 1.78);
  EXPECT_DOUBLE_EQ(jet.velocity[0], 100.0);
  EXPECT_DOUBLE_EQ(jet.velocity[1], -2.5);
  EXPECT_DOUBLE_EQ(jet.velocity[2], 0.25);
  EXPECT_FALSE(jet.pressure.has_value());
  ASSERT_TRUE(jet.specific_internal_energy.has_value());
  EXPECT_DOUBLE_EQ(*jet.specific_internal_energy, 2e5);
  EXPECT_DOUBLE_EQ(jet.shape.max[0], 0.01);
  EXPECT_DOUBLE_EQ(jet.shape.max[1], 0.02);
  EXPECT_DOUBLE_EQ(jet.shape.max[2], 0.03);

  const BodySpec& bath = spec.bodies[1];
  EXPECT_EQ(bath.material, "helium");
  EXPECT_EQ(bath.continuum, "jet");
  EXPECT_DOUBLE_EQ(bath.shape.min[0], -1.0);
  EXPECT_DOUBLE_EQ(bath.shape.min[1], -2.0);
  EXPECT_DOUBLE_EQ(bath.shape.min[2], -3.0);
  ASSERT_TRUE(bath.pressure.has_value());
  EXPECT_DOUBLE_EQ(*bath.pressure, 0.0);

  EXPECT_DOUBLE_EQ(spec.output.interval, 1e-6);
  EXPECT_EQ(spec.output.name, "jet_run");
  EXPECT_DOUBLE_EQ(spec.output.progress_interval, 10.0);
}

TEST(CaseReader, AppliesTheDefaultsOfCaseSpec) {
  const CaseSpec spec = read_case_string(minimal_case, "minimal.toml");
  const RunSpec run_defaults;
  const ArtificialViscositySpec viscosity_defaults;
  const OutputSpec output_defaults;
  EXPECT_EQ(spec.title, "");
  EXPECT_EQ(spec.run.dimension, 2);
  EXPECT_DOUBLE_EQ(spec.run.end_time, 1e-3);
  EXPECT_EQ(spec.run.max_steps, 0);
  EXPECT_EQ(spec.run.formulation, "standard");
  EXPECT_EQ(spec.run.kernel, "cubic-spline");
  EXPECT_DOUBLE_EQ(spec.run.smoothing_length_factor, 1.3);
  EXPECT_TRUE(spec.run.variable_smoothing_length);
  EXPECT_DOUBLE_EQ(spec.run.cfl, 0.3);
  EXPECT_DOUBLE_EQ(spec.run.force_factor, 0.25);
  EXPECT_DOUBLE_EQ(spec.run.max_time_step, run_defaults.max_time_step);
  EXPECT_DOUBLE_EQ(spec.run.neighbour_skin, 0.1);

  EXPECT_EQ(spec.artificial_viscosity.type, "monaghan");
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.alpha, 1.0);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.beta, 2.0);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.quadratic, viscosity_defaults.quadratic);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.linear, viscosity_defaults.linear);

  ASSERT_EQ(spec.materials.size(), 1u);
  EXPECT_EQ(spec.materials[0].eos, "ideal-gas");
  EXPECT_DOUBLE_EQ(spec.materials[0].gamma, 1.4);

  ASSERT_EQ(spec.bodies.size(), 1u);
  const BodySpec& body = spec.bodies[0];
  EXPECT_EQ(body.continuum, "block");  // the body's own name
  EXPECT_EQ(body.shape.type, "box");
  EXPECT_DOUBLE_EQ(body.shape.max[1], 2.0);
  EXPECT_DOUBLE_EQ(body.shape.max[2], 0.0);
  EXPECT_DOUBLE_EQ(body.density, 3.0);  // an integer taken as a float
  EXPECT_DOUBLE_EQ(body.velocity[0], 0.0);
  EXPECT_DOUBLE_EQ(body.velocity[1], 0.0);
  EXPECT_FALSE(body.pressure.has_value());
  EXPECT_DOUBLE_EQ(body.specific_internal_energy.value_or(-1.0), 2.5);

  EXPECT_DOUBLE_EQ(spec.output.interval, 0.0);
  EXPECT_EQ(spec.output.name, "result");
  EXPECT_DOUBLE_EQ(spec.output.progress_interval, output_defaults.progress_interval);
}

TEST(CaseReader, RecordsWhereEachMaterialAndBodyIs) {
  const std::string text = with_right_state();
  const CaseSpec spec = read_case_string(text, "sod.toml");
  ASSERT_EQ(spec.bodies.size(), 2u);
  EXPECT_EQ(spec.materials[0].where.file, std::filesystem::path("sod.toml"));
  EXPECT_EQ(spec.materials[0].where.line, 20);
  EXPECT_EQ(spec.materials[0].where.column, 1);
  EXPECT_EQ(spec.bodies[0].where.file, std::filesystem::path("sod.toml"));
  EXPECT_EQ(spec.bodies[0].where.line, 24);
  EXPECT_EQ(spec.bodies[1].where.line, line_of(text, "[[bodies]]\nname = \"right\""));
  EXPECT_EQ(spec.bodies[1].where.line, 37);
}

TEST(CaseReader, ReadsACaseFile) {
  const std::filesystem::path path = temporary_path("sod.toml");
  std::ofstream(path) << sod_case;
  const CaseSpec spec = read_case_file(path);
  EXPECT_EQ(spec.file, path);
  EXPECT_EQ(spec.bodies.at(0).where.file, path);
  EXPECT_DOUBLE_EQ(spec.bodies.at(0).spacing, 0.0025);
  std::filesystem::remove(path);
}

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

TEST(CaseReader, RefusesANegativePressure) {
  expect_refused(replace(sod_case, "pressure = 1.0", "pressure = -1e5"), 32, "bodies[0].pressure",
                 "must be >= 0 (got -1e+05)");
}

TEST(CaseReader, RefusesANegativeSpecificInternalEnergy) {
  expect_refused(
      replace(minimal_case, "specific_internal_energy = 2.5", "specific_internal_energy = -2.5"),
      14, "bodies[0].specific_internal_energy", "must be >= 0 (got -2.5)");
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
  expect_refused(replace(sod_case, "eos = \"ideal-gas\"", "eos = \"tillotson\""), 22,
                 "materials[0].eos", "unknown equation of state 'tillotson'; known: 'ideal-gas'");
}

TEST(CaseReader, RefusesAnUnknownShapeType) {
  expect_refused(replace(sod_case, "type = \"box\"", "type = \"sphere\""), 28,
                 "bodies[0].shape.type", "unknown shape type 'sphere'; known: 'box'");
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
