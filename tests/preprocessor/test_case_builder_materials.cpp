// The case builder's materials: a preset becomes the solver's Material with its EOS, strength
// model, rho0 and plastic heating; its bodies start at the preset's density and temperature; the
// [artificial_stress] table switches Monaghan's artificial stress on with its coefficients.
#include <gtest/gtest.h>

#include "shard/case/case_reader.hpp"
#include "shard/damage/pair_damage.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

constexpr const char* kCopperBlock = R"([run]
dimension = 2
end_time = 1e-5

[artificial_stress]
epsilon = 0.25

[[materials]]
name = "copper"
preset = "ofhc-copper"
parameters = { johnson_cook.A = 1.0e8, initial_temperature = 350 }

[[bodies]]
name = "block"
material = "copper"
shape = { min = [0, 0], max = [0.01, 0.005] }
spacing = 0.001
velocity = [100, 0]
)";

TEST(CaseBuilderMaterials, APresetBecomesTheSolversMaterialAndInitialState) {
  const Model<2> model = build_model<2>(read_case_string(kCopperBlock, "case.toml"));
  ASSERT_EQ(model.materials.size(), 1u);
  const Material& copper = model.materials[0];
  EXPECT_EQ(copper.name, "copper");
  ASSERT_TRUE(copper.eos && copper.strength);
  EXPECT_EQ(copper.eos->name(), "mie-gruneisen");
  EXPECT_EQ(copper.strength->name(), "johnson-cook");
  EXPECT_DOUBLE_EQ(copper.reference_density, 8960.0);
  EXPECT_DOUBLE_EQ(copper.heating.specific_heat, 383.0);
  // The override reaches the model: the yield stress at zero plastic strain, room temperature and
  // the reference rate is A (T = T_r, so no softening; rate term ln 1 = 0).
  StrengthState state;
  state.temperature = find_material_preset("ofhc-copper").strength.value("room_temperature");
  state.plastic_strain_rate =
      find_material_preset("ofhc-copper").strength.value("reference_strain_rate");
  EXPECT_NEAR(copper.strength->yield_stress(state), 1.0e8, 1.0);

  const auto& p = model.particles;
  ASSERT_EQ(p.size(), 50u);  // 10 x 5 on the 1 mm lattice
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_DOUBLE_EQ(p.rho[i], 8960.0);
    EXPECT_DOUBLE_EQ(p.T[i], 350.0);
    EXPECT_DOUBLE_EQ(p.e[i], 0.0);
    EXPECT_DOUBLE_EQ(p.v[i][0], 100.0);
    mass += p.m[i];
  }
  EXPECT_NEAR(mass, 8960.0 * 0.01 * 0.005, 1e-12);

  EXPECT_TRUE(model.formulation_settings.artificial_stress.enabled);
  EXPECT_DOUBLE_EQ(model.formulation_settings.artificial_stress.epsilon, 0.25);
  EXPECT_DOUBLE_EQ(model.formulation_settings.artificial_stress.exponent, 4.0);
}

TEST(CaseBuilderMaterials, WithoutTheTableThereIsNoArtificialStress) {
  std::string text = kCopperBlock;
  text.erase(text.find("[artificial_stress]"),
             std::string("[artificial_stress]\nepsilon = 0.25\n").size());
  const Model<2> model = build_model<2>(read_case_string(text, "case.toml"));
  EXPECT_FALSE(model.formulation_settings.artificial_stress.enabled);
}

TEST(CaseBuilderMaterials, TillotsonAndJwlBodiesStartInTheirStates) {
  // A Tillotson aluminium plate at 1 GPa (e from the EOS inverse) and TNT products at rho0 with
  // the detonation energy e = E0 / rho0 (the default for JWL).
  constexpr const char* kText = R"([run]
dimension = 2
end_time = 1e-6

[[materials]]
name = "aluminium"
preset = "aluminium-tillotson"

[[materials]]
name = "tnt"
preset = "tnt"

[[bodies]]
name = "plate"
material = "aluminium"
shape = { min = [0, 0], max = [0.004, 0.002] }
spacing = 0.001
pressure = 1e9

[[bodies]]
name = "charge"
material = "tnt"
shape = { min = [0, 0.003], max = [0.004, 0.005] }
spacing = 0.001
)";
  const Model<2> model = build_model<2>(read_case_string(kText, "case.toml"));
  ASSERT_EQ(model.materials.size(), 2u);
  EXPECT_EQ(model.materials[0].eos->name(), "tillotson");
  EXPECT_EQ(model.materials[1].eos->name(), "jwl");
  const auto& p = model.particles;
  ASSERT_EQ(p.size(), 16u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Material& material = model.materials[p.material[i]];
    const double pressure = material.eos->evaluate(p.rho[i], p.e[i]).p;
    if (p.material[i] == 0) {
      EXPECT_DOUBLE_EQ(p.rho[i], 2700.0);
      EXPECT_GT(p.e[i], 0.0);
      EXPECT_NEAR(pressure, 1e9, 1e-9 * 1e9);
    } else {
      EXPECT_DOUBLE_EQ(p.rho[i], 1630.0);
      EXPECT_DOUBLE_EQ(p.e[i], 7.0e9 / 1630.0);
      EXPECT_NEAR(pressure, 8.383577e9, 1e3);  // p(rho0, E0 / rho0), test_jwl_eos
    }
  }
}

// A pre-notched steel plate: [[initial_cracks]] reaches the model with its extent, and the
// Simulation breaks exactly the bonds across the notch at the start (no bond elsewhere).
TEST(CaseBuilderMaterials, InitialCracksBreakTheirBondsWhenTheRunStarts) {
  constexpr const char* kText = R"([run]
dimension = 2
end_time = 1e-6

[[materials]]
name = "steel"
preset = "4340-steel"
[materials.damage]
strength = 1e9

[[bodies]]
name = "plate"
material = "steel"
shape = { min = [0, 0], max = [0.02, 0.01] }
spacing = 0.001

[[initial_cracks]]
point = [0.01, 0]
normal = [1, 0]
extent = 0.004

[burn]
)";
  // [burn] without a detonation is refused; the notch alone is read.
  EXPECT_THROW(read_case_string(kText, "case.toml"), CaseError);
  const std::string text(kText, std::string_view(kText).find("[burn]"));
  const Model<2> model = build_model<2>(read_case_string(text, "case.toml"));
  ASSERT_EQ(model.initial_cracks.size(), 1u);
  EXPECT_EQ(model.initial_cracks[0].point, Vec<2>(0.01, 0.0));
  EXPECT_EQ(model.initial_cracks[0].extent, 0.004);
  Simulation<2> simulation(model);
  const auto& p = simulation.particles();
  const auto& bonds = simulation.package<PairDamage<2>>().bonds();
  const auto D = simulation.package<PairDamage<2>>().bond_damage();
  std::size_t broken = 0;
  for (std::size_t i = 0; i < bonds.particle_count(); ++i)
    for (std::size_t k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k) {
      const Vec<2>& a = p.x[i];
      const Vec<2>& b = p.x[bonds.neighbours[k]];
      const double da = a[0] - 0.01, db = b[0] - 0.01;
      const bool across =
          (da >= 0.0) != (db >= 0.0) && a[1] + da / (da - db) * (b[1] - a[1]) <= 0.004;
      EXPECT_EQ(D[k], across ? 1.0 : 0.0);
      broken += across ? 1 : 0;
    }
  EXPECT_GT(broken, 0u);
  EXPECT_EQ(2 * simulation.package<PairDamage<2>>().broken_bond_count(), broken);
}

}  // namespace
}  // namespace shard
