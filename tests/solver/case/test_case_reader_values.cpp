// The case-file reader on valid cases: every value read back, defaults, positions.
#include <gtest/gtest.h>

#include "case_reader_test_support.hpp"

namespace shard {
namespace {

using namespace case_testing;

// ---- valid cases ----------------------------------------------------------------------------

TEST(CaseReader, ReadsEveryValueOfTheSodExample) {
  const CaseSpec spec = read_case_string(sod_case, "sod.toml");
  EXPECT_EQ(spec.file, std::filesystem::path("sod.toml"));
  EXPECT_EQ(spec.title, "Sod shock tube");

  EXPECT_EQ(spec.run.dimension, 1);
  EXPECT_DOUBLE_EQ(spec.run.end_time, 0.2);
  EXPECT_EQ(spec.run.formulation, FormulationKind::standard);
  EXPECT_EQ(spec.run.kernel, KernelType::cubic_spline);
  EXPECT_DOUBLE_EQ(spec.run.smoothing_length_factor, 1.3);
  EXPECT_TRUE(spec.run.variable_smoothing_length);
  EXPECT_DOUBLE_EQ(spec.run.cfl, 0.3);
  EXPECT_DOUBLE_EQ(spec.run.force_factor, 0.25);
  EXPECT_DOUBLE_EQ(spec.run.max_time_step, 0.0);
  EXPECT_EQ(spec.run.max_steps, 0);
  EXPECT_DOUBLE_EQ(spec.run.neighbour_skin, 0.1);

  EXPECT_EQ(spec.artificial_viscosity.type, ArtificialViscosityType::monaghan);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.alpha, 1.0);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.beta, 2.0);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.quadratic, 2.0);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.linear, 0.2);

  ASSERT_EQ(spec.materials.size(), 1u);
  EXPECT_EQ(spec.materials[0].name, "air");
  EXPECT_EQ(spec.materials[0].model.eos.model->name, "ideal-gas");
  EXPECT_DOUBLE_EQ(spec.materials[0].model.eos.value("gamma"), 1.4);

  ASSERT_EQ(spec.bodies.size(), 1u);
  const BodySpec& body = spec.bodies[0];
  EXPECT_EQ(body.name, "left");
  EXPECT_EQ(body.material, "air");
  EXPECT_EQ(body.continuum, "gas");
  EXPECT_EQ(body.shape.type, ShapeType::box);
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
  EXPECT_EQ(spec.run.kernel, KernelType::wendland_c2);
  EXPECT_DOUBLE_EQ(spec.run.smoothing_length_factor, 1.5);
  EXPECT_FALSE(spec.run.variable_smoothing_length);
  EXPECT_DOUBLE_EQ(spec.run.cfl, 0.5);
  EXPECT_DOUBLE_EQ(spec.run.force_factor, 0.1);
  EXPECT_DOUBLE_EQ(spec.run.max_time_step, 1e-7);
  EXPECT_EQ(spec.run.max_steps, 1000);
  EXPECT_DOUBLE_EQ(spec.run.neighbour_skin, 0.25);

  EXPECT_EQ(spec.artificial_viscosity.type, ArtificialViscosityType::von_neumann_richtmyer);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.alpha, 0.5);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.beta, 1.0);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.quadratic, 1.5);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.linear, 0.1);

  ASSERT_EQ(spec.materials.size(), 2u);
  EXPECT_EQ(spec.materials[0].name, "helium");
  EXPECT_DOUBLE_EQ(spec.materials[0].model.eos.value("gamma"), 1.6667);
  EXPECT_EQ(spec.materials[1].name, "argon");
  EXPECT_DOUBLE_EQ(spec.materials[1].model.eos.value("gamma"), 1.67);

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
  EXPECT_EQ(spec.run.formulation, FormulationKind::standard);
  EXPECT_EQ(spec.run.kernel, KernelType::cubic_spline);
  EXPECT_DOUBLE_EQ(spec.run.smoothing_length_factor, 1.3);
  EXPECT_TRUE(spec.run.variable_smoothing_length);
  EXPECT_DOUBLE_EQ(spec.run.cfl, 0.3);
  EXPECT_DOUBLE_EQ(spec.run.force_factor, 0.25);
  EXPECT_DOUBLE_EQ(spec.run.max_time_step, run_defaults.max_time_step);
  EXPECT_DOUBLE_EQ(spec.run.neighbour_skin, 0.1);

  EXPECT_EQ(spec.artificial_viscosity.type, ArtificialViscosityType::monaghan);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.alpha, 1.0);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.beta, 2.0);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.quadratic, viscosity_defaults.quadratic);
  EXPECT_DOUBLE_EQ(spec.artificial_viscosity.linear, viscosity_defaults.linear);

  ASSERT_EQ(spec.materials.size(), 1u);
  EXPECT_EQ(spec.materials[0].model.eos.model->name, "ideal-gas");
  EXPECT_DOUBLE_EQ(spec.materials[0].model.eos.value("gamma"), 1.4);

  ASSERT_EQ(spec.bodies.size(), 1u);
  const BodySpec& body = spec.bodies[0];
  EXPECT_EQ(body.continuum, "block");  // the body's own name
  EXPECT_EQ(body.shape.type, ShapeType::box);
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

}  // namespace
}  // namespace shard
