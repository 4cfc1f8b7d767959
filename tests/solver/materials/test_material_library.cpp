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
  for (const char* name :
       {"ofhc-copper", "armco-iron", "4340-steel", "al-6061-t6", "al-2024", "pmma", "rubber",
        "water", "taylor-bar-copper", "ofhc-copper-steinberg-guinan", "al-6061-t6-steinberg-guinan",
        "aluminium-tillotson", "comp-b", "tnt", "basalt"}) {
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
    EXPECT_EQ(eos->name(), preset.eos.model->name);
    if (preset.eos.model->name == "jwl") {
      // Detonation products: at rho0 with the detonation energy the pressure of the explosion at
      // constant volume, p(rho0, E0 / rho0) > 0 (p(rho0, 0) is not 0 for JWL).
      const auto state = eos->evaluate(preset.density, preset.eos.value("E0") / preset.density);
      EXPECT_GT(state.p, 0.0);
      EXPECT_GT(state.c, 0.0);
    } else {
      const auto state = eos->evaluate(preset.density, 0.0);
      EXPECT_EQ(state.p, 0.0) << "p(rho0, 0) = 0";
      EXPECT_GT(state.c, 0.0);
    }
    const auto strength = make_strength_model(preset);
    EXPECT_EQ(strength->name(), preset.strength.model->name);
    StrengthState s;
    s.temperature = preset.initial_temperature;
    s.density = preset.density;
    EXPECT_GE(strength->shear_modulus(s), 0.0);
    EXPECT_GE(strength->yield_stress(s), 0.0);
    // Plasticity needs a specific heat for the temperature from plastic work.
    if (preset.strength.model->temperature_dependent) {
      EXPECT_GT(preset.plastic_heating.specific_heat, 0.0);
    }
  }
}

TEST(MaterialLibrary, PresetValuesAreThoseOfTheCases) {
  // docs/validation.md, case C3: K = rho0 c0^2 = 1010 * 852^2, G = 0.22 rho0 c0^2; the linear EOS
  // gives c = c0.
  const auto& rubber = find_material_preset("rubber");
  EXPECT_NEAR(rubber.eos.value("bulk_modulus"), 1010.0 * 852.0 * 852.0, 1e-3);
  EXPECT_NEAR(rubber.strength.value("shear_modulus"), 0.22 * 1010.0 * 852.0 * 852.0, 1e-3);
  EXPECT_NEAR(make_equation_of_state(rubber)->evaluate(1010.0, 0.0).c, 852.0, 1e-9);
  // docs/validation.md, case D1: E = 117 GPa, nu = 0.35: G = 117e9 / 2.7, K = 117e9 / 0.9 = 130
  // GPa.
  const auto& bar = find_material_preset("taylor-bar-copper");
  EXPECT_NEAR(bar.strength.value("shear_modulus"), 117e9 / 2.7, 1e-3);
  EXPECT_NEAR(bar.eos.value("bulk_modulus"), 130e9, 1e-3);
  // docs/validation.md, case D2: OFHC copper, Mie-Grueneisen c = c0 at the reference state, JC A at
  // eps_p = 0.
  const auto& cu = find_material_preset("ofhc-copper");
  EXPECT_NEAR(make_equation_of_state(cu)->evaluate(8960.0, 0.0).c, 3940.0, 1e-9);
  StrengthState s;
  s.temperature = 298.0;
  EXPECT_NEAR(make_strength_model(cu)->yield_stress(s), 90e6, 1e-6);
}

TEST(MaterialLibrary, TillotsonAluminiumIsThatOfCaseF4) {
  // docs/validation.md, case F4: rho 2700, A 75.2 GPa, B 65 GPa, E0 5 MJ/kg, E_iv 3 MJ/kg,
  // E_cv 13.9 MJ/kg, a 0.5, b 1.63, alpha = beta = 5.
  const auto& al = find_material_preset("aluminium-tillotson");
  EXPECT_EQ(al.eos.model->name, "tillotson");
  EXPECT_EQ(al.strength.model->name, "hydrodynamic");
  EXPECT_EQ(al.density, 2700.0);
  EXPECT_EQ(material_parameter(al, "tillotson.A"), 75.2e9);
  EXPECT_EQ(material_parameter(al, "tillotson.B"), 65e9);
  EXPECT_EQ(material_parameter(al, "tillotson.E0"), 5e6);
  EXPECT_EQ(material_parameter(al, "tillotson.E_iv"), 3e6);
  EXPECT_EQ(material_parameter(al, "tillotson.E_cv"), 13.9e6);
  EXPECT_EQ(material_parameter(al, "tillotson.a"), 0.5);
  EXPECT_EQ(material_parameter(al, "tillotson.b"), 1.63);
  EXPECT_EQ(material_parameter(al, "tillotson.alpha"), 5.0);
  EXPECT_EQ(material_parameter(al, "tillotson.beta"), 5.0);
  EXPECT_EQ(material_parameter_unit(al, "tillotson.A"), "Pa");
  EXPECT_EQ(material_parameter_unit(al, "tillotson.E_cv"), "J/kg");
  EXPECT_EQ(material_parameter_unit(al, "tillotson.alpha"), "1");
  // The EOS made from it: the bulk sound speed sqrt(A / rho0) at the reference state.
  const Material m = make_material(al, "plate");
  EXPECT_EQ(m.eos->name(), "tillotson");
  EXPECT_EQ(m.strength, nullptr);
  EXPECT_NEAR(m.eos->evaluate(2700.0, 0.0).c, std::sqrt(75.2e9 / 2700.0), 1e-9);
}

TEST(MaterialLibrary, JwlPresetsAreThoseOfTheCases) {
  // docs/validation.md, case F5: Comp B, rho 1717, A 502.95 GPa, B 3.996 GPa, R1 4.062, R2 0.948,
  // omega 0.35.
  const auto& comp_b = find_material_preset("comp-b");
  EXPECT_EQ(comp_b.eos.model->name, "jwl");
  EXPECT_EQ(comp_b.density, 1717.0);
  EXPECT_EQ(material_parameter(comp_b, "jwl.A"), 502.95e9);
  EXPECT_EQ(material_parameter(comp_b, "jwl.B"), 3.996e9);
  EXPECT_EQ(material_parameter(comp_b, "jwl.R1"), 4.062);
  EXPECT_EQ(material_parameter(comp_b, "jwl.R2"), 0.948);
  EXPECT_EQ(material_parameter(comp_b, "jwl.omega"), 0.35);
  EXPECT_EQ(material_parameter(comp_b, "jwl.E0"), 8.5e9);
  EXPECT_EQ(material_parameter_unit(comp_b, "jwl.E0"), "J/m^3");
  EXPECT_EQ(material_parameter_unit(comp_b, "jwl.A"), "Pa");
  // docs/validation.md: TNT, rho 1630, A 371.21 GPa, B 3.23 GPa, R1 4.15, R2 0.95, omega 0.30.
  const auto& tnt = find_material_preset("tnt");
  EXPECT_EQ(tnt.density, 1630.0);
  EXPECT_EQ(tnt.eos.value("A"), 371.21e9);
  EXPECT_EQ(tnt.eos.value("B"), 3.23e9);
  EXPECT_EQ(tnt.eos.value("R1"), 4.15);
  EXPECT_EQ(tnt.eos.value("R2"), 0.95);
  EXPECT_EQ(tnt.eos.value("omega"), 0.30);
  EXPECT_EQ(tnt.eos.value("E0"), 7.0e9);
  // The EOS takes rho0 from the preset's density: p at (rho0, E0 / rho0) by hand.
  const auto eos = make_equation_of_state(tnt);
  EXPECT_EQ(eos->name(), "jwl");
  const double p = 371.21e9 * (1.0 - 0.3 / 4.15) * std::exp(-4.15) +
                   3.23e9 * (1.0 - 0.3 / 0.95) * std::exp(-0.95) + 0.3 * 7.0e9;
  EXPECT_NEAR(eos->evaluate(1630.0, 7.0e9 / 1630.0).p, p, 1e-12 * p);
}

TEST(MaterialLibrary, OverridesTillotsonAndJwlParametersByName) {
  MaterialPreset al = find_material_preset("aluminium-tillotson");
  set_material_parameter(al, "tillotson.A", 80e9);
  set_material_parameter(al, "density", 2800.0);
  EXPECT_NEAR(make_equation_of_state(al)->evaluate(2800.0, 0.0).c, std::sqrt(80e9 / 2800.0), 1e-9);
  set_material_parameter(al, "tillotson.E_cv", 1e6);  // below E_iv: refused when made
  EXPECT_THROW(make_equation_of_state(al), std::invalid_argument);
  MaterialPreset tnt = find_material_preset("tnt");
  set_material_parameter(tnt, "jwl.omega", 0.25);
  EXPECT_EQ(tnt.eos.value("omega"), 0.25);
  const std::string other = error_of([&] { set_material_parameter(tnt, "tillotson.A", 1.0); });
  EXPECT_NE(other.find("does not apply"), std::string::npos) << other;
  EXPECT_NE(other.find("'jwl'"), std::string::npos) << other;
  const std::string typo = error_of([&] { set_material_parameter(tnt, "jwl.omeg", 1.0); });
  EXPECT_NE(typo.find("did you mean 'jwl.omega'?"), std::string::npos) << typo;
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
  EXPECT_EQ(cu.strength.value("A"), 100e6);
  StrengthState s;
  s.temperature = 298.0;
  EXPECT_NEAR(make_strength_model(cu)->yield_stress(s), 100e6, 1e-6);
  // The EOS takes its reference density from the overridden density.
  const auto eos = make_equation_of_state(cu);
  EXPECT_EQ(eos->evaluate(8930.0, 0.0).p, 0.0);
  EXPECT_NEAR(eos->evaluate(8930.0, 0.0).c, 4000.0, 1e-9);
  // The library itself is unchanged.
  EXPECT_EQ(find_material_preset("ofhc-copper").strength.value("A"), 90e6);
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
