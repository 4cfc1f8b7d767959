// The material presets: every one is complete and sourced, lookup errors suggest the nearest
// name, single parameters can be overridden by name.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "shard/materials/material_library.hpp"

namespace shard {
namespace {

std::string error_of(auto&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MaterialLibrary, HoldsTheRequiredPresets) {
  for (const char* name : {"ofhc-copper", "armco-iron", "4340-steel", "al-6061-t6", "al-2024",
                           "pmma", "rubber", "water", "taylor-bar-copper",
                           "ofhc-copper-steinberg-guinan", "al-6061-t6-steinberg-guinan"}) {
    EXPECT_EQ(find_material_preset(name).name, name);
  }
}

TEST(MaterialLibrary, EveryPresetIsCompleteAndSourced) {
  std::set<std::string> names;
  for (const auto& preset : material_presets()) {
    SCOPED_TRACE(preset.name);
    EXPECT_TRUE(names.insert(preset.name).second) << "duplicate name";
    EXPECT_FALSE(preset.description.empty());
    EXPECT_GT(preset.density, 0.0);
    EXPECT_FALSE(preset.sources.density.empty());
    EXPECT_FALSE(preset.sources.eos.empty());
    EXPECT_FALSE(preset.sources.strength.empty());
    const auto eos = make_equation_of_state(preset);
    const auto state = eos->evaluate(preset.density, 0.0);
    EXPECT_EQ(state.p, 0.0) << "p(rho0, 0) = 0";
    EXPECT_GT(state.c, 0.0);
    const auto strength = make_strength_model(preset);
    EXPECT_EQ(strength->name(), to_string(preset.strength));
    StrengthState s;
    s.temperature = preset.initial_temperature;
    s.density = preset.density;
    EXPECT_GE(strength->shear_modulus(s), 0.0);
    EXPECT_GE(strength->yield_stress(s), 0.0);
    // Plasticity needs a specific heat for the temperature from plastic work.
    if (preset.strength == StrengthKind::johnson_cook ||
        preset.strength == StrengthKind::steinberg_guinan) {
      EXPECT_GT(preset.plastic_heating.specific_heat, 0.0);
    }
  }
}

TEST(MaterialLibrary, PresetValuesAreThoseOfTheCases) {
  // CASES.md C3: K = rho0 c0^2 = 1010 * 852^2, G = 0.22 rho0 c0^2; the linear EOS gives c = c0.
  const auto& rubber = find_material_preset("rubber");
  EXPECT_NEAR(rubber.linear.bulk_modulus, 1010.0 * 852.0 * 852.0, 1e-3);
  EXPECT_NEAR(rubber.elastic.shear_modulus, 0.22 * 1010.0 * 852.0 * 852.0, 1e-3);
  EXPECT_NEAR(make_equation_of_state(rubber)->evaluate(1010.0, 0.0).c, 852.0, 1e-9);
  // CASES.md D1: E = 117 GPa, nu = 0.35: G = 117e9 / 2.7, K = 117e9 / 0.9 = 130 GPa.
  const auto& bar = find_material_preset("taylor-bar-copper");
  EXPECT_NEAR(bar.von_mises.shear_modulus, 117e9 / 2.7, 1e-3);
  EXPECT_NEAR(bar.linear.bulk_modulus, 130e9, 1e-3);
  // CASES.md D2: OFHC copper, Mie-Grueneisen c = c0 at the reference state, JC A at eps_p = 0.
  const auto& cu = find_material_preset("ofhc-copper");
  EXPECT_NEAR(make_equation_of_state(cu)->evaluate(8960.0, 0.0).c, 3940.0, 1e-9);
  StrengthState s;
  s.temperature = 298.0;
  EXPECT_NEAR(make_strength_model(cu)->yield_stress(s), 90e6, 1e-6);
}

TEST(MaterialLibrary, UnknownNameSuggestsTheNearestAndListsAll) {
  const std::string message = error_of([] { find_material_preset("ofhc-coper"); });
  EXPECT_NE(message.find("unknown material preset 'ofhc-coper'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'ofhc-copper'?"), std::string::npos) << message;
  for (const auto& preset : material_presets())
    EXPECT_NE(message.find(preset.name), std::string::npos) << message;
  const std::string far = error_of([] { find_material_preset("unobtainium"); });
  EXPECT_EQ(far.find("did you mean"), std::string::npos) << far;
  EXPECT_NE(far.find("known presets: "), std::string::npos) << far;
}

TEST(MaterialLibrary, OverridesSingleParametersByName) {
  MaterialPreset cu = find_material_preset("ofhc-copper");
  set_material_parameter(cu, "johnson_cook.A", 100e6);
  set_material_parameter(cu, "mie_gruneisen.c0", 4000.0);
  set_material_parameter(cu, "density", 8930.0);
  EXPECT_EQ(material_parameter(cu, "johnson_cook.A"), 100e6);
  EXPECT_EQ(cu.johnson_cook.A, 100e6);
  StrengthState s;
  s.temperature = 298.0;
  EXPECT_NEAR(make_strength_model(cu)->yield_stress(s), 100e6, 1e-6);
  // The EOS takes its reference density from the overridden density.
  const auto eos = make_equation_of_state(cu);
  EXPECT_EQ(eos->evaluate(8930.0, 0.0).p, 0.0);
  EXPECT_NEAR(eos->evaluate(8930.0, 0.0).c, 4000.0, 1e-9);
  // The library itself is unchanged.
  EXPECT_EQ(find_material_preset("ofhc-copper").johnson_cook.A, 90e6);
}

TEST(MaterialLibrary, RejectsUnknownAndInapplicableParameters) {
  MaterialPreset cu = find_material_preset("ofhc-copper");
  const std::string typo = error_of([&] { set_material_parameter(cu, "johnson_cook.AA", 1.0); });
  EXPECT_NE(typo.find("did you mean 'johnson_cook.A'?"), std::string::npos) << typo;
  const std::string other =
      error_of([&] { set_material_parameter(cu, "von_mises.yield_stress", 1.0); });
  EXPECT_NE(other.find("does not apply"), std::string::npos) << other;
  EXPECT_NE(other.find("johnson-cook"), std::string::npos) << other;
  // An override outside a model's range is caught when the model is made.
  set_material_parameter(cu, "johnson_cook.melt_temperature", 100.0);
  EXPECT_THROW(make_strength_model(cu), std::invalid_argument);
}

TEST(MaterialLibrary, ParameterNamesMatchThePresetsModels) {
  const auto names = material_parameter_names(find_material_preset("rubber"));
  const std::set<std::string_view> set(names.begin(), names.end());
  EXPECT_TRUE(set.count("density"));
  EXPECT_TRUE(set.count("linear.bulk_modulus"));
  EXPECT_TRUE(set.count("elastic.shear_modulus"));
  EXPECT_FALSE(set.count("johnson_cook.A"));
  for (const auto name : names)
    EXPECT_NO_THROW(material_parameter(find_material_preset("rubber"), name)) << name;
}

}  // namespace
}  // namespace shard
